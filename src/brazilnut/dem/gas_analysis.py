"""What a run of the paper's scene measures: radial profiles around the centre, from the
frames' sums (:func:`brazilnut.dem.radial.frame_sums`, one frame at a time).

:func:`summarise` turns the frames' sums into the measured quantities with errors from
contiguous blocks of frames: per bin the granular temperature with the paper's definition,
(D/2) T = mean fluctuation kinetic energy per grain (translations only), each grain counted
with the fraction of it inside the bin, and the packing fraction, the grains' overlap over
the bin's area or volume.

Shell averages are volume averages of the profile T(r) (and nu(r)) over the bins between two
radii: T_shell over r_I + r_F < r < r0 (the range grain centres can reach), T_r0 and nu_r0
over the grain diameter centred on r0.
"""

from __future__ import annotations

import math

import numpy as np

from .radial import RadialBins

def reference_velocity(P, M) -> np.ndarray:
    """The box's mean velocity over the frames: total momentum over total mass (D,).

    The bath holds the box's rest on average; this removes what drift is left without
    taking each frame's own thermal fluctuation of the mean (see frame_sums)."""
    return np.asarray(P).sum(axis=0) / np.sum(M)


def energy_sums(wm, wmv, wmv2, V) -> np.ndarray:
    """Per frame and bin, sum w_i m_i |v_i - V|^2 from the frames' sums (F, B), V (D,)."""
    return np.asarray(wmv2) - 2.0 * np.asarray(wmv) @ np.asarray(V) + np.asarray(wm) * float(np.dot(V, V))


def _block_stat(per_frame_num, per_frame_den, blocks: int, combine):
    """Value over all frames and its standard error over contiguous blocks of frames.

    combine(num_sum, den_sum) -> the quantity; num/den (F, ...) per-frame sums.
    """
    total = combine(per_frame_num.sum(axis=0), per_frame_den.sum(axis=0))
    if len(per_frame_num) < 2 * blocks:
        return total, np.full_like(np.asarray(total, float), math.nan)
    parts = np.array_split(np.arange(len(per_frame_num)), blocks)
    values = np.array([combine(per_frame_num[p].sum(axis=0), per_frame_den[p].sum(axis=0)) for p in parts])
    with np.errstate(invalid="ignore"):
        return total, values.std(axis=0, ddof=1) / math.sqrt(blocks)


def _energies(sums: dict, keep):
    """(w, wE, e_int) of the frames ``keep``, about the box's mean velocity over those frames."""
    V = reference_velocity(np.asarray(sums["P"])[keep], np.asarray(sums["M"])[keep])
    wE = energy_sums(np.asarray(sums["wm"])[keep], np.asarray(sums["wmv"])[keep], np.asarray(sums["wmv2"])[keep], V)
    dv = np.asarray(sums["v_int"])[keep] - V
    e_int = np.asarray(sums["m_int"])[keep] * (dv**2).sum(axis=1)
    return np.asarray(sums["w"])[keep], wE, e_int


def summarise(t, sums: dict, bins: RadialBins, *, r_I: float, r0: float, r_F: float, D: int,
              measured_from_s: float, blocks: int = 10, has_intruder: bool = True):
    """The run's measured quantities from its frames' sums (:func:`brazilnut.dem.radial.frame_sums`,
    stacked over frames: each key an array whose first axis is the frame).

    t (F,) [s since the input's first step]. Velocities are taken about the box's mean
    velocity over the measured frames. Returns (summary dict, profile dict of arrays at
    bins twice as wide as the fine ones).
    """
    keep = np.asarray(t) >= measured_from_s - 1e-12
    w, wE, e_int = _energies(sums, keep)
    F = len(w)
    vol = bins.measure

    def temperature(num, den):
        with np.errstate(invalid="ignore", divide="ignore"):
            return num / (D * den)

    def shell_T(mask):
        def combine(num, den):
            T = temperature(num[mask], den[mask])
            return float(np.sum(T * vol[mask]) / np.sum(vol[mask]))
        return combine

    def nu_of(mask):
        total = float(w[:, mask].sum() / (F * vol[mask].sum()))
        if F < 2 * blocks:
            return total, math.nan
        parts = np.array_split(np.arange(F), blocks)
        vals = [w[p][:, mask].sum() / (len(p) * vol[mask].sum()) for p in parts]
        return total, float(np.std(vals, ddof=1) / math.sqrt(blocks))

    shell = bins.between(r_I + r_F, r0)
    ring = bins.between(r0 - r_F, r0 + r_F)
    if not shell.any() or not ring.any():
        raise ValueError(f"the bins {bins.edges[0]:.4g}..{bins.edges[-1]:.4g} cm do not cover the shell "
                         f"{r_I + r_F:.4g}..{r0:.4g} cm and the ring at r0 = {r0:.4g} cm")
    T_shell, T_shell_err = _block_stat(wE, w, blocks, shell_T(shell))
    T_r0, T_r0_err = _block_stat(wE, w, blocks, shell_T(ring))
    nu_shell, nu_shell_err = nu_of(shell)
    nu_r0, nu_r0_err = nu_of(ring)
    # the shell's temperature in units of the ring's, block by block (their errors correlate)
    ratio, ratio_err = _block_stat(wE, w, blocks, lambda n, d: shell_T(shell)(n, d) / shell_T(ring)(n, d))
    if has_intruder and np.all(np.isfinite(e_int)):
        ones = np.ones_like(e_int)
        T_int, T_int_err = _block_stat(e_int, ones, blocks, lambda n, d: float(n / (D * d)))
    else:
        T_int, T_int_err = math.nan, math.nan
    # relaxation: the two halves of the measurement, shell over ring, in combined errors
    halves = []
    for part in np.array_split(np.arange(F), 2):
        halves.append(_block_stat(wE[part], w[part], blocks // 2, lambda n, d: shell_T(shell)(n, d) / shell_T(ring)(n, d)))
    drift = (halves[1][0] - halves[0][0]) / math.hypot(halves[0][1], halves[1][1])
    summary = {
        "frames": F,
        "T_r0_erg": float(T_r0), "T_r0_err": float(T_r0_err),
        "nu_r0": nu_r0, "nu_r0_err": nu_r0_err,
        "T_shell_erg": float(T_shell), "T_shell_err": float(T_shell_err),
        "nu_shell": nu_shell, "nu_shell_err": nu_shell_err,
        "T_shell_over_T_r0": float(ratio), "T_shell_over_T_r0_err": float(ratio_err),
        "T_intruder_erg": float(T_int), "T_intruder_err": float(T_int_err),
        "drift_sigma": float(drift),
    }
    # profiles at twice the fine bin width
    pairs = len(vol) // 2
    merge = lambda a: a[..., : 2 * pairs].reshape(*a.shape[:-1], pairs, 2).sum(axis=-1)  # noqa: E731
    wp, wEp, volp = merge(w), merge(wE), merge(vol)
    T_prof, T_prof_err = _block_stat(wEp, wp, blocks, temperature)
    parts = np.array_split(np.arange(F), blocks)
    nu_prof = wp.sum(axis=0) / (F * volp)
    nu_blocks = np.array([wp[p].sum(axis=0) / (len(p) * volp) for p in parts]) if F >= 2 * blocks else None
    nu_prof_err = nu_blocks.std(axis=0, ddof=1) / math.sqrt(blocks) if nu_blocks is not None else np.full(pairs, math.nan)
    edges = bins.edges[: 2 * pairs + 1 : 2]
    profile = {"r_lo_cm": edges[:-1], "r_hi_cm": edges[1:], "r_cm": 0.5 * (edges[:-1] + edges[1:]),
               "T_erg": T_prof, "T_err": T_prof_err, "nu": nu_prof, "nu_err": nu_prof_err}
    return summary, profile


def relaxation(t, sums: dict, bins: RadialBins, *, r_I: float, r0: float, r_F: float, D: int, window_s: float):
    """T_shell / T_r0 in consecutive windows of ``window_s`` from the first frame on:
    (window mid times, values) - how long the shell takes to reach its steady state."""
    t = np.asarray(t)
    w, wE, _ = _energies(sums, np.ones(len(t), bool))
    vol = bins.measure
    shell, ring = bins.between(r_I + r_F, r0), bins.between(r0 - r_F, r0 + r_F)
    edges = np.arange(t[0], t[-1] + window_s, window_s)
    mids, values = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (t >= lo) & (t < hi)
        if sel.sum() < 2:
            continue
        num, den = wE[sel].sum(axis=0), w[sel].sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            T = num / (D * den)
        values.append(np.sum(T[shell] * vol[shell]) / np.sum(vol[shell]) / (np.sum(T[ring] * vol[ring]) / np.sum(vol[ring])))
        mids.append(0.5 * (lo + hi))
    return np.array(mids), np.array(values)
