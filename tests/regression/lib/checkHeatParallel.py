"""The heated fluidised bed on 2 ranks against 1 rank.

Usage: checkHeatParallel.py run-base run-base-np2

Same particle count; mean particle temperature rise, heating rate over
0.2-0.6 s and enthalpy in within 1 %; the 2-rank energy balance within
1 % of the enthalpy in at every step. The DEM's rank split changes the
round-off and so the individual trajectories: only bed averages agree.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from heatChecks import read_heat_balance, report
from checkHeatedFluidisedBed import heating_rate


def main(serial, parallel):
    one = read_heat_balance(serial)
    two = read_heat_balance(parallel)
    ok = report("particles located, 2 ranks vs 1", two["particles"][-1],
                one["particles"][-1], "exact", two["particles"][-1] == one["particles"][-1])
    rise1 = one["meanParticleT"][-1] - one["meanParticleT"][0]
    rise2 = two["meanParticleT"][-1] - two["meanParticleT"][0]
    ok &= report("mean particle temperature rise [K], 2 ranks vs 1",
                 rise2, rise1, "1 %", abs(rise2 / rise1 - 1) < 0.01)
    r1, r2 = heating_rate(one), heating_rate(two)
    ok &= report("heating rate R_Tp [K/s], 2 ranks vs 1", r2, r1, "1 %",
                 abs(r2 / r1 - 1) < 0.01)
    h1, h2 = one["enthalpyIn"][-1], two["enthalpyIn"][-1]
    ok &= report("enthalpy in [J], 2 ranks vs 1", h2, h1, "1 %",
                 abs(h2 / h1 - 1) < 0.01)
    rel = np.abs(two["relativeError"]).max()
    ok &= report("2 ranks: max |energy balance error|/enthalpy in", rel, 0.0,
                 "0.01", rel < 0.01)
    print("heatParallel:", "PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: checkHeatParallel.py run-base run-base-np2")
    sys.exit(main(*sys.argv[1:]))
