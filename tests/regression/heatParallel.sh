#!/bin/sh
# group: full
# The heated fluidised bed (tutorials/granuFoam/heatedFluidisedBed, base)
# on 1 and on 2 ranks: same particle count, particle heating and enthalpy
# in within 1 %, 2-rank energy balance within 1 %. Full group: 2 to 6 min
# on a 2-core machine (the 2-rank run shares it with everything else).
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "heatParallel: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
command -v mpirun >/dev/null || { echo "heatParallel: mpirun not found"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/heatedFluidisedBed" "$work/" || exit 1
cd "$work/heatedFluidisedBed" || exit 1
./Allrun base || exit 1
./Allrun -np 2 base || exit 1
python3 "$here/lib/checkHeatParallel.py" run-base run-base-np2
