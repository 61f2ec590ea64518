"""Particle and air temperature against time in a heated fluidised bed.

Usage: plotFluidBedTemperatures.py <run folder> <output.png>
  e.g. tutorials/granuFoam/heatedFluidisedBed/run-base (after its Allrun)

Reads postProcessing/granuHeat/0/heatBalance.dat: inlet and outlet air
(flow-weighted), mean air in the column and mean particle temperature.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(run, png):
    path = os.path.join(run, "postProcessing", "granuHeat", "0", "heatBalance.dat")
    with open(path) as f:
        names = [h.split("[")[0] for h in f.readline().lstrip("#").split()]
    data = np.loadtxt(path, ndmin=2)
    col = {n: data[:, i] for i, n in enumerate(names)}
    t = col["time"]

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    top.plot(t, col["T_inlet"], label="inlet air")
    top.plot(t, col["meanAirT"], label="air, column mean")
    top.plot(t, col["T_outlet"], label="outlet air")
    top.plot(t, col["meanParticleT"], label="particles, mean", lw=2)
    top.set_ylabel("temperature [K]")
    top.legend(loc="center right")
    top.grid(alpha=0.3)
    bottom.plot(t, col["meanParticleT"] - col["meanParticleT"][0], color="C3")
    bottom.set_ylabel("particle rise [K]")
    bottom.set_xlabel("time [s]")
    bottom.grid(alpha=0.3)
    top.set_title("Heated fluidised bed: %d particles, granuFoam" % col["particles"][-1])
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote", png)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
