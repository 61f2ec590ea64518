#!/usr/bin/env bash
# group: quick
# From DEM statistics to the population balance without hand editing:
# granuDEM measures a scene with every schedule quantity (tests/statistics/
# scheduleChain), granu-schedule turns its summary into a mechanistic
# schedule (Left -> top, Right -> bottom, 8 classes), and granulePBM runs
# the tutorial batch of tutorials/pbm/fluidBedBatch2 on it. Checks: the
# driver finishes and writes its results; the schedule's heating rate is
# the exact Q/(m c_p) of the scene to 1e-6; its collision rate and spray
# time are the summary's.
set -euo pipefail
for cmd in granuDEM granu-schedule; do command -v $cmd > /dev/null || { echo "FAIL: $cmd not found"; exit 1; }; done
pbm="$GRANU_PROJECT_DIR/build/pbm/granulePBM"
[ -x "$pbm" ] || { echo "FAIL: $pbm not built"; exit 1; }

cp -r "$GRANU_PROJECT_DIR/tests/statistics/scheduleChain" dem
(cd dem && granuDEM > log.granuDEM 2>&1) || { tail -20 dem/log.granuDEM; echo "FAIL: granuDEM"; exit 1; }
summary=dem/postProcessing/granulationStatistics/0/summary

cp -r "$GRANU_PROJECT_DIR/tutorials/pbm/fluidBedBatch2" pbm
granu-schedule -o pbm/constant/mechanisticSchedule \
    --point 80 303 "$summary" --point 130 303 "$summary" \
    --compartment Left=top --compartment Right=bottom --classes 8
(cd pbm && "$pbm" -case . > log.granulePBM 2>&1) || { tail -20 pbm/log.granulePBM; echo "FAIL: granulePBM on the schedule"; exit 1; }
tail -3 pbm/log.granulePBM
[ -d pbm/postProcessing/populationBalance ] || { echo "FAIL: no population balance results"; exit 1; }

PYTHONPATH="$GRANU_PROJECT_DIR/tests/statistics/lib:$GRANU_PROJECT_DIR/tools" python3 - "$summary" <<'PY'
import math, sys
from statistics_output import Checks
from granutools import foam_dict
c = Checks()
s = foam_dict.read(sys.argv[1])
sched = foam_dict.read("pbm/constant/mechanisticSchedule")["points"]["Q80_T303"]
m = 2500 * math.pi / 6 * 0.004**3
c.close("particleHeatingRate top [K/s]", sched["top"]["particleHeatingRate"], 0.01 / (m * 1000), rel=1e-6)
c.close("collisionRate top, class 4 [1/s]", sched["top"]["collisionRate"][4], s["Left"]["collisionRatePerParticle"][0], rel=1e-9)
c.close("collisionFrequency bottom (2,7) [1/s]", sched["bottom"]["collisionFrequency"][2][7], s["Right"]["collisionKernel"][0], rel=1e-9)
c.close("sprayResidenceTime bottom [s]", sched["bottom"]["sprayResidenceTime"], s["Right"]["meanSprayTime"], rel=1e-9)
c.close("transferRate top -> bottom [1/s]", sched["top"]["transferRate"]["bottom"][0], s["Left"]["transferRate"]["Right"][0], rel=1e-9)
c.finish()
PY
