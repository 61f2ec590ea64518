#!/usr/bin/env bash
# group: quick
# Granulation statistics, collisions: two spheres (4 and 6 mm, 2500 kg/m3)
# approach head-on at 1 m/s without gravity (granuDEM). Exactly one
# collision, in compartment Left and class pair (c0, c1), with onset energy
# 0.5 m_red v^2 to 1e-6 relative; no other collision is counted. Run again
# with the classes of a population balance grid (solid volumes of 3 mm
# spheres doubling: diameter edges 3.43, 4.33, 5.45 mm), the pair is (c1, c3).
set -euo pipefail
cp -r "$GRANU_PROJECT_DIR/tests/statistics/headOnCollision" case
cd case
command -v granuDEM > /dev/null || { echo "FAIL: granuDEM not found"; exit 1; }
granuDEM > log.granuDEM 2>&1 || { tail -20 log.granuDEM; echo "FAIL: granuDEM"; exit 1; }

PYTHONPATH="$GRANU_PROJECT_DIR/tests/statistics/lib" python3 - <<'PY'
import math
from statistics_output import read_dat, Checks
c = Checks()
col = read_dat("postProcessing/granulationStatistics/0/collisions.dat")
ncol = {k: sum(v) for k, v in col.items() if k.startswith("Ncol_")}
c.equal("collisions Left c0-c1", ncol["Ncol_Left_c0c1"], 1.0)
c.equal("collisions counted in all", sum(ncol.values()), 1.0)
m1, m2 = (2500 * math.pi / 6 * d**3 for d in (0.004, 0.006))
reference = 0.5 * m1 * m2 / (m1 + m2) * 1.0**2
energy = max(col["Ec_Left_c0c1"])
c.close("onset energy [J]", energy, reference, rel=1e-6)
c.finish()
PY

cd ..
cp -r "$GRANU_PROJECT_DIR/tests/statistics/headOnCollision" gridClasses
sed -i 's/^sizeClasses .*/sizeClassesFromGrid { coef 1.413716694e-8; base 2; bins 4; }/' gridClasses/constant/granulationStatisticsProperties
(cd gridClasses && granuDEM > log.granuDEM 2>&1) || { tail -20 gridClasses/log.granuDEM; echo "FAIL: granuDEM (grid classes)"; exit 1; }
cd gridClasses
PYTHONPATH="$GRANU_PROJECT_DIR/tests/statistics/lib" python3 - <<'PY'
from statistics_output import read_dat, Checks
c = Checks()
col = read_dat("postProcessing/granulationStatistics/0/collisions.dat")
ncol = {k: sum(v) for k, v in col.items() if k.startswith("Ncol_")}
c.equal("collisions Left c1-c3 (grid classes)", ncol["Ncol_Left_c1c3"], 1.0)
c.equal("collisions counted in all (grid classes)", sum(ncol.values()), 1.0)
c.finish()
PY
