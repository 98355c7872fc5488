"""What a drag run measures: the free intruder's velocity series (docs/dem-drag.md).

A drag run is the paper's scene (:class:`brazilnut.dem.gas.GasBox`) with a constant force F
along +x on the free intruder (``force_dyn``) and a dense series of the intruder's velocity
v_I(t) and the bath's mean velocity v_b(t) (``series_every_s``, instantaneous samples every h
seconds, :data:`brazilnut.dem.gas_input.SERIES_COLUMNS`). The box is recentred on the
intruder by a uniform shift of every atom, which changes no velocity: the velocities are the
lab's, whose rest is the bath's (LAMMPS's Langevin drag pulls every grain beyond r0 towards
v = 0).

From the samples at t >= measured_from_s (errors: :func:`correlated_mean`, the larger of
contiguous blocks' and the series' own autocorrelation's; for D_I :func:`integral_error`):

- :func:`drift`: U = <v_I,x - v_b,x>, the intruder's mean velocity along the force relative
  to the grains beyond r0 (the fluid held at rest); the bath's own drift <v_b,x>, which the
  force's momentum leaving through the bath's drag fixes at F damp / M_bath; and the
  intruder's mean velocity across the force (a null: zero);
- :func:`intruder_temperature`: T_I = m_I <|v_I - <v_I>|^2> / D, about the run's mean
  velocity (the drift is not temperature);
- :func:`diffusion_coefficient`: D_I = int_0^L C(s) ds, C(s) = <dv(t) . dv(t+s)> / D the
  velocity autocorrelation of dv = v_I - <v_I> (Green-Kubo), integrated by the trapezoid
  rule over the samples up to a cutoff L a fixed multiple of the correlation's own time
  int C / C(0) (:func:`correlation_cutoff`).

No file and no engine here: arrays in, numbers out.
"""

from __future__ import annotations

import math

import numpy as np


def _check_blocks(n: int, blocks: int, what: str) -> None:
    if isinstance(blocks, bool) or not isinstance(blocks, (int, np.integer)) or blocks < 2:
        raise ValueError(f"blocks = {blocks!r} is outside the allowed range (an integer >= 2)")
    if n < 2 * blocks:
        raise ValueError(f"{what}: {n} samples for {blocks} blocks; at least 2 samples a block are needed")


def block_mean(x, blocks: int) -> tuple[float, float]:
    """Mean of the samples x (n,) and its standard error over ``blocks`` contiguous blocks.

    The blocks' means are taken as independent (the blocks must be much longer than the
    series' correlation time); SE = std(block means, ddof=1) / sqrt(blocks), each block
    weighted equally (np.array_split: their lengths differ by at most one sample)."""
    x = np.asarray(x, dtype=float)
    _check_blocks(len(x), blocks, "block_mean")
    means = np.array([part.mean() for part in np.array_split(x, blocks)])
    return float(x.mean()), float(means.std(ddof=1) / math.sqrt(blocks))


def mean_error(x, max_lag: int) -> float:
    """The standard error of the mean of a correlated series x (n,) from its autocorrelation:
    Var(mean) = (1/n) [C(0) + 2 sum_{k=1}^{max_lag} (1 - k/n) C(k)] (the statistical inefficiency
    of the series; C beyond max_lag taken as zero). A negative sum (noise in a series that hardly
    correlates) falls back to C(0)/n, the uncorrelated samples' variance of the mean."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    C = autocorrelation(x[:, None], max_lag)
    k = np.arange(1, max_lag + 1)
    var = (C[0] + 2.0 * np.sum((1.0 - k / n) * C[1:])) / n
    return float(math.sqrt(var if var > 0 else C[0] / n))


def correlated_mean(x, blocks: int, max_lag: int) -> tuple[float, float]:
    """Mean of x and its standard error, the larger of two estimates: contiguous blocks
    (:func:`block_mean`; low when the blocks are not much longer than the correlation time) and
    the autocorrelation to ``max_lag`` (:func:`mean_error`; low when the correlation outlasts it)."""
    mean, se_blocks = block_mean(x, blocks)
    return mean, max(se_blocks, mean_error(x, max_lag))


def drift(v_I, v_b, blocks: int, max_lag: int) -> dict:
    """The intruder's drift along the force (+x) relative to the bath, and its checks.

    v_I, v_b (n, D): the intruder's and the bath's mean velocity at each sample [cm/s]; errors
    of :func:`correlated_mean` with ``max_lag`` samples (the velocity's correlation cutoff).
    Returns U, U_err (<v_I,x - v_b,x>), v_bath, v_bath_err (<v_b,x>) and U_perp, U_perp_err
    (<v_I,y - v_b,y>, a null)."""
    v_I, v_b = np.atleast_2d(np.asarray(v_I, float)), np.atleast_2d(np.asarray(v_b, float))
    if v_I.shape != v_b.shape or v_I.shape[1] not in (2, 3):
        raise ValueError(f"v_I {v_I.shape} and v_b {v_b.shape} must both be (n, D) with D = 2 or 3")
    U, U_err = correlated_mean(v_I[:, 0] - v_b[:, 0], blocks, max_lag)
    vb, vb_err = correlated_mean(v_b[:, 0], blocks, max_lag)
    Up, Up_err = correlated_mean(v_I[:, 1] - v_b[:, 1], blocks, max_lag)
    return {"U": U, "U_err": U_err, "v_bath": vb, "v_bath_err": vb_err, "U_perp": Up, "U_perp_err": Up_err}


def intruder_temperature(v_I, m_I: float, blocks: int, max_lag: int) -> tuple[float, float]:
    """T_I = m_I <|v_I - <v_I>|^2> / D [erg] about the run's mean velocity, and its SE
    (:func:`correlated_mean` of the kinetic energy's series)."""
    v_I = np.atleast_2d(np.asarray(v_I, float))
    dv = v_I - v_I.mean(axis=0)
    D = v_I.shape[1]
    return correlated_mean(m_I * (dv**2).sum(axis=1) / D, blocks, max_lag)


def autocorrelation(v, max_lag: int, mean=None) -> np.ndarray:
    """C(k) = <dv(t) . dv(t + k h)> / D for k = 0 .. max_lag, dv = v - mean (v (n, D); mean
    (D,), by default the samples' own).

    Averaged over every pair of samples k apart (the unbiased estimator: divided by n - k),
    by FFT with zero padding (no wrap-around)."""
    v = np.atleast_2d(np.asarray(v, float))
    n, D = v.shape
    if not 0 <= max_lag < n:
        raise ValueError(f"max_lag = {max_lag!r} is outside the allowed range 0 <= max_lag < {n} (the samples)")
    dv = v - (v.mean(axis=0) if mean is None else np.asarray(mean, float))
    size = 1 << (2 * n - 1).bit_length()
    spectrum = np.fft.rfft(dv, n=size, axis=0)
    raw = np.fft.irfft((spectrum * spectrum.conj()).real, n=size, axis=0)[: max_lag + 1].sum(axis=1)
    return raw / (D * (n - np.arange(max_lag + 1)))


def _trapezoid(C, h: float) -> float:
    return float(h * (C.sum() - 0.5 * (C[0] + C[-1]))) if len(C) > 1 else 0.0


def correlation_cutoff(v, h: float, factor: float, max_lag: int) -> int:
    """The lag L (in samples) up to which the autocorrelation is integrated: the smallest L with
    L h >= ``factor`` tau(L), tau(L) = int_0^L C / C(0) (Sokal's automatic window, in his lectures
    "Monte Carlo Methods in Statistical Mechanics" (1996), Sec. 3), at least 2 samples, at most
    max_lag.

    Scanning upward stops at the first lag where the window holds ``factor`` correlation times,
    before the noise of the tail can shrink or grow the integral: for an exponential C (an
    Ornstein-Uhlenbeck velocity) a factor of 10 leaves out e^-10 of it."""
    if not factor > 0:
        raise ValueError(f"factor = {factor!r} is outside the allowed range 0 < factor < inf")
    C = autocorrelation(v, max_lag)
    if not C[0] > 0:
        raise ValueError("the velocity series does not fluctuate: C(0) = 0")
    integral = h * (np.cumsum(C) - 0.5 * (C[0] + C))  # trapezoid from 0 to each lag
    lags = np.arange(len(C))
    ok = (lags >= 2) & (lags * h >= factor * integral / C[0])
    return int(np.argmax(ok)) if ok.any() else max_lag


def integral_error(C, h: float, n: int, D: int) -> float:
    """Standard error of the trapezoid integral h sum_j w_j C_j (j = 0..L) of an autocorrelation
    estimated from n samples of D independent components of a Gaussian process, whose true
    autocorrelation is C up to L and zero beyond.

    The estimate is (h / n) sum_k v_k Y_k with Y_k = sum_j w_j v_{k+j}; for a Gaussian process its
    variance is (h^2 / (n D)) sum_m [C_m C^YY_m + C^vY_m C^Yv_m] (Isserlis's theorem, the large-n
    limit; Zwanzig & Ailawadi, Phys. Rev. 182, 280 (1969), for the correlation function itself),
    C^YY_m = sum_{j,j'} w_j w_j' C_{m+j'-j}, C^vY_m = sum_j w_j C_{m+j}, C^Yv_m = C^vY_{-m}."""
    C = np.asarray(C, dtype=float)
    L = len(C) - 1
    w = np.ones(L + 1)
    w[0] = w[-1] = 0.5
    two_sided = np.concatenate([C[:0:-1], C])  # C_m for m = -L..L
    vY = np.convolve(two_sided, w[::-1])  # sum_j w_j C_{m+j}, m = -2L..L
    yy = np.convolve(np.convolve(two_sided, w), w[::-1])  # C^YY_m, m = -2L..2L
    # align every term on m = -3L..3L (zero outside each one's support)
    span = 3 * L
    full = lambda a, lo: np.pad(a, (lo + span, span - (lo + len(a) - 1)))  # noqa: E731
    c_m = full(two_sided, -L)
    vy_m = full(vY, -2 * L)
    yv_m = vy_m[::-1]
    yy_m = full(yy, -2 * L)
    var = h**2 / (n * D) * float(np.sum(c_m * yy_m + vy_m * yv_m))
    return math.sqrt(max(var, 0.0))


def diffusion_coefficient(v, h: float, factor: float = 10.0) -> dict:
    """D_I = int_0^L C(s) ds [cm^2/s] (Green-Kubo) and its SE.

    v (n, D) instantaneous velocities sampled every h seconds. The cutoff L is
    :func:`correlation_cutoff` of the series (lags up to a quarter of it); the SE is
    :func:`integral_error`'s for a Gaussian velocity (a heavy intruder's, struck by many grains,
    is one), with the measured C up to L. Blocks are no use here: a run of a large intruder is
    only a few dozen correlation times long, and a block must hold several cutoffs.
    Returns D_I, D_I_err, the cutoff cutoff_s (and in samples, cutoff_lag) and the correlation
    time tau_v_s = D_I / C(0) (for a Brownian particle m_I / zeta)."""
    v = np.atleast_2d(np.asarray(v, float))
    n, D = v.shape
    if n < 16:
        raise ValueError(f"diffusion_coefficient: {n} samples; at least 16 are needed")
    if not h > 0:
        raise ValueError(f"h = {h!r} is outside the allowed range 0 < h < inf (seconds)")
    L = correlation_cutoff(v, h, factor, max(2, n // 4))
    C = autocorrelation(v, L)
    total = _trapezoid(C, h)
    return {"D_I": total, "D_I_err": integral_error(C, h, n, D), "cutoff_s": L * h, "cutoff_lag": L,
            "tau_v_s": total / float(C[0])}
