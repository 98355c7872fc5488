"""One frame of the paper's scene reduced to sums over fine radial bins around the centre.

Spherical shells in D = 3, annuli in D = 2, around the intruder (or the box centre in case
2): each grain's exact overlap with each bin (its ball in D = 3, its disc of radius r_F in
D = 2: the lens formulas of :func:`brazilnut.dem.analysis.overlap_with_ball`) and that
overlap times the grain's fluctuation energy m |v - <v>|^2, <v> the mass-weighted mean
velocity of the mobile particles (the box's mean velocity), and the intruder's own. The
engine job reduces its dump with this as it reads it, one frame at a time;
:mod:`brazilnut.dem.gas_analysis` turns the sums into the measured quantities.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .analysis import ball_measure, overlap_with_ball

#: Fine bins are this many per grain radius; profiles are reported at half that resolution.
BINS_PER_RADIUS = 4


@dataclass(frozen=True)
class RadialBins:
    """Bin edges r_0 < r_1 < ... [cm] around the centre, and the bins' areas or volumes."""

    edges: np.ndarray
    D: int

    @classmethod
    def spanning(cls, r_lo: float, r_hi: float, r_F: float, D: int) -> "RadialBins":
        """Edges on multiples of r_F / BINS_PER_RADIUS from r_lo (rounded down) to r_hi (rounded up)."""
        step = r_F / BINS_PER_RADIUS
        k0 = math.floor(r_lo / step + 1e-9)
        k1 = math.ceil(r_hi / step - 1e-9)
        return cls(edges=np.arange(k0, k1 + 1) * step, D=D)

    @property
    def measure(self) -> np.ndarray:
        return np.diff(ball_measure(self.edges, self.D))

    @property
    def centres(self) -> np.ndarray:
        return 0.5 * (self.edges[1:] + self.edges[:-1])

    def between(self, lo: float, hi: float) -> np.ndarray:
        """Mask of the bins lying within [lo, hi] (to a millionth of a bin)."""
        tol = 1e-6 * (self.edges[1] - self.edges[0])
        return (self.edges[:-1] >= lo - tol) & (self.edges[1:] <= hi + tol)


def minimum_image(sep: np.ndarray, box: float) -> np.ndarray:
    """Separation vectors wrapped into the periodic box's nearest image."""
    return sep - box * np.round(sep / box)


def frame_sums(pos, vel, mass, radius, grain, centre, box: float, bins: RadialBins, intruder: int | None,
               mobile=None) -> dict:
    """One frame's sums, from which the temperature about any fixed reference velocity follows.

    pos, vel (n, D); mass, radius (n,); grain: mask of the small grains; centre (D,);
    intruder: index of the intruder or None; mobile: mask of the integrated particles
    (default every particle). Returns, per bin (w_i = grain i's overlap with the bin):
    ``w`` = sum w_i, ``wm`` = sum w_i m_i, ``wmv`` (B, D) = sum w_i m_i v_i and ``wmv2`` =
    sum w_i m_i |v_i|^2; the mobile particles' momentum ``P`` (D,) and mass ``M``; the
    intruder's mass ``m_int`` and velocity ``v_int`` (D,) (NaN without one).

    Velocities are kept about the lab frame, whose rest is the bath's: the reference velocity
    is chosen afterwards (:func:`brazilnut.dem.gas_analysis.energy_sums`), because subtracting
    each frame's own mean velocity would take a heavy intruder's share of it away from the
    intruder (its momentum is a large part of the box's in a small box).
    """
    mobile = np.ones(len(mass), bool) if mobile is None else mobile
    s = np.sqrt((minimum_image(pos[grain] - centre, box) ** 2).sum(axis=1))
    a, m, v = radius[grain], mass[grain], vel[grain]
    near = s - a < bins.edges[-1]
    s, a, m, v = s[near], a[near], m[near], v[near]
    cumulative = overlap_with_ball(a[None, :], bins.edges[:, None], s[None, :], bins.D)  # (B+1, n), one call
    w = np.diff(cumulative, axis=0)  # (B, n)
    D = pos.shape[1]
    has = intruder is not None
    return {
        "w": w.sum(axis=1), "wm": w @ m, "wmv": w @ (m[:, None] * v), "wmv2": w @ (m * (v**2).sum(axis=1)),
        "P": (mass[mobile, None] * vel[mobile]).sum(axis=0), "M": float(mass[mobile].sum()),
        "m_int": float(mass[intruder]) if has else math.nan,
        "v_int": vel[intruder].astype(float) if has else np.full(D, math.nan),
    }
