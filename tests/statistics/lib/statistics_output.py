"""Read granulationStatistics output (postProcessing/granulationStatistics/<t>/*.dat)
for the statistics regression checks: columns by name, and pass/fail lines
that state measured, reference and tolerance."""

import math
import sys
from pathlib import Path


def read_dat(path):
    """Columns of a statistics .dat file by name (header: '# time [s], ...: a b c')."""
    lines = Path(path).read_text().splitlines()
    header = [l for l in lines if l.startswith("#")][-1]
    names = ["time"] + header.split(":")[-1].split()
    rows = [list(map(float, l.split())) for l in lines if l and not l.startswith("#")]
    if any(len(r) != len(names) for r in rows):
        raise ValueError(f"{path}: rows do not match the {len(names)} header columns")
    return {n: [r[i] for r in rows] for i, n in enumerate(names)}


class Checks:
    """Collects comparisons; exit status 1 if any failed."""

    def __init__(self):
        self.failed = 0

    def close(self, what, measured, reference, rel=None, abs_=None):
        tol = abs_ if abs_ is not None else rel * abs(reference)
        ok = math.isfinite(measured) and abs(measured - reference) <= tol
        self.failed += not ok
        kind = f"abs {abs_:g}" if abs_ is not None else f"rel {rel:g}"
        print(f"{'ok  ' if ok else 'FAIL'} {what}: measured {measured:.10g}, reference {reference:.10g}, tolerance {kind}")

    def equal(self, what, measured, reference):
        ok = measured == reference
        self.failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {what}: measured {measured}, reference {reference} (exact)")

    def holds(self, what, ok, detail=""):
        self.failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {what}{': ' + detail if detail else ''}")

    def finish(self):
        print(f"{self.failed} check(s) failed" if self.failed else "all checks passed")
        sys.exit(1 if self.failed else 0)
