"""The CFD-DEM design points' results, one row per point, from what
designPoints/Allrun keeps of each run: <Q>_<T>/summary (granulation
statistics), report (granu-report's output) and wallTime.

usage: python3 results.py [DIR]     (DIR: where the <Q>_<T> folders are; default .)

Prints a Markdown table. read_point() is also what the regression check of
the trends (tests/regression/lib/checkTopSprayTrends.py) reads.
"""
import glob
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..", "tools"))
from granutools import foam_dict  # noqa: E402


def weighted(summary, key):
    """Number-weighted mean over Bottom and Top of a summary entry given per
    size class (a list) or per compartment (a number)."""
    total = value = 0.0
    for comp in ("Bottom", "Top"):
        numbers = summary[comp]["meanNumber"]
        values = summary[comp][key] if isinstance(summary[comp][key], list) else [summary[comp][key]] * len(numbers)
        for n, x in zip(numbers, values):
            total += n
            value += n * x
    return value / total


def read_point(folder):
    """One design point's numbers (dict) from its folder <Q>_<T>."""
    flow, temperature = (float(x) for x in os.path.basename(folder).split("_"))
    s = foam_dict.read(os.path.join(folder, "summary"))
    report = open(os.path.join(folder, "report")).read()
    bottom, top = sum(s["Bottom"]["meanNumber"]), sum(s["Top"]["meanNumber"])
    m = re.search(r"settled ([0-9.]+) m, fluidised ([0-9.]+) m .* expansion ([0-9.]+)", report)
    dp = re.search(r"\(([-0-9.]+) Pa less the gas head", report)
    wall = os.path.join(folder, "wallTime")
    return {
        "airFlow": flow, "inletTemperature": temperature,
        "window": tuple(s["averagingWindow"]),
        "Bottom": bottom, "Top": top, "bottomTopRatio": bottom / top,
        "settledHeight": float(m.group(1)), "fluidisedHeight": float(m.group(2)),
        "expansion": float(m.group(3)),
        "pressureDrop": float(dp.group(1)),
        "heatingRate": weighted(s, "heatingRate"),
        "heatingRateBottom": s["Bottom"]["heatingRate"][0], "heatingRateTop": s["Top"]["heatingRate"][0],
        "collisionsBottom": s["Bottom"]["collisionRatePerParticle"][0],
        "collisionsTop": s["Top"]["collisionRatePerParticle"][0],
        "kernelBottom": s["Bottom"]["collisionKernel"][0], "kernelTop": s["Top"]["collisionKernel"][0],
        "energyBottom": s["Bottom"]["collisionEnergy"][0], "energyTop": s["Top"]["collisionEnergy"][0],
        "psiBottomTop": s["Bottom"]["transferRate"]["Top"][0],
        "psiTopBottom": s["Top"]["transferRate"]["Bottom"][0],
        "sprayTime": weighted(s, "meanSprayTime"), "neverSprayed": weighted(s, "fractionNeverSprayed"),
        "wallTime": float(open(wall).read()) if os.path.isfile(wall) else float("nan"),
    }


def read_points(directory):
    """Every <Q>_<T> folder with a summary, by air flow then temperature."""
    folders = [os.path.dirname(p) for p in glob.glob(os.path.join(directory, "*_*", "summary"))]
    points = [read_point(f) for f in folders]
    return sorted(points, key=lambda p: (p["airFlow"], p["inletTemperature"]))


COLUMNS = [
    ("Q [m3/h]", "airFlow", "{:.0f}"), ("T_in [K]", "inletTemperature", "{:.0f}"),
    ("Bottom", "Bottom", "{:.0f}"), ("Top", "Top", "{:.0f}"), ("Bottom/Top", "bottomTopRatio", "{:.2f}"),
    ("bed height [m]", "fluidisedHeight", "{:.4f}"), ("expansion", "expansion", "{:.3f}"),
    ("dP [Pa]", "pressureDrop", "{:.1f}"), ("R_Tp [K/s]", "heatingRate", "{:.4g}"),
    ("C_P2 Bottom [1/s]", "collisionsBottom", "{:.3g}"), ("C_P2 Top [1/s]", "collisionsTop", "{:.3g}"),
    ("C_P1 N_c Bottom [1/s]", "kernelBottom", "{:.3g}"), ("C_P1 N_c Top [1/s]", "kernelTop", "{:.3g}"),
    ("E_c Bottom [J]", "energyBottom", "{:.3g}"), ("E_c Top [J]", "energyTop", "{:.3g}"),
    ("psi B->T [1/s]", "psiBottomTop", "{:.3g}"), ("psi T->B [1/s]", "psiTopBottom", "{:.3g}"),
    ("tau_spray [s]", "sprayTime", "{:.3g}"), ("never sprayed", "neverSprayed", "{:.2f}"),
    ("wall time [s]", "wallTime", "{:.0f}"),
]


def table(points):
    lines = ["| " + " | ".join(c[0] for c in COLUMNS) + " |", "|" + " --- |" * len(COLUMNS)]
    for p in points:
        lines.append("| " + " | ".join(fmt.format(p[key]) for _, key, fmt in COLUMNS) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    directory = sys.argv[1] if len(sys.argv) > 1 else "."
    points = read_points(directory)
    if not points:
        sys.exit(f"results.py: no <Q>_<T>/summary under {directory}")
    print(table(points))
