#!/bin/sh
# group: full
# The fluidised bed (-parallelTest mode: 1.2 s at 0.6 m/s) in serial and on
# 2 ranks (decomposePar + mpirun -np 2 granuFoam -parallel, LIGGGHTS on the
# same ranks): same particle count, time-averaged pressure drop within 2 %.
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "parallel: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
command -v mpirun >/dev/null || { echo "parallel: mpirun not found"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/shared" "$GRANU_PROJECT_DIR/tutorials/granuFoam/fluidisedBed" "$work/" || exit 1
"$work/fluidisedBed/Allrun" -parallelTest || exit 1
"$work/fluidisedBed/Allrun" -parallelTest -np 2 || exit 1
python3 "$here/lib/checkParallel.py" "$work/fluidisedBed/run" "$work/fluidisedBed/run-np2"
