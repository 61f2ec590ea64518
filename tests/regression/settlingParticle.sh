#!/bin/sh
# group: quick
# One particle settling in still air (tutorials/granuFoam/settlingParticle)
# at terminal Re near 1 and near 100 (Gidaspow), and near 100 with the
# Di Felice drag law: terminal velocity and velocity history within 2 % of
# the solution of the drag-law ODE (tests/regression/lib/granuChecks.py,
# written from the published formulas).
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "settlingParticle: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/settlingParticle" "$work/" || exit 1
cd "$work/settlingParticle" || exit 1
./Allrun Re1 Re100 Re100DiFelice || exit 1
python3 "$here/lib/checkSettlingParticle.py" run-Re1 run-Re100 run-Re100DiFelice
