"""Serial against parallel run of the fluidised bed: same particle count,
time-averaged bed pressure drop of each fluidised plateau within 2 %.

usage: checkParallel.py <serial-run-dir> <parallel-run-dir>
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from checkFluidisedBed import plateau_means
from granuChecks import Comparison

TOLERANCE = 0.02
U_MF = 0.32     # below: packed-bed plateaus, compared by the other tests

serial, parallel = sys.argv[1], sys.argv[2]
check = Comparison("parallel")
for (U, dp1, n1), (_, dp2, n2) in zip(plateau_means(serial), plateau_means(parallel)):
    if U < U_MF:
        continue
    check.condition(f"U = {U} m/s particle count: serial {n1}, 2 ranks {n2}", n1 == n2)
    check.relative(f"U = {U} m/s time-averaged pressure drop [Pa], 2 ranks vs serial",
                   dp2, dp1, TOLERANCE)
check.finish()
