"""Compare a run made in pieces (argv[1], resumed at argv[3]) with the same
run made in one go (argv[2]): particle state in the DEM dumps at the given
times (argv[4:]), the statistics summary and every statistics time-series
row after the resume time. Reference: the one-go run; tolerance zero (the
resumed run must repeat it bit for bit)."""
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "statistics", "lib"))
from statistics_output import Checks  # noqa: E402

pieces, one_go, resume, times = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
checks = Checks()
report = checks.holds


def atoms(path):
    lines = open(path).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    rows = sorted((l.split() for l in lines[start + 1:] if l.strip()), key=lambda r: int(r[0]))
    return lines[start].split()[2:], rows


for t in times:
    cols, a = atoms(f"{pieces}/DEM/post/dump.{t}")
    _, b = atoms(f"{one_go}/DEM/post/dump.{t}")
    worst = 0.0
    for ra, rb in zip(a, b):
        for x, y in zip(ra, rb):
            worst = max(worst, abs(float(x) - float(y)) / max(abs(float(y)), 1e-300))
    report(f"particles at {t} s ({len(a)} vs {len(b)}; {' '.join(cols)})",
           len(a) == len(b) and worst == 0.0, f"largest relative difference {worst:.3g}")

stats_pieces = f"{pieces}/postProcessing/granulationStatistics/{resume}"
stats_one = f"{one_go}/postProcessing/granulationStatistics/0"
same = open(f"{stats_pieces}/summary").read() == open(f"{stats_one}/summary").read()
report("statistics summary identical", same)
for path in sorted(glob.glob(f"{stats_pieces}/*.dat")):
    name = os.path.basename(path)
    rows = lambda p: [l for l in open(p) if not l.startswith("#") and float(l.split()[0]) > float(resume)]
    a, b = rows(path), rows(f"{stats_one}/{name}")
    report(f"{name}: {len(a)} rows after {resume} s identical", len(a) > 0 and a == b)
checks.finish()
