"""A fixed bed heated by hot air (tutorials/granuFoam/packedBedHeating)
against the two-temperature plug-flow model of a packed bed (Schumann
1929) with the Gunn (1978) heat transfer coefficient:

    eps rho_f Cp_f dT_f/dt + rho_f Cp_f U_s dT_f/dz = h a (T_p - T_f)
    (1 - eps) rho_p Cp_p dT_p/dt                   = h a (T_f - T_p)

a = 6 (1 - eps)/d_p, h = Nu k_f/d_p, Re_p = rho_f U_s d_p/mu_f (spec
cfd-dem.md section 5, validation.md section 3). Solved here on a fine
grid: advection at Courant number 1 (an exact shift) and the exchange
over each step exactly, Strang-split.

Usage: checkPackedBedHeating.py run

1. Outlet air temperature history: (T_out - T_0)/(T_in - T_0) within 0.10
   of the model's at every step.
2. Bed Nusselt number: the Nu for which the model's outlet history fits
   the simulated one best (least squares) within 10 % of Gunn's.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from heatChecks import nusselt, read_heat_balance, read_parameters, report


def bed(case):
    par = read_parameters(os.path.join(case, "caseParameters"))
    heat = read_parameters(os.path.join(case, "constant", "heatTransferProperties"))
    transport = read_parameters(os.path.join(case, "constant", "transportProperties"))
    d, s = par["dp"], par["s"]
    eps = 1 - math.pi / 6 * (d / s)**3
    rho, mu = transport["rho"], transport["rho"] * transport["nu"]
    cpf, kf = heat["fluidHeatCapacity"], heat["fluidConductivity"]
    Us = eps * par["inletVelocity"]
    return {
        "eps": eps, "d": d, "L": par["nLayers"] * s, "Us": Us,
        "rhoCpf": rho * cpf, "rhoCpp": par["rhop"] * par["cpp"],
        "kf": kf, "Re": rho * Us * d / mu, "Pr": mu * cpf / kf,
    }


def outlet_history(b, Nu, times, nCells=400):
    """Outlet (T_f - T_0)/(T_in - T_0) of the Schumann model at times."""
    eps, L, Us = b["eps"], b["L"], b["Us"]
    dz = L / nCells
    dt = dz * eps / Us                      # Courant number 1
    H = Nu * b["kf"] / b["d"] * 6 * (1 - eps) / b["d"]   # h a [W/(m3 K)]
    Cf, Cp = eps * b["rhoCpf"], (1 - eps) * b["rhoCpp"]
    decay = math.exp(-H * (1 / Cf + 1 / Cp) * dt / 2)

    Tf = np.zeros(nCells)
    Tp = np.zeros(nCells)

    def exchange():
        mean = (Cf * Tf + Cp * Tp) / (Cf + Cp)
        diff = (Tf - Tp) * decay
        Tf[:] = mean + Cp / (Cf + Cp) * diff
        Tp[:] = mean - Cf / (Cf + Cp) * diff

    out = np.empty(len(times))
    t = 0.0
    k = 0
    while k < len(times):
        exchange()
        Tf[1:] = Tf[:-1].copy()
        Tf[0] = 1.0
        exchange()
        t += dt
        while k < len(times) and times[k] <= t + 1e-12:
            out[k] = Tf[-1]
            k += 1
    return out


def fit_nusselt(b, times, measured, lo, hi):
    """Least-squares Nu by golden-section search on [lo, hi]."""
    def misfit(Nu):
        return np.sum((outlet_history(b, Nu, times) - measured)**2)
    g = (math.sqrt(5) - 1) / 2
    a, c = lo, hi
    x1, x2 = c - g * (c - a), a + g * (c - a)
    f1, f2 = misfit(x1), misfit(x2)
    while c - a > 1e-3 * (a + c):
        if f1 < f2:
            c, x2, f2 = x2, x1, f1
            x1 = c - g * (c - a)
            f1 = misfit(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + g * (c - a)
            f2 = misfit(x2)
    return 0.5 * (a + c)


def main(case):
    par = read_parameters(os.path.join(case, "caseParameters"))
    b = bed(case)
    NuGunn = nusselt("Gunn", b["eps"], b["Re"], b["Pr"])
    NTU = NuGunn * b["kf"] / b["d"] * 6 * (1 - b["eps"]) / b["d"] * b["L"] / (b["rhoCpf"] * b["Us"])
    print("packed bed: eps %.4f, Re_p %.1f, Pr %.3f, Gunn Nu %.2f, bed NTU %.2f"
          % (b["eps"], b["Re"], b["Pr"], NuGunn, NTU))

    data = read_heat_balance(case)
    t = data["time"]
    theta = (data["T_outlet"] - par["Tp0"]) / (par["airTemperature"] - par["Tp0"])

    reference = outlet_history(b, NuGunn, t, nCells=1600)
    err = np.max(np.abs(theta - reference))
    ok = report("outlet (T - T0)/(Tin - T0): max |sim - Schumann(Gunn)|",
                err, 0.0, "0.10", err < 0.10)
    ok &= report("outlet (T - T0)/(Tin - T0) at the end", theta[-1],
                 reference[-1], "0.10", abs(theta[-1] - reference[-1]) < 0.10)

    NuFit = fit_nusselt(b, t, theta, 0.3 * NuGunn, 3 * NuGunn)
    ok &= report("bed Nusselt number (fitted to the outlet history)",
                 NuFit, NuGunn, "10 %", abs(NuFit / NuGunn - 1) < 0.10)

    rel = np.abs(data["relativeError"]).max()
    ok &= report("max |energy balance error|/enthalpy in", rel, 0.0, "0.01", rel < 0.01)
    print("packedBedHeating:", "PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: checkPackedBedHeating.py run")
    sys.exit(main(sys.argv[1]))
