"""The ParaView export of a run (argv[1]): every write time has a particle
file that meshio opens, holding every particle of that time's DEM dump
(reference: the dump's atom count) with the fields velocity, diameter,
temperature, compartment and sprayResidenceTime equal to the dump's columns;
the .pvd lists, for each of those times, the fluid file foamToVTK wrote for
the same time and the particle file."""
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "statistics", "lib"))
from statistics_output import Checks  # noqa: E402

case = sys.argv[1]
name = os.path.basename(os.path.abspath(case))
checks = Checks()
check = checks.holds


def dump_columns(path):
    lines = open(path).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[start].split()[2:]
    data = np.array([[float(x) for x in l.split()] for l in lines[start + 1:] if l.strip()])
    return dict(zip(cols, data.T))


times = sorted(float(d) for d in os.listdir(case) if d.replace(".", "").isdigit() and float(d) > 0)
fluid = {float(e["time"]): e["name"] for e in json.load(open(f"{case}/VTK/{name}.vtm.series"))["files"]}
pvd = {}
for ds in ET.parse(f"{case}/{name}.pvd").getroot().iter("DataSet"):
    pvd.setdefault(float(ds.get("timestep")), {})[ds.get("part")] = ds.get("file")

check(f"{len(times)} write times, {len(pvd)} in the .pvd", len(times) > 1 and sorted(pvd) == times)
fields = {"temperature": "f_Temp", "compartment": "f_granuCompartment", "sprayResidenceTime": "f_granuSprayTime"}
for t in times:
    tname = f"{t:g}"
    dump = dump_columns(f"{case}/DEM/post/dump.{tname}")
    mesh = meshio.read(f"{case}/VTK/particles/particles_{tname}.vtu")
    n = len(dump["id"])
    order = np.argsort(mesh.point_data["id"])
    ok = len(mesh.points) == n and all(f in mesh.point_data for f in ["velocity", "diameter", *fields])
    if ok:
        ref = np.argsort(dump["id"])
        ok = np.array_equal(mesh.points[order], np.column_stack([dump[c] for c in "xyz"])[ref]) \
            and np.array_equal(mesh.point_data["diameter"][order], 2 * dump["radius"][ref]) \
            and all(np.array_equal(mesh.point_data[f][order], dump[c][ref]) for f, c in fields.items())
    check(f"t = {tname}: {len(mesh.points)} particles (dump: {n}) with velocity, diameter, "
          f"{', '.join(fields)}", ok)
    entry = pvd.get(t, {})
    check(f"t = {tname}: .pvd lists fluid {entry.get('0')} (foamToVTK: VTK/{fluid.get(t)}) "
          f"and particles {entry.get('1')}",
          entry.get("0") == f"VTK/{fluid.get(t)}" and entry.get("1") == f"VTK/particles/particles_{tname}.vtu")
checks.finish()
