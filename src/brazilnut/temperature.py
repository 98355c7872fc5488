"""The granular temperature around the intruder (Sec. III of the paper).

Region of Fig. 1 (a): xi = xi_I for 0 < r <= r_I, xi = xi_F for r_I < r <= r0,
T(r0) = T0, value and flux continuous at r_I (Eqs. (ind), (Bound1), (Bound2)).
Region (b), the "homogeneous case": xi = xi_F everywhere; this is what (Temp22D)
and (Temp23D) solve, although the text says "lambda_I = 0" (erratum).

Two fields, both linear in a field variable f with f'' + (D-1)/r f' = lambda^2 f:
- ``"linearised"``: the paper's Eq. (eqw), f = w = T^{1/2}, lambda^2 = xi / (2 kappa0);
- ``"exact"``: no linearisation. Because T^{1/2} dT/dr = (2/3) d(T^{3/2})/dr,
  Eq. (ec1) is exactly linear in f = U = T^{3/2} with lambda^2 = 3 xi / (2 kappa0).
In both, T = f^p with p = FIELD_POWER[field].

The closed form (theta), (A-), (B+), (Temp12D), (Temp22D) and their 3D
counterparts is rearranged (derivation in docs/library.md) into

    f1(0) / f2(0) = R,   log R = log I(b) - log I(a) - log1p(-S),
    S = (h(b) - h(a)) x^{D-2} I(b) K(b) (1 - I(b) K(c) / (I(c) K(b))),

with a = lambda_I r_I, b = lambda_F r_I, c = lambda_F r0 and h(x) = x I1(x)/I(x),
so that tau = R^p and Delta T = T2(0) (R^p - 1) are computed with expm1 and
without differences of nearly equal numbers or overflowing Bessel functions.
"""

from __future__ import annotations

import numpy as np

from . import _special as sp
from ._checks import check_choice, scalar
from .fluid import kappa0, xi_F, xi_I
from .scene import Scene

FIELDS = ("linearised", "exact")

#: T = f**FIELD_POWER[field] for the field variable f (w = T^{1/2} or U = T^{3/2}).
FIELD_POWER = {"linearised": 2.0, "exact": 2.0 / 3.0}
_LAMBDA2_FACTOR = {"linearised": 1.0, "exact": 3.0}


def _times_exp(T0, log_ratio):
    """T0 * exp(log_ratio) without losing digits where exp(log_ratio) alone would be subnormal."""
    with np.errstate(all="ignore"):
        return np.where(log_ratio < -700.0, np.exp(log_ratio + np.log(T0)), T0 * np.exp(log_ratio))


def decay_rates(scene: Scene, field: str = "linearised"):
    """(lambda_I, lambda_F) [1/cm] of Eq. (ind).

    linearised: lambda^2 = xi / (2 kappa0) (the paper); exact: lambda^2 = 3 xi / (2 kappa0).
    """
    check_choice("field", field, FIELDS)
    k = _LAMBDA2_FACTOR[field] / (2.0 * kappa0(scene))
    return np.sqrt(k * xi_I(scene)), np.sqrt(k * xi_F(scene))


def _arguments(scene: Scene, field: str):
    lam_I, lam_F = decay_rates(scene, field)
    a = lam_I * scene.r_I
    b = lam_F * scene.r_I
    c = lam_F * scene.r0
    return a, b, c


def _S(a: sp.Radial, b: sp.Radial, x: sp.Radial):
    """S(x) = (h(b) - h(a)) b^{D-2} I(b) K(b) (1 - I(b) K(x) / (I(x) K(b))) for x >= b."""
    return (b.h - a.h) * b.ik * (1.0 - sp.ik_cross_ratio(b, x))


def _log_centre_ratio(scene: Scene, field: str):
    """(log R, log I(c), elastic mask), R = f1(0)/f2(0); elastic (e = 1) entries are garbage."""
    D = scene.D
    a, b, c = (sp.Radial(D, x) for x in _arguments(scene, field))
    elastic = np.asarray(b.x == 0)
    with np.errstate(all="ignore"):
        log_R = b.log_I - a.log_I - np.log1p(-_S(a, b, c))
        log_Ic = c.log_I
    return log_R, log_Ic, elastic


def temperature_ratio(scene: Scene, field: str = "linearised"):
    """tau = T1(0) / T2(0), the temperature ratio of Sec. III.C (Fig. 2).

    Depends on D, e, nu, phi, N and r0_ratio only. tau > 1 when lambda_I < lambda_F,
    tau = 1 exactly for e = 1.
    """
    check_choice("field", field, FIELDS)
    log_R, _, elastic = _log_centre_ratio(scene, field)
    with np.errstate(over="ignore"):
        tau = np.exp(FIELD_POWER[field] * log_R)
    return scalar(np.where(elastic, 1.0, tau))


def temperature_difference(scene: Scene, field: str = "linearised"):
    """Delta T_g = T1(0) - T2(0) [erg], Eqs. (deltaT1) and (deltaT2).

    Computed as T2(0) expm1(p log R) in logarithms, so that nearly elastic grains
    keep full relative accuracy and huge Bessel arguments give a correctly signed
    0 instead of NaN. Zero for e = 1.
    """
    check_choice("field", field, FIELDS)
    p = FIELD_POWER[field]
    log_R, log_Ic, elastic = _log_centre_ratio(scene, field)
    y = p * log_R
    with np.errstate(all="ignore"):
        dT = np.sign(y) * _times_exp(scene.T0, sp.log_abs_expm1(y) - p * log_Ic)
        dT = np.where(y == 0, 0.0, dT)
    return scalar(np.where(elastic, 0.0, dT))


def check_radius(scene: Scene, r):
    """r as a float array broadcast against r0; ValueError unless 0 <= r <= r0 everywhere."""
    r = np.asarray(r, dtype=float)
    r, r0 = np.broadcast_arrays(r, scene.r0)
    bad = ~(np.isfinite(r) & (r >= 0) & (r <= r0))
    if np.any(bad):
        i = tuple(int(k) for k in np.argwhere(bad)[0]) if bad.ndim else ()
        raise ValueError(f"r = {float(r[i])!r} is outside the allowed range 0 <= r <= r0 = {float(r0[i])!r} cm")
    return r


def temperature_profiles(scene: Scene, r, field: str = "linearised"):
    """(T1(r), T2(r)) [erg] for 0 <= r <= r0: Eqs. (Temp12D), (Temp22D), (Temp13D), (Temp23D).

    T1 is the temperature with the intruder (Fig. 1a), T2 without (Fig. 1b).
    ``r`` broadcasts against the scene's arrays.
    """
    check_choice("field", field, FIELDS)
    r = check_radius(scene, r)
    D, p = scene.D, FIELD_POWER[field]
    lam_I, lam_F = decay_rates(scene, field)
    a, b, c, r, lam_I, lam_F, r_I = np.broadcast_arrays(lam_I * scene.r_I, lam_F * scene.r_I, lam_F * scene.r0,
                                                        r, lam_I, lam_F, scene.r_I)
    with np.errstate(all="ignore"):
        a, b, c = sp.Radial(D, a), sp.Radial(D, b), sp.Radial(D, c)
        x = sp.Radial(D, lam_F * r)
        xo = sp.Radial(D, np.maximum(x.x, b.x))  # the outer formula is only used for r >= r_I
        log_Sc = np.log1p(-_S(a, b, c))
        log_T2 = p * (x.log_I - c.log_I)
        log_outer = xo.log_I - c.log_I + np.log1p(-_S(a, b, xo)) - log_Sc
        log_inner = sp.Radial(D, lam_I * r).log_I - a.log_I + b.log_I - c.log_I - log_Sc
        log_T1 = p * np.where(r <= r_I, log_inner, log_outer)
        T0 = np.broadcast_to(scene.T0, log_T1.shape)
        elastic = lam_F == 0
        T1 = np.where(elastic, T0, _times_exp(T0, log_T1))
        T2 = np.where(elastic, T0, _times_exp(T0, log_T2))
    return scalar(T1), scalar(T2)


def shell_temperature_ratio(scene: Scene, field: str = "linearised", nodes: int = 64):
    """T1(r) / T2(r) averaged over the shell's volume, r_I < r < r0 (Fig. 1a against 1b).

        <T1/T2>_shell = int_{r_I}^{r0} T1(r)/T2(r) r^{D-1} dr / int_{r_I}^{r0} r^{D-1} dr,

    with T1, T2 of :func:`temperature_profiles` ((Temp12D), (Temp22D) and their 3D
    forms). It is the model's counterpart of a measured T_shell / T_far: the fluid around
    the intruder against the same fluid without it. tau = T1(0)/T2(0) is its value at the
    centre, inside the intruder; the shell average is smaller.

    Gauss-Legendre quadrature with ``nodes`` nodes on [r_I, r0]. T1/T2 - 1 decays away from
    r_I on the scale 1/lambda_F, so the rule resolves it while lambda_F (r0 - r_I) is at
    most a few times ``nodes`` (tests/test_shell_ratio.py measures where 64 nodes stop
    agreeing with a 50-digit quadrature). 1 exactly for e = 1.
    """
    check_choice("field", field, FIELDS)
    if isinstance(nodes, bool) or not isinstance(nodes, (int, np.integer)) or nodes < 2:
        raise ValueError(f"nodes = {nodes!r} is outside the allowed range: an integer >= 2")
    x, w = np.polynomial.legendre.leggauss(int(nodes))
    on_nodes = {f: np.asarray(getattr(scene, f))[..., None] for f in ("e", "nu", "phi", "N", "r0_ratio",
                                                                     "r_F", "rho", "T0", "g")}
    s = Scene(D=scene.D, **on_nodes)
    r_I, r0 = s.r_I, s.r0
    r = r_I + (r0 - r_I) * (x + 1.0) / 2.0
    T1, T2 = temperature_profiles(s, r, field)
    weight = w * r ** (scene.D - 1)
    return scalar(np.sum(weight * (np.asarray(T1) / np.asarray(T2)), axis=-1) / np.sum(weight, axis=-1))


def shell_mean_temperatures(scene: Scene, field: str = "linearised", r_inner=None, nodes: int = 64):
    """(<T1>, <T2>) [erg]: T1(r) and T2(r) each averaged over the shell's volume r_inner < r < r0,

        <T>_shell = int_{r_inner}^{r0} T(r) r^{D-1} dr / int_{r_inner}^{r0} r^{D-1} dr,

    with the profiles of :func:`temperature_profiles` ((Temp12D), (Temp22D) and their 3D
    forms). ``r_inner`` defaults to r_I + r_F, the nearest a grain's centre comes to the
    intruder's: the range a measurement of the grains' temperature around the intruder
    covers, so that <T1>/<T2> is the counterpart of a measured ratio of shell temperatures
    (a statistic other than :func:`shell_temperature_ratio`'s <T1/T2> over r_I < r < r0).
    ``r_inner`` broadcasts against the scene; r_I <= r_inner < r0.

    Gauss-Legendre quadrature with ``nodes`` nodes on [r_inner, r0], resolved while
    lambda_F (r0 - r_inner) is at most a few times ``nodes``, as for shell_temperature_ratio.
    Both equal T0 for e = 1.
    """
    check_choice("field", field, FIELDS)
    if isinstance(nodes, bool) or not isinstance(nodes, (int, np.integer)) or nodes < 2:
        raise ValueError(f"nodes = {nodes!r} is outside the allowed range: an integer >= 2")
    lo = scene.r_I + scene.r_F if r_inner is None else np.asarray(r_inner, dtype=float)
    bad = ~(np.isfinite(lo) & (lo >= scene.r_I) & (lo < scene.r0))
    if np.any(bad):
        first = float(np.broadcast_to(lo, np.shape(bad))[bad].flat[0]) if np.ndim(bad) else float(lo)
        raise ValueError(f"r_inner = {first!r} is outside the allowed range r_I <= r_inner < r0 (cm)")
    x, w = np.polynomial.legendre.leggauss(int(nodes))
    shape = np.broadcast_shapes(scene.shape, np.shape(lo))
    on_nodes = {f: np.broadcast_to(np.asarray(getattr(scene, f)), shape)[..., None]
                for f in ("e", "nu", "phi", "N", "r0_ratio", "r_F", "rho", "T0", "g")}
    s = Scene(D=scene.D, **on_nodes)
    lo = np.broadcast_to(lo, shape)[..., None]
    r = lo + (s.r0 - lo) * (x + 1.0) / 2.0
    T1, T2 = temperature_profiles(s, r, field)
    weight = w * r ** (scene.D - 1)
    norm = np.sum(weight, axis=-1)
    return (scalar(np.sum(weight * np.asarray(T1), axis=-1) / norm),
            scalar(np.sum(weight * np.asarray(T2), axis=-1) / norm))
