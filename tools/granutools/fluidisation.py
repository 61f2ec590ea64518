"""Single-particle and packed-bed relations of gas fluidisation.

SI units throughout. Equation numbers (6.x) are the dissertation's, as
collected in shared/spec/scaling-and-regimes.md of the project.
"""

import math

STANDARD_GRAVITY = 9.81  # m/s2

# Particle Reynolds number limits of the single-sphere drag regimes used to
# label a terminal velocity (Stokes' law holds below 0.2; Newton's constant
# drag coefficient above 1000).
STOKES_LIMIT = 0.2
NEWTON_LIMIT = 1000.0


def archimedes_number(d_p, rho_p, rho_g, nu_g, g=STANDARD_GRAVITY):
    """Ar = g d^3 (rho_p - rho_g) / (nu^2 rho_g)   (6.1)."""
    return g * d_p**3 * (rho_p - rho_g) / (nu_g**2 * rho_g)


def wen_yu_reynolds_mf(ar):
    """Re_mf = 33.7 [(1 + 3.59e-5 Ar)^0.5 - 1]   (Wen & Yu 1966, 6.2)."""
    return 33.7 * (math.sqrt(1.0 + 3.59e-5 * ar) - 1.0)


def minimum_fluidisation_velocity(d_p, rho_p, rho_g, nu_g, g=STANDARD_GRAVITY):
    """U_mf = Re_mf nu / d   (6.3-6.4), Re_mf from Wen & Yu."""
    re_mf = wen_yu_reynolds_mf(archimedes_number(d_p, rho_p, rho_g, nu_g, g))
    return re_mf * nu_g / d_p


def wen_yu_drag_coefficient(re, eps_f):
    """C_D = (24 + 3.6 Re^0.687)/Re * eps^-3.65, the dilute (eps >= 0.8)
    branch of Gidaspow's drag (6.11), Re based on the superficial velocity."""
    return (24.0 + 3.6 * re**0.687) / re * eps_f**-3.65


def schiller_naumann_drag_coefficient(re):
    """Single sphere: C_D = 24/Re (1 + 0.15 Re^0.687) below Re = 1000, and
    Newton's 0.44 above (continuous to 0.3 % at the switch)."""
    if re >= NEWTON_LIMIT:
        return 0.44
    return 24.0 / re * (1.0 + 0.15 * re**0.687)


def drag_regime(re):
    """Name of the single-sphere drag regime at particle Reynolds number re."""
    if re < STOKES_LIMIT:
        return "Stokes"
    if re < NEWTON_LIMIT:
        return "intermediate"
    return "Newton"


def stokes_terminal_velocity(d_p, rho_p, rho_g, nu_g, g=STANDARD_GRAVITY):
    """u_t = g d^2 (rho_p - rho_g) / (18 nu rho_g), Stokes' law (6.12):
    valid only for a terminal Reynolds number below 0.2."""
    return g * d_p**2 * (rho_p - rho_g) / (18.0 * nu_g * rho_g)


def terminal_velocity(d_p, rho_p, rho_g, nu_g, g=STANDARD_GRAVITY,
                      drag_coefficient=schiller_naumann_drag_coefficient):
    """Terminal velocity of a sphere from the force balance
    weight - buoyancy = drag, i.e. C_D(Re) Re^2 = 4/3 Ar, solved for Re by
    bisection in log Re (C_D Re^2 increases with Re for every correlation
    used here). Returns (u_t, Re_t)."""
    target = 4.0 / 3.0 * archimedes_number(d_p, rho_p, rho_g, nu_g, g)

    def residual(log_re):
        re = math.exp(log_re)
        return drag_coefficient(re) * re * re - target

    lo, hi = math.log(1e-12), math.log(1e8)
    if residual(lo) > 0 or residual(hi) < 0:
        raise ValueError(f"terminal velocity: no Reynolds number in [1e-12, 1e8] balances 4/3 Ar = {target:g}")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if residual(mid) > 0:
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-14:
            break
    re_t = math.exp(0.5 * (lo + hi))
    return re_t * nu_g / d_p, re_t


def rayleigh_time(radius, rho_p, shear_modulus, poisson_ratio):
    """T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766): the time a Rayleigh
    surface wave takes to cross a particle, the usual bound on a DEM step."""
    return math.pi * radius * math.sqrt(rho_p / shear_modulus) / (0.1631 * poisson_ratio + 0.8766)


def ergun_pressure_gradient(u, eps, d_p, mu_g, rho_g):
    """dP/L of a packed bed at superficial velocity u (Ergun 1952)."""
    return (150.0 * mu_g * u * (1.0 - eps)**2 / (eps**3 * d_p**2)
            + 1.75 * rho_g * u * u * (1.0 - eps) / (eps**3 * d_p))
