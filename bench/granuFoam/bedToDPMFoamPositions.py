"""Settled LIGGGHTS bed (dump) -> DPMFoam kinematicCloudPositions.

DPMFoam has no DEM-only distributor: the bed is lowered by the distributor
height so that it rests on the inlet.

usage: bedToDPMFoamPositions.py <dump> <positions-file> <distributor-height>
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "tests", "regression", "lib"))
from granuChecks import read_dump

dump, out, distributor = sys.argv[1], sys.argv[2], float(sys.argv[3])
bed = read_dump(dump)
with open(out, "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class vectorField; "
            "object kinematicCloudPositions; }\n")
    f.write(f"{len(bed['x'])}\n(\n")
    for x, y, z in zip(bed["x"], bed["y"], bed["z"] - distributor):
        f.write(f"({x:.8g} {y:.8g} {z:.8g})\n")
    f.write(")\n")
