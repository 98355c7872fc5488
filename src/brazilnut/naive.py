"""The printed closed form transcribed literally, kept on purpose to show where it fails.

``method="closed-form-naive"`` of :func:`brazilnut.temperature_ratio`,
:func:`brazilnut.temperature_difference` and :func:`brazilnut.temperature_profiles`.
Use ``method="closed-form"`` for numbers; this module exists for the
speed/accuracy chart and the stability map (docs/methods.md).

What is transcribed, for the field variable f (w = T^{1/2} for the linearised
field, Eq. (eqw); U = T^{3/2} for the exact field, f0 = T0^{3/2}):

- 2D: Eqs. (theta), (B+), (A+), (A-), (Temp12D), (Temp22D) with the unscaled
  modified Bessel functions scipy.special.i0, i1, k0, k1;
- 3D: Eqs. (theta3), (A-3), (A+3), (B+3), (Temp13D), (Temp23D) with
  i0 = sinh x / x, k0 = e^{-x} / x, i1 = i0' = (x cosh x - sinh x) / x^2,
  k1 = -k0' = e^{-x} (1 + x) / x^2, written out as printed;
- T = f^p with p = FIELD_POWER[field]; tau and Delta T are formed by the caller
  as the plain ratio and difference T1(0) / T2(0) and T1(0) - T2(0), as in
  Eqs. (deltaT1), (deltaT2).

One departure, not a repair: (siete) prints K1 / I1(lambda_F r_I); the
derivation (and (theta), which follows from it) has I1(lambda_I r_I). Only
(theta) is used here, so that erratum does not enter.

Where it fails (pinned by tests/methods/test_methods_stability.py):
- nearly elastic grains: T1(0) - T2(0) is a difference of two nearly equal
  floats (relative error ~ eps / (1 - tau)); in 3D the cancellation in
  x cosh x - sinh x for small x spoils Theta as well;
- large arguments: I0, i0, sinh overflow beyond x ~ 710 and K0, k0 underflow,
  so Theta and the constants become inf/inf or 0 * inf = NaN, or a wrong 0.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from ._checks import check_choice, scalar
from .motion import alpha, relaxation_time
from .temperature import FIELD_POWER, FIELDS, decay_rates


def _bessel(D: int):
    """(I0, I1, K0, K1) for D = 2, the 3D spherical (i0, i1, k0, k1) as printed below Eq. (2)."""
    if D == 2:
        return special.i0, special.i1, special.k0, special.k1

    def i0(x):
        return np.sinh(x) / x

    def i1(x):
        return (x * np.cosh(x) - np.sinh(x)) / x**2

    def k0(x):
        return np.exp(-x) / x

    def k1(x):
        return np.exp(-x) * (1.0 + x) / x**2

    return i0, i1, k0, k1


def _constants(scene, field):
    """(A-, A+, B+, f2 scale) in units of f0, Eqs. (theta), (B+), (A+), (A-) and (Temp22D)."""
    check_choice("field", field, FIELDS)
    I0, I1, K0, K1 = _bessel(scene.D)
    lam_I, lam_F = decay_rates(scene, field)
    r_I, r0 = scene.r_I, scene.r0
    theta = ((lam_F * I0(lam_I * r_I) * K1(lam_F * r_I) + lam_I * I1(lam_I * r_I) * K0(lam_F * r_I))
             / (lam_F * I0(lam_I * r_I) * I1(lam_F * r_I) - lam_I * I1(lam_I * r_I) * I0(lam_F * r_I)))
    B_plus = 1.0 / (theta * I0(lam_F * r0) + K0(lam_F * r0))
    A_plus = theta / (theta * I0(lam_F * r0) + K0(lam_F * r0))
    A_minus = (1.0 / (theta * I0(lam_F * r0) + K0(lam_F * r0))
               * (theta * I0(lam_F * r_I) / I0(lam_I * r_I) + K0(lam_F * r_I) / I0(lam_I * r_I)))
    A_2 = 1.0 / I0(lam_F * r0)
    return lam_I, lam_F, A_minus, A_plus, B_plus, A_2


def centre_temperatures(scene, field: str = "linearised"):
    """(T1(0), T2(0)) [erg] from Eqs. (A-) and (Temp22D) (I0(0) = 1), as printed."""
    p = FIELD_POWER.get(field)
    with np.errstate(all="ignore"):
        _, _, A_minus, _, _, A_2 = _constants(scene, field)
        T1 = scene.T0 * A_minus**p
        T2 = scene.T0 * A_2**p
    return scalar(T1), scalar(T2)


def profiles(scene, r, field: str = "linearised"):
    """(T1(r), T2(r)) [erg], Eqs. (Temp12D) and (Temp22D) (3D: (Temp13D), (Temp23D)), as printed.

    At r = 0 the printed formulas are used with I0(0) = 1 (the 3D i0 = sinh x / x
    is 0/0 there, so r = 0 is taken from the limit, as the paper does).
    """
    p = FIELD_POWER.get(field)
    I0, _, K0, _ = _bessel(scene.D)
    with np.errstate(all="ignore"):
        lam_I, lam_F, A_minus, A_plus, B_plus, A_2 = _constants(scene, field)
        r = np.asarray(r, dtype=float)
        r, lam_I, lam_F, A_minus, A_plus, B_plus, A_2, r_I, T0 = np.broadcast_arrays(
            r, lam_I, lam_F, A_minus, A_plus, B_plus, A_2, scene.r_I, scene.T0)
        centre = r == 0
        i0_I = np.where(centre, 1.0, I0(lam_I * r))
        i0_F = np.where(centre, 1.0, I0(lam_F * r))
        f1 = np.where(r <= r_I, A_minus * i0_I, A_plus * i0_F + B_plus * K0(lam_F * r))
        f2 = A_2 * i0_F
        T1 = T0 * f1**p
        T2 = T0 * f2**p
    return scalar(T1), scalar(T2)


def height(scene, t, field: str = "linearised", expansion: str = "printed"):
    """z(t) [cm] from Eq. (z) transcribed literally, z = u_s (t - tau_r (1 - exp(-t / tau_r))).

    With the conventions of docs/errata.md (g restored, t0 phi -> tau_r = t0 phi^{D-1}) and
    Delta T from this module's plain difference; the bracket cancels for t << tau_r
    (relative error ~ eps tau_r^2 / t^2). Compare brazilnut.height.
    """
    t = np.asarray(t, dtype=float)
    T1, T2 = centre_temperatures(scene, field)
    tau_r = relaxation_time(scene)
    with np.errstate(all="ignore"):
        u_s = alpha(scene, expansion) * (T1 - T2) * scene.g * tau_r
        return scalar(u_s * (t - tau_r * (1.0 - np.exp(-t / tau_r))))
