"""The intruder's motion (Sec. V): buoyancy, Stokes drag, rise velocity and height.

Equation of motion (Eqmov), with V_I = Omega_D r_I^D / D and rho the material density:
    V_I rho du/dt = -V_I alpha rho Delta T_g g_vec - 6 pi mu r_I u,   mu = mu0 T0^{1/2},
which, upward positive, is du/dt = alpha Delta T g - u / tau_r with
    t0 = Omega_D rho / (6 pi D mu r_F^{1-D})       (as printed),
    tau_r = t0 phi^{D-1}                            (relaxation time),
    u_s = alpha Delta T g tau_r                     ((us) as printed drops g: erratum),
    u(t) = u_s (1 - exp(-t / tau_r))                (Eq. (u)),
    z(t) = u_s (t - tau_r (1 - exp(-t / tau_r)))    ((z) prints t0 phi, its D = 2 case).
In D = 2 the printed t0 (a 3D Stokes drag with the 2D viscosity and a volumetric
density) has units s cm^-2, not s; the printed formulas are evaluated with CGS
numbers anyway and u reported in cm/s, z in cm, as the paper does (erratum).

The intruder's weight (docs/errata.md, (Eqmov)). Gravity enters (Eqmov) only through
the thermal buoyancy: there is neither the intruder's weight -V_I rho g nor the ordinary
(Archimedes) buoyancy +V_I nu rho g of a granular fluid of mass density nu rho. Keyword
``weight`` of every function below: "omitted" (the default, (Eqmov) as printed) or
"included", which adds both, -(1 - nu) rho V_I g, so that
    du/dt = (alpha Delta T - (1 - nu)) g - u / tau_r,  u_s = (alpha Delta T - (1 - nu)) g tau_r,
and u(t), z(t) follow from u_s as above; a negative u_s is sinking (at e = 1, Stokes
sedimentation u_s = -(1 - nu) g tau_r). This is the simplest reading: the paper's own f_b,
plus the weight, minus the Archimedes force of a fluid of density nu rho.
"""
from __future__ import annotations

import math

import numpy as np

from . import _special as sp
from ._checks import check_choice, scalar
from .expansion import EXPANSION_FORMS, expansion_C
from .fluid import mu0
from .scene import Scene, omega_D
from .temperature import FIELDS, temperature_difference

#: Keyword ``weight``: the intruder's weight and the fluid's Archimedes force left out of
#: (Eqmov), as printed, or included (module docstring).
WEIGHTS = ("omitted", "included")


def alpha(scene: Scene, expansion: str = "printed"):
    """Thermal expansion coefficient alpha = C(nu) / T0 [1/erg] (Sec. IV, Appendix B)."""
    return expansion_C(scene.D, scene.nu, expansion) / scene.T0


def density_contrast(scene: Scene, field: str = "linearised", expansion: str = "printed"):
    """alpha Delta T_g, so that the effective density is rho (1 - alpha Delta T_g) (Sec. IV).

    Eq. (vol) is first order in alpha Delta T; a value >= 1 means a negative effective
    density (physically impossible), which the printed C(nu) produces at the paper's scenes.
    """
    check_choice("field", field, FIELDS)
    return scalar(alpha(scene, expansion) * temperature_difference(scene, field))


def time_scale(scene: Scene):
    """t0 = Omega_D rho / (6 pi D mu r_F^{1-D}) with mu = mu0 T0^{1/2}, as printed (below Eq. (u)).

    A time [s] in D = 3; in D = 2 its CGS units are s cm^-2 (see the module docstring).
    """
    D = scene.D
    mu = mu0(scene) * np.sqrt(scene.T0)
    return omega_D(D) * scene.rho * scene.r_F ** (D - 1) / (6.0 * math.pi * D * mu)


def relaxation_time(scene: Scene):
    """tau_r = t0 phi^{D-1}, the relaxation time of Eq. (u) [s in CGS numbers]."""
    return time_scale(scene) * scene.phi ** (scene.D - 1)


def net_acceleration(scene: Scene, field: str = "linearised", expansion: str = "printed",
                     weight: str = "omitted"):
    """The intruder's net upward acceleration in units of g, the source term of (Eqmov) over g.

    weight="omitted": alpha Delta T_g, (Eqmov) as printed (the thermal buoyancy alone);
    weight="included": alpha Delta T_g - (1 - nu), with the intruder's weight and the
    Archimedes force of a fluid of density nu rho (module docstring). Negative: it sinks.
    """
    check_choice("field", field, FIELDS)
    check_choice("expansion", expansion, EXPANSION_FORMS)
    check_choice("weight", weight, WEIGHTS)
    a_dT = density_contrast(scene, field, expansion)
    return a_dT if weight == "omitted" else scalar(a_dT - (1.0 - scene.nu))


def settling_velocity(scene: Scene, field: str = "linearised", expansion: str = "printed",
                      weight: str = "omitted"):
    """Terminal velocity u_s = a g t0 phi^{D-1} [cm/s], Eq. (us) with g restored, upward positive.

    a = :func:`net_acceleration`: alpha Delta T (weight omitted, as printed; proportional to
    g, zero for e = 1) or alpha Delta T - (1 - nu) (weight included; negative: sinking).
    """
    return scalar(net_acceleration(scene, field, expansion, weight) * scene.g * relaxation_time(scene))


def check_time(t):
    """t as a float array; ValueError unless every t is finite and >= 0 [s]."""
    t = np.asarray(t, dtype=float)
    bad = ~(np.isfinite(t) & (t >= 0))
    if np.any(bad):
        first = float(t[bad][0]) if t.ndim else float(t)
        raise ValueError(f"t = {first!r} is outside the allowed range 0 <= t < inf (seconds)")
    return t


def rise_velocity(scene: Scene, t, field: str = "linearised", expansion: str = "printed",
                  weight: str = "omitted"):
    """u(t) = u_s (1 - exp(-t / tau_r)) [cm/s], Eq. (u); t [s] broadcasts against the scene.

    weight: as in :func:`settling_velocity` (the intruder starts at rest either way).
    """
    t = check_time(t)
    u_s = settling_velocity(scene, field, expansion, weight)
    return scalar(u_s * -np.expm1(-t / relaxation_time(scene)))


def height(scene: Scene, t, field: str = "linearised", expansion: str = "printed", weight: str = "omitted"):
    """z(t) = u_s (t - tau_r (1 - exp(-t / tau_r))) [cm], Eq. (z) with t0 phi -> t0 phi^{D-1}.

    Evaluated as u_s tau_r (x - 1 + e^{-x}), x = t / tau_r, with a series for small x,
    so that t << tau_r (where z ~ u_s t^2 / (2 tau_r)) keeps full relative accuracy.
    weight: as in :func:`settling_velocity`; with it z < 0 is sinking.
    """
    t = check_time(t)
    u_s = settling_velocity(scene, field, expansion, weight)
    tau_r = relaxation_time(scene)
    return scalar(u_s * tau_r * sp.x_plus_expm1_neg(t / tau_r))
