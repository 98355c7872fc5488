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

from functools import cached_property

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


def _patch_small(out, x, small):
    """Overwrite out where x < _SMALL with small(x) there (out is a large-argument formula)."""
    out = np.array(out, dtype=float)  # a writable copy, also for 0-d input
    mask = x < _SMALL
    if mask.any():
        out[mask] = small(x[mask])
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


def _xcothx_minus_one_cf(x):
    """x coth x - 1 = x^2 / (3 + x^2 / (5 + x^2 / (7 + ...))) (Lambert's continued fraction)."""
    s2 = x * x
    d = np.full_like(s2, 2.0 * _TERMS + 3.0)
    for k in range(_TERMS, 0, -1):
        d = (2.0 * k + 1.0) + s2 / d
    return s2 / d


class Radial:
    """I and K of one array of arguments x >= 0 in D dimensions.

    Each scaled Bessel function (D = 2) or exponential (D = 3) is evaluated once
    and shared by the quantities below, which is what keeps temperature_ratio
    near the cost of the Bessel calls it needs.
    """

    def __init__(self, D: int, x):
        self.D = D
        self.x = np.asarray(x, dtype=float)

    # D = 2: exponentially scaled modified Bessel functions; D = 3: 1 - e^{-2x}.
    @cached_property
    def i0e(self):
        return special.i0e(self.x)

    @cached_property
    def i1e(self):
        return special.i1e(self.x)

    @cached_property
    def k0e(self):
        return special.k0e(self.x)

    @cached_property
    def one_minus_e2x(self):
        return -np.expm1(-2.0 * self.x)

    @cached_property
    def log_I(self):
        """log I(x) without overflow and with full relative accuracy near 0."""
        x = self.x
        if self.D == 2:
            return _patch_small(np.log(self.i0e) + x, x, lambda s: np.log1p(_i0_minus_one_series(s)))
        return _patch_small(x + np.log(self.one_minus_e2x / (2.0 * x)), x,
                            lambda s: np.log1p(_sinhc_minus_one_series(s)))

    @cached_property
    def h(self):
        """h(x) = x I1(x) / I(x): x I1/I0 in 2D, x coth x - 1 in 3D."""
        x = self.x
        if self.D == 2:
            return x * self.i1e / self.i0e
        return _patch_small(x / np.tanh(x) - 1.0, x, _xcothx_minus_one_cf)

    @cached_property
    def ik(self):
        """x^{D-2} I(x) K(x): I0 K0 in 2D, x i0 k0 = (1 - e^{-2x}) / (2x) in 3D."""
        if self.D == 2:
            return self.i0e * self.k0e
        return self.one_minus_e2x / (2.0 * self.x)


def ik_cross_ratio(b: Radial, x: Radial):
    """I(b) K(x) / (I(x) K(b)) for 0 < b <= x, a number in (0, 1], without overflow."""
    scale = np.exp(2.0 * (b.x - x.x))
    if b.D == 2:
        return scale * (b.i0e * x.k0e) / (x.i0e * b.k0e)
    return scale * b.one_minus_e2x / x.one_minus_e2x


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
