#!/bin/sh
# group: quick
# One particle coupled every 2.8 particle relaxation times: explicit momentum
# coupling blows up (or stops), implicit coupling stays bounded and reaches
# the drag-law terminal velocity within 2 %.
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "stability: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/settlingParticle" "$work/" || exit 1
cd "$work/settlingParticle" || exit 1
./Allrun Re1LongCoupling || exit 1
mv run-Re1LongCoupling implicit
sed -i 's/^momentumCoupling .*/momentumCoupling explicit;/' case/constant/couplingProperties
./Allrun Re1LongCoupling
explicit_rc=$?
mv run-Re1LongCoupling explicit
python3 "$here/lib/checkStability.py" implicit explicit "$explicit_rc"
