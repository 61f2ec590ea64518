#!/bin/sh
# group: quick
# The top-spray granulator tutorial (tutorials/granuFoam/topSprayGranulator,
# quick variant: 5000 particles settled in the tapered O-grid bowl, then 1 s
# of air) runs to its end and granu-report prints its summary. Checks
# (lib/checkTopSprayGranulator.py): time-averaged bed pressure drop from
# averagingStart (0.4 s) within 5 % of the buoyant bed weight over the local
# cone cross-section at each particle's height (not over the distributor
# area: the sloping wall carries part of the weight), less the static
# pressure the air regains slowing down through the cone (Bernoulli,
# rho_f (u_in^2 - u_out^2) / 2 = 0.9 Pa); particles per compartment add up
# to nParticles at every sample; Bottom holds more particles than Top.
# Measured: 25.15 Pa vs 26.38 Pa (-4.65 %). 3.6 min alone on one core
# (4.1 min with the machine shared).
command -v granuFoam > /dev/null || { echo "topSprayGranulator: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
here="$(cd "${0%/*}" && pwd)"
rm -rf topSprayGranulator
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/topSprayGranulator" . || exit 1
rm -rf topSprayGranulator/run
./topSprayGranulator/Allrun > log.topSprayGranulator 2>&1 || { tail -20 log.topSprayGranulator; echo "topSprayGranulator: FAIL (Allrun)"; exit 1; }
cat log.topSprayGranulator
python3 "$here/lib/checkTopSprayGranulator.py" topSprayGranulator/run
