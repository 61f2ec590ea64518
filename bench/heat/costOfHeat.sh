#!/bin/sh
# Wall time of the heated fluidised bed (tutorials/granuFoam/heatedFluidisedBed,
# base, shortened to endTime) with heat transfer on and off. Off: the key
# heatTransfer off, no 0/T, no heat fixes in the DEM script, i.e. exactly a
# case that never heard of heat. Usage: costOfHeat.sh [endTime, default 0.2]
endTime="${1:-0.2}"
command -v granuFoam >/dev/null || { echo "costOfHeat: granuFoam not found (source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/heatedFluidisedBed" "$work/" || exit 1
cd "$work/heatedFluidisedBed" || exit 1
echo "endTime $endTime;" >> parameters/base
./Allrun base || exit 1
mv run-base run-on
sed -i 's/^heatTransfer .*/heatTransfer        off;/' case/constant/couplingProperties
rm case/0/T case/constant/heatTransferProperties
sed -i '/couple\/cfd\/convection/d; /thermalCapacity/d' case/DEM/in.liggghts
./Allrun base || exit 1
mv run-base run-off
for mode in off on
do
    # CPU time of the coupled loop: granuFoam's clock at the last step
    # minus at the first (the DEM pour before the loop is the same in both)
    grep '^ExecutionTime' "run-$mode/log.granuFoam" | awk -v mode="$mode" '
        NR == 1 { first = $3 } { last = $3 }
        END { printf "heat %s: coupled loop %.2f s CPU\n", mode, last - first }'
done
