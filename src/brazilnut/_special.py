"""Radial solutions of f'' + (D-1)/r f' = lambda^2 f in forms that stay accurate in float64.

I(x) is the solution regular at the origin with I(0) = 1 and K(x) the decaying one:
D = 2: I = I0, K = K0 (modified Bessel functions);
D = 3: I = i0 = sinh x / x, K = k0 = e^{-x} / x (spherical ones, Sec. III.B).
I1 = I' and K1 = -K'. Their Wronskian is I K1 + I1 K = x^{1-D}.

A naive transcription fails in three places, which these functions avoid:
- I0(x) overflows near x = 700 and K0 underflows: only logarithms and the
  exponentially scaled i0e, i1e, k0e of scipy.special are used;
- log I(x) ~ x^2 / (2D) for small x is lost in 1 + x^2/(2D) (and in
  x + log(i0e(x))): a power series is used below x = 1;
- the 3D ratio x i1/i0 = x coth x - 1 cancels for small x: Lambert's continued
  fraction is used below x = 1.
scipy.special has no log I0 or x coth x - 1, hence these few hand-written series.
"""

from __future__ import annotations

import numpy as np
from scipy import special

_SMALL = 1.0  # below this argument the series / continued fractions are used
_TERMS = 12   # enough for 1e-17 relative at x = 1 in every series below


def _apply(x, small, large):
    """Evaluate small(x) where x < _SMALL and large(x) elsewhere, computing each only where needed."""
    x = np.asarray(x, dtype=float)
    out = np.empty_like(x)
    mask = x < _SMALL
    if mask.ndim == 0:
        return small(x) if mask else large(x)
    if mask.any():
        out[mask] = small(x[mask])
    if not mask.all():
        out[~mask] = large(x[~mask])
    return out


def _i0_minus_one_series(x):
    """I0(x) - 1 = sum_{k>=1} (x^2/4)^k / (k!)^2, by Horner's rule."""
    t = 0.25 * x * x
    s = np.ones_like(t)
    for k in range(_TERMS, 1, -1):
        s = 1.0 + s * t / (k * k)
    return t * s


def _sinhc_minus_one_series(x):
    """sinh(x)/x - 1 = sum_{k>=1} x^{2k} / (2k+1)!, by Horner's rule."""
    s2 = x * x
    s = np.ones_like(s2)
    for k in range(_TERMS, 1, -1):
        s = 1.0 + s * s2 / ((2 * k) * (2 * k + 1))
    return s2 / 6.0 * s


def log_I(D: int, x):
    """log I(x) for x >= 0 without overflow and with full relative accuracy near 0."""
    if D == 2:
        return _apply(x, lambda s: np.log1p(_i0_minus_one_series(s)), lambda s: np.log(special.i0e(s)) + s)
    return _apply(x, lambda s: np.log1p(_sinhc_minus_one_series(s)),
                  lambda s: s + np.log(-np.expm1(-2.0 * s) / (2.0 * s)))


def _xcothx_minus_one_cf(x):
    """x coth x - 1 = x^2 / (3 + x^2 / (5 + x^2 / (7 + ...))) (Lambert's continued fraction)."""
    s2 = x * x
    d = np.full_like(s2, 2.0 * _TERMS + 3.0)
    for k in range(_TERMS, 0, -1):
        d = (2.0 * k + 1.0) + s2 / d
    return s2 / d


def log_derivative(D: int, x):
    """h(x) = x I1(x) / I(x) = x d/dx log I(x), the dimensionless log-derivative.

    D = 2: x I1/I0 (scaled Bessel functions); D = 3: x coth x - 1.
    """
    if D == 2:
        x = np.asarray(x, dtype=float)
        return x * special.i1e(x) / special.i0e(x)
    return _apply(x, _xcothx_minus_one_cf, lambda s: s / np.tanh(s) - 1.0)


def ik_product(D: int, x):
    """x^{D-2} I(x) K(x): I0 K0 in 2D, x i0 k0 = (1 - e^{-2x}) / (2x) in 3D."""
    x = np.asarray(x, dtype=float)
    if D == 2:
        return special.i0e(x) * special.k0e(x)
    return -np.expm1(-2.0 * x) / (2.0 * x)


def ik_cross_ratio(D: int, b, x):
    """I(b) K(x) / (I(x) K(b)) for 0 < b <= x, a number in (0, 1], without overflow."""
    b = np.asarray(b, dtype=float)
    x = np.asarray(x, dtype=float)
    if D == 2:
        return np.exp(2.0 * (b - x)) * (special.i0e(b) * special.k0e(x)) / (special.i0e(x) * special.k0e(b))
    return np.exp(2.0 * (b - x)) * np.expm1(-2.0 * b) / np.expm1(-2.0 * x)


def x_plus_expm1_neg(x):
    """x - 1 + e^{-x} for x >= 0, with full relative accuracy for small x (series below 1)."""
    def series(s):
        # sum_{k>=2} (-s)^k / k! = s^2/2 (1 - s/3 (1 - s/4 (1 - ...)))
        acc = np.ones_like(s)
        for k in range(18, 2, -1):
            acc = 1.0 - acc * s / k
        return 0.5 * s * s * acc
    return _apply(x, series, lambda s: s + np.expm1(-s))


def log_abs_expm1(y):
    """log |e^y - 1| for real y != 0, without overflow for large y."""
    y = np.asarray(y, dtype=float)
    with np.errstate(divide="ignore"):
        return np.where(y > 0, y + np.log(-np.expm1(-np.abs(y))), np.log(-np.expm1(-np.abs(y))))
