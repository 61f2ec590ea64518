#!/bin/sh
# group: quick
# The top-spray granulator tutorial (tutorials/granuFoam/topSprayGranulator,
# quick variant: 5000 particles settled in the tapered O-grid bowl, then 1 s
# of air) runs to its end and granu-report prints its summary. Checks
# (lib/checkTopSprayGranulator.py): time-averaged bed pressure drop from
# averagingStart (0.4 s) within 5 % of the buoyant bed weight over the local
# cone cross-section at each particle's height (not over the distributor
# area: the sloping wall carries part of the weight); particles per
# compartment add up to nParticles at every sample; Bottom holds more
# particles than Top. About 3.5 min on one core.
command -v granuFoam > /dev/null || { echo "topSprayGranulator: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
here="$(cd "${0%/*}" && pwd)"
rm -rf topSprayGranulator
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/topSprayGranulator" . || exit 1
rm -rf topSprayGranulator/run
./topSprayGranulator/Allrun > log.topSprayGranulator 2>&1 || { tail -20 log.topSprayGranulator; echo "topSprayGranulator: FAIL (Allrun)"; exit 1; }
cat log.topSprayGranulator
python3 "$here/lib/checkTopSprayGranulator.py" topSprayGranulator/run
