#!/bin/sh
# group: quick
# Packed bed (tutorials/granuFoam/ErgunTest) at four superficial velocities
# below minimum fluidisation: pressure gradient inside the bed within 5 % of
# the Ergun equation at the porosity measured from the simulated bed.
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "ErgunTest: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/shared" "$GRANU_PROJECT_DIR/tutorials/granuFoam/ErgunTest" "$work/" || exit 1
"$work/ErgunTest/Allrun" || exit 1
python3 "$here/lib/checkErgun.py" "$work/ErgunTest/run"
