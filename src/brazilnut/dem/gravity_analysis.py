"""What a run of the bed under gravity measures: pure functions of its frames and histograms.

Heights are bin-averaged in horizontal slabs of the box (bins of d / 2 from just below the
floor to the ceiling, :func:`bin_edges`). The gas (the grains, never the intruder):

- packing nu(z): each grain's exact overlap with the slab (a disc's segment in D = 2, a ball's
  cap in D = 3: :func:`slab_overlap`) over the slab's area or volume;
- temperatures with the paper's definition per axis, T_h(z) = <m |v_h|^2> / (D - 1) (the
  horizontal axes) and T_z(z) = <m (v_z - <v_z>)^2>, each grain counted with the fraction of it
  inside the slab; velocities in the lab frame, the bath's rest (the grains' mean vertical
  velocity, zero in a steady bed, is removed per slab);
- the vertical pressure p_zz(z) = (sum m v_z^2 - sum S_zz) / V_slab over the grains whose
  centres are in the slab, S the per-atom pair stress LAMMPS computes (half of each contact's
  virial to each grain), and the weight per unit floor above each height, the two sides of the
  gas's momentum balance dp/dz = -n m g integrated from the ceiling down.

The intruder (its trajectory, one frame every frame_every_s): the height distribution P(z), the
conditional <v_z^2 | z>, and from its steady momentum balance,
d/dz [P <v_z^2|z>] = P <a_z|z> = P (<F_c|z>/m_I - g), the grains' mean vertical force on it,

    F_c(z) / (m_I g) = 1 + (1 / (g P(z))) d/dz [P(z) <v_z^2 | z>],

which needs no average of the impulsive contact force (central differences between bins; it
does not hold where the floor also pushes, within r_I of its reach). LAMMPS's own time average of
that contact force, sampled every few steps into bins of the intruder's height, checks it.

Errors: contiguous blocks of the measured part. The gas's blocks are whole chunks (its
correlation time is a few collision times); the intruder's blocks are at least BLOCK_TAUS
times the measured correlation time of its height (:func:`correlation_time`), at most
MAX_BLOCKS and at least MIN_BLOCKS (a run shorter than MIN_BLOCKS such blocks is marked).
"""

from __future__ import annotations

import math

import numpy as np

#: Bins per grain diameter of every height profile.
BINS_PER_D = 2
#: Blocks of the errors.
MAX_BLOCKS = 10
MIN_BLOCKS = 4
BLOCK_TAUS = 3.0
#: The gas's bulk is where nu(z) is at least this (above the floor's reach).
BULK_NU = 0.05
#: The fluid regime the model is written for: the grain-weighted packing of the gas's bulk.
FLUID_NU = (0.1, 0.35)
#: Packing fractions of the hard-disc and hard-sphere freezing transitions.
FREEZING = {2: 0.69, 3: 0.494}
#: A bin counts for the intruder's profiles with at least this many frames in it.
MIN_FRAMES_PER_BIN = 30


def bin_edges(bottom: float, top: float, d: float) -> np.ndarray:
    """Edges on multiples of d / BINS_PER_D, from ``bottom`` rounded down to ``top`` rounded up [cm]."""
    step = d / BINS_PER_D
    k0 = math.floor(bottom / step + 1e-9)
    k1 = math.ceil(top / step - 1e-9)
    return np.arange(k0, k1 + 1) * step


def _below(u, a, D: int):
    """Measure of a ball (D = 3) or disc (D = 2) of radius a below a plane at signed height u a
    from its centre (u clipped to [-1, 1])."""
    u = np.clip(u, -1.0, 1.0)
    if D == 2:
        return a**2 * (0.5 * math.pi + u * np.sqrt(1.0 - u * u) + np.arcsin(u))
    return math.pi * a**3 * (1.0 + u) ** 2 * (2.0 - u) / 3.0


def slab_overlap(z, radius, edges, D: int) -> np.ndarray:
    """(B, n): the area (D = 2: of the disc of the grain's radius) or volume (D = 3) of each grain
    inside each slab between consecutive edges, for grains of centre height z (n,) and radius (n,).
    Every grain's column sums to its whole measure when the edges span it."""
    z, a = np.asarray(z, float), np.asarray(radius, float)
    u = (np.asarray(edges, float)[:, None] - z[None, :]) / a[None, :]
    return np.diff(_below(u, a[None, :], D), axis=0)


SUM_KEYS = ("w", "wm", "wmh2", "wmz", "wmz2", "c", "cm", "ckz", "csz", "ckh", "csh")


def frame_sums(z, v, mass, radius, s_h, s_z, edges, D: int) -> dict:
    """One frame of the gas reduced to per-slab sums (arrays of B bins).

    z (n,) heights, v (n, D) velocities (the last axis vertical), mass, radius (n,), s_h and
    s_z (n,) the per-atom pair stress (horizontal diagonal, summed over the horizontal axes; and
    vertical). Overlap-weighted (w = each grain's measure inside the slab): ``w``, ``wm``,
    ``wmh2`` = sum w m |v_h|^2, ``wmz``, ``wmz2``; by centres: ``c`` (count), ``cm`` (mass),
    ``ckz`` = sum m v_z^2, ``csz`` = -sum S_zz, ``ckh`` = sum m |v_h|^2, ``csh`` = -sum S_h."""
    z, v, m = np.asarray(z, float), np.asarray(v, float), np.asarray(mass, float)
    w = slab_overlap(z, radius, edges, D)
    vz, h2 = v[:, -1], (v[:, :-1] ** 2).sum(axis=1)
    B = len(edges) - 1
    k = np.clip(np.searchsorted(edges, z, side="right") - 1, 0, B - 1)

    def by_centre(x):
        return np.bincount(k, weights=x, minlength=B).astype(float)

    return {"w": w.sum(axis=1), "wm": w @ m, "wmh2": w @ (m * h2), "wmz": w @ (m * vz), "wmz2": w @ (m * vz**2),
            "c": by_centre(np.ones_like(z)), "cm": by_centre(m), "ckz": by_centre(m * vz**2),
            "csz": by_centre(-np.asarray(s_z, float)), "ckh": by_centre(m * h2), "csh": by_centre(-np.asarray(s_h, float))}


# -- errors -----------------------------------------------------------------------------------
def block_values(num, den, blocks: int, combine):
    """(value over all, per-block values): combine(num_sum, den_sum) over all rows, and over each
    of ``blocks`` contiguous groups of rows (num, den: (rows, ...))."""
    num, den = np.asarray(num, float), np.asarray(den, float)
    total = combine(num.sum(axis=0), den.sum(axis=0))
    parts = np.array_split(np.arange(len(num)), blocks)
    return total, np.array([combine(num[p].sum(axis=0), den[p].sum(axis=0)) for p in parts])


def block_se(values) -> np.ndarray:
    """Standard error of a mean over blocks: the blocks' spread / sqrt(blocks) (NaN where
    fewer than two blocks are finite)."""
    v = np.asarray(values, float)
    ok = np.isfinite(v)
    n = ok.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(n > 0, np.nansum(v, axis=0) / np.maximum(n, 1), np.nan)
        var = np.nansum(np.where(ok, (v - mean) ** 2, 0.0), axis=0) / np.maximum(n - 1, 1)
        return np.where(n >= 2, np.sqrt(var / np.maximum(n, 1)), np.nan)


def correlation_time(x, dt: float, c: float = 5.0) -> float:
    """The integrated correlation time of the series x sampled every dt [s]: tau = dt (1 + 2 sum_k
    rho_k), so that a run of length L holds about L / tau independent samples, the sum cut at the
    first window M >= c tau / dt (Sokal's automatic window). NaN for a constant series."""
    x = np.asarray(x, float) - np.mean(x)
    n = len(x)
    if n < 4 or not np.any(x):
        return math.nan
    f = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n]
    rho = acf / acf[0]
    tau = 1.0
    for M in range(1, n):
        tau = 1.0 + 2.0 * rho[1:M + 1].sum()
        if M >= c * tau:
            break
    return float(max(tau, 1.0) * dt)


def intruder_blocks(tau_s: float, length_s: float) -> tuple[int, bool]:
    """Blocks for the intruder's errors over a measured part of length_s: each at least
    BLOCK_TAUS correlation times, between MIN_BLOCKS and MAX_BLOCKS; and whether the run is long
    enough for MIN_BLOCKS such blocks."""
    if not math.isfinite(tau_s) or tau_s <= 0:
        return MAX_BLOCKS, True
    fit = int(length_s // (BLOCK_TAUS * tau_s))
    return int(min(MAX_BLOCKS, max(MIN_BLOCKS, fit))), fit >= MIN_BLOCKS


# -- the gas -----------------------------------------------------------------------------------
def gas_profiles(sums: dict, frames, edges, footprint: float, D: int, blocks: int = MAX_BLOCKS) -> dict:
    """The gas's profiles from per-chunk sums (each key (C, B), ``frames`` (C,) frames per chunk):
    nu, T_h, T_z, p_zz, p_hh (kinetic + contact, per unit area or volume), the number density n
    and the weight per unit floor of the grains above each bin's centre, g omitted (multiply by g),
    each with its error over ``blocks`` blocks of chunks. Arrays of B bins."""
    frames = np.asarray(frames, float)
    vol = np.diff(edges) * footprint
    F = frames[:, None] * np.ones(len(vol))
    out = {}

    def with_error(name, num, den, combine):
        value, per = block_values(num, den, blocks, combine)
        out[name], out[name + "_err"] = value, block_se(per)

    s = {k: np.asarray(v, float) for k, v in sums.items()}
    with np.errstate(invalid="ignore", divide="ignore"):
        with_error("nu", s["w"], F, lambda a, b: a / (b * vol))
        with_error("n", s["c"], F, lambda a, b: a / (b * vol))
        with_error("T_h", s["wmh2"], s["w"], lambda a, b: a / ((D - 1) * b))
        stacked = np.stack([s["wmz2"], s["wmz"], s["wm"]], axis=1)  # T_z about the slab's mean v_z
        value, per = block_values(stacked, np.stack([s["w"]] * 3, axis=1), blocks,
                                  lambda a, b: (a[0] - a[1] ** 2 / a[2]) / b[0])
        out["T_z"], out["T_z_err"] = value, block_se(per)
        with_error("p_zz", s["ckz"] + s["csz"], F, lambda a, b: a / (b * vol))
        with_error("p_zz_contact", s["csz"], F, lambda a, b: a / (b * vol))
        with_error("p_hh", (s["ckh"] + s["csh"]) / (D - 1), F, lambda a, b: a / (b * vol))

        def above(a, b):
            per_frame = a / b / footprint
            return np.cumsum(per_frame[::-1])[::-1] - 0.5 * per_frame  # the mass above each bin's centre

        with_error("mass_above", s["cm"], F, above)
    return out


def halves_drift(sums: dict, frames, edges, footprint: float, D: int, mask) -> dict:
    """The bed's stationarity: nu(z) and T_h(z) of the first and second halves of the measured
    chunks, their differences in combined errors (each half's blocks: one a chunk, at most
    MAX_BLOCKS) over the bins ``mask``. A difference over errors from B blocks follows Student's
    t with B - 1 degrees of freedom, whose variance is (B - 1) / (B - 3): the mean z^2 over the bins
    in units of that (1 for a stationary bed), and the largest |z|, for nu and for T."""
    C = len(frames)
    halves = [np.arange(C // 2), np.arange(C // 2, C)]
    blocks = min(MAX_BLOCKS, C // 2)
    res = {}
    if blocks < 4:
        return {f"drift_{k}_{key}": math.nan for key in ("nu", "T_h") for k in ("chi2", "max")}
    profiles = [gas_profiles({k: np.asarray(v)[h] for k, v in sums.items()}, np.asarray(frames)[h], edges, footprint,
                             D, blocks=blocks) for h in halves]
    t_variance = (blocks - 1) / (blocks - 3)
    for key in ("nu", "T_h"):
        a, b = profiles[0], profiles[1]
        with np.errstate(invalid="ignore", divide="ignore"):
            z = (b[key] - a[key]) / np.hypot(a[key + "_err"], b[key + "_err"])
        z = z[mask & np.isfinite(z)]
        res[f"drift_chi2_{key}"] = float(np.mean(z**2) / t_variance) if len(z) else math.nan
        res[f"drift_max_{key}"] = float(np.max(np.abs(z))) if len(z) else math.nan
    return res


def bulk_packing(nu, centres, floor_reach: float) -> float:
    """The gas's bulk packing: the grain-weighted mean sum nu^2 / sum nu over the heights above the
    floor's reach (the packing a typical grain sits in)."""
    nu, centres = np.asarray(nu, float), np.asarray(centres, float)
    keep = (centres > floor_reach) & np.isfinite(nu)
    return float(np.sum(nu[keep] ** 2) / np.sum(nu[keep]))


def condensation(nu, centres, floor_reach: float, d: float, P_intruder, D: int) -> dict:
    """The two tests of a condensed bed: (a) a dense layer over a dilute one, the profile's largest
    nu above the floor's reach exceeding the fluid regime's upper bound FLUID_NU[1] while some
    height between the floor's reach + d and it is less than half as dense; (b) nu above the
    freezing packing FREEZING[D] at a height the intruder visits (P(z) at least 1 % of its peak)."""
    nu, centres, P = (np.asarray(x, float) for x in (nu, centres, P_intruder))
    above = centres > floor_reach + d
    k = int(np.nanargmax(np.where(above, nu, -np.inf)))
    nu_max = float(nu[k])
    between = above & (centres < centres[k])
    nu_min_below = float(np.nanmin(nu[between])) if between.any() else nu_max
    layered = nu_max > FLUID_NU[1] and nu_min_below < 0.5 * nu_max
    visited = np.isfinite(P) & (P >= 0.01 * np.nanmax(P)) if np.any(np.isfinite(P) & (P > 0)) else np.zeros(len(P), bool)
    nu_visited = float(np.nanmax(nu[visited])) if visited.any() else math.nan
    frozen = bool(visited.any() and nu_visited > FREEZING[D])
    return {"nu_max": nu_max, "z_nu_max_cm": float(centres[k]), "nu_min_below_max": nu_min_below,
            "nu_max_where_intruder": nu_visited, "condensed_layer": bool(layered), "condensed_frozen": frozen,
            "condensed": bool(layered or frozen)}


def momentum_balance(profiles: dict, centres, g: float, P_reach, intruder_above, m_I: float, footprint: float,
                     mask) -> tuple[dict, np.ndarray]:
    """The gas's momentum balance dp/dz = -n m g over the bins ``mask`` (the bulk, where the
    intruder's body does not reach: its contacts are not in the grains' stress there), integrated
    from the highest of them, z_top: p_zz(z) - p_zz(z_top) against the weight per unit floor between
    the two heights, g (mass of grains + m_I P(intruder between)) / footprint. Taken between two
    heights of the bulk, so that the ceiling's push on the gas above (the kinetic pressure it
    reflects) cancels. Returns the largest deviation in SE, chi2 per bin and the rms deviation
    relative to the pressure there, and the weight above each bin's centre (from the ceiling, the second term of the
    integrated balance, for the profiles)."""
    p, p_err = np.asarray(profiles["p_zz"]), np.asarray(profiles["p_zz_err"])
    weight = g * (np.asarray(profiles["mass_above"]) + m_I * np.asarray(intruder_above) / footprint)
    weight_err = g * np.asarray(profiles["mass_above_err"])
    keep = mask & np.isfinite(p) & np.isfinite(p_err) & (p_err > 0) & (np.asarray(P_reach) < 0.01)
    none = {"balance_bins": 0, "balance_max_sigma": math.nan, "balance_chi2": math.nan, "balance_rms_rel": math.nan}
    if keep.sum() < 3:
        return none, weight
    top = int(np.flatnonzero(keep)[-1])
    below = keep.copy()
    below[top] = False
    dp, dw = (p - p[top])[below], (weight - weight[top])[below]
    # the top bin's own errors are common to every difference; the weight between two heights is
    # the mass there, whose error is at most the larger of the two cumulative errors
    err = np.sqrt(p_err[below] ** 2 + p_err[top] ** 2 + np.maximum(weight_err[below], weight_err[top]) ** 2)
    zs = (dp - dw) / err
    return {"balance_bins": int(below.sum()), "balance_max_sigma": float(np.max(np.abs(zs))),
            "balance_chi2": float(np.mean(zs**2)),
            "balance_rms_rel": float(np.sqrt(np.mean(((dp - dw) / p[below]) ** 2)))}, weight


# -- the intruder -------------------------------------------------------------------------------
def _intruder_hist(z, vz, edges):
    B = len(edges) - 1
    k = np.searchsorted(edges, z, side="right") - 1
    ok = (k >= 0) & (k < B)
    count = np.bincount(k[ok], minlength=B).astype(float)
    q = np.bincount(k[ok], weights=np.asarray(vz, float)[ok] ** 2, minlength=B)
    return count, q


def _force_from_balance(count, q, frames: int, dz: float, g: float):
    """F_c/(m_I g) at bin centres from the histograms of one block (central differences)."""
    P = count / (frames * dz)
    Q = q / (frames * dz)
    out = np.full(len(P), np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        out[1:-1] = 1.0 + (Q[2:] - Q[:-2]) / (2.0 * dz) / (g * P[1:-1])
    return out


def intruder_profiles(z, vz, edges, g: float, blocks: int) -> dict:
    """The intruder's height distribution P(z) [1/cm], <v_z^2 | z> and F_c(z)/(m_I g) from its
    steady momentum balance (module docstring), each with its error over ``blocks`` blocks of
    frames; bins with fewer than MIN_FRAMES_PER_BIN frames are NaN."""
    z, vz = np.asarray(z, float), np.asarray(vz, float)
    dz = float(edges[1] - edges[0])
    count, q = _intruder_hist(z, vz, edges)
    F = len(z)
    P = count / (F * dz)
    with np.errstate(invalid="ignore", divide="ignore"):
        vz2 = q / count
    force = _force_from_balance(count, q, F, dz, g)
    per_P, per_v, per_f = [], [], []
    for part in np.array_split(np.arange(F), blocks):
        c, qq = _intruder_hist(z[part], vz[part], edges)
        per_P.append(c / (len(part) * dz))
        with np.errstate(invalid="ignore", divide="ignore"):
            per_v.append(qq / c)
        per_f.append(_force_from_balance(c, qq, len(part), dz, g))
    few = count < MIN_FRAMES_PER_BIN
    few_f = few.copy()
    few_f[1:-1] |= few[2:] | few[:-2]
    return {"P": P, "P_err": block_se(per_P), "vz2": np.where(few, np.nan, vz2),
            "vz2_err": np.where(few, np.nan, block_se(per_v)),
            "F_c_balance": np.where(few_f, np.nan, force), "F_c_balance_err": np.where(few_f, np.nan, block_se(per_f))}


def contact_force_profile(force_sums, counts, weight: float, blocks: int) -> dict:
    """LAMMPS's time-averaged vertical contact force of the grains on the intruder against its
    height, in units of its weight m_I g: per-chunk sums of the sampled force ``force_sums`` (C, B)
    and the samples ``counts`` (C, B); errors over ``blocks`` blocks of chunks. Also the whole
    run's mean force over every sample, <F_c> / (m_I g)."""
    fs, cs = np.asarray(force_sums, float), np.asarray(counts, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        value, per = block_values(fs, cs, blocks, lambda a, b: a / b / weight)
        mean, per_mean = block_values(fs.sum(axis=1), cs.sum(axis=1), blocks, lambda a, b: a / b / weight)
    few = cs.sum(axis=0) < MIN_FRAMES_PER_BIN
    return {"F_c_lammps": np.where(few, np.nan, value), "F_c_lammps_err": np.where(few, np.nan, block_se(per)),
            "F_c_mean": float(mean), "F_c_mean_err": float(block_se(per_mean))}


def force_agreement(profiles: dict, centres, floor_reach: float, r_I: float, margin: float) -> dict:
    """The two estimators of F_c(z)/(m_I g) bin by bin, above the floor's reach (z > reach + r_I +
    margin): their differences in combined errors, chi2 per bin and the largest."""
    a, ae = np.asarray(profiles["F_c_balance"]), np.asarray(profiles["F_c_balance_err"])
    b, be = np.asarray(profiles["F_c_lammps"]), np.asarray(profiles["F_c_lammps_err"])
    keep = (np.asarray(centres) > floor_reach + r_I + margin) & np.isfinite(a + ae + b + be) & (ae > 0) & (be > 0)
    if not keep.any():
        return {"force_bins": 0, "force_chi2": math.nan, "force_max_sigma": math.nan}
    zs = (a - b)[keep] / np.hypot(ae, be)[keep]
    return {"force_bins": int(keep.sum()), "force_chi2": float(np.mean(zs**2)), "force_max_sigma": float(np.max(np.abs(zs)))}


def temperature_ratio(vh, T_h_profile, P_frames_bins, m_I: float, D: int, blocks: int, momentum_share: float = 0.0):
    """T_I / T_F: the intruder's horizontal temperature m_I <|v_h|^2> / (D - 1) over the gas's
    horizontal temperature at the intruder's heights, sum_z P(z) T_h(z) (P from the same frames).

    vh (F, D-1) its horizontal velocities; T_h_profile (B,); P_frames_bins (F,) the bin of each
    frame's height (-1 outside). ``momentum_share``: m_I / M when the bed's total horizontal
    momentum is conserved at zero (the vibrated drive: nothing acts sideways), which takes that
    share of its fluctuation away from a heavy intruder (equipartition in the centre-of-mass frame,
    <v^2> = (T/m)(1 - m/M)); the intruder's <v^2> is divided by 1 - momentum_share."""
    vh = np.asarray(vh, float).reshape(len(vh), -1)
    k = np.asarray(P_frames_bins)
    T_h = np.asarray(T_h_profile, float)
    ok = (k >= 0) & np.isfinite(T_h[np.clip(k, 0, len(T_h) - 1)])
    e_I = m_I * (vh**2).sum(axis=1) / (D - 1) / (1.0 - momentum_share)
    T_at = T_h[np.clip(k, 0, len(T_h) - 1)]

    def ratio(idx):
        idx = idx[ok[idx]]
        return float(e_I[idx].mean() / T_at[idx].mean()) if len(idx) else math.nan

    per = [ratio(p) for p in np.array_split(np.arange(len(vh)), blocks)]
    return ratio(np.arange(len(vh))), float(block_se(per)), float(np.mean(T_at[ok])) if ok.any() else math.nan


def segregation(z_I, z_F, blocks: int, d: float) -> tuple[float, float]:
    """z_rel = <z_I - z_F> in grain diameters, and its error over ``blocks`` blocks of frames."""
    x = (np.asarray(z_I, float) - np.asarray(z_F, float)) / d
    per = [x[p].mean() for p in np.array_split(np.arange(len(x)), blocks)]
    return float(x.mean()), float(block_se(per))


# -- releases -------------------------------------------------------------------------------------
def release_curves(t, z, vz, starts, duration: float, frame_every: float) -> dict:
    """Each release's z(t) and v_z(t) from its release time on, aligned on the frames: arrays
    (R, J) with J = the frames of ``duration`` (t counted from the release), and tau (J,)."""
    t, z, vz = (np.asarray(x, float) for x in (t, z, vz))
    J = int(round(duration / frame_every)) + 1
    zs, vs = [], []
    for t0 in starts:
        i = int(np.argmin(np.abs(t - t0)))
        if abs(t[i] - t0) > 0.25 * frame_every or i + J > len(t):
            raise ValueError(f"release at t = {t0:.6g} s has no whole window of {duration:g} s in the trajectory")
        zs.append(z[i:i + J])
        vs.append(vz[i:i + J])
    return {"tau": np.arange(J) * frame_every, "z": np.array(zs), "vz": np.array(vs)}


def _crossing(tau, zbar, z0, target, fraction):
    """The first time the mean height has covered ``fraction`` of the way from z0 to target."""
    level = z0 + fraction * (target - z0)
    past = (zbar - level) * np.sign(target - z0) >= 0
    return float(tau[np.argmax(past)]) if past.any() else math.nan


def settling_velocity(tau, z, z0: float, z_steady: float, window=(0.2, 0.7)) -> dict:
    """u_s: the slope of the mean z(t) over releases, least squares over the window where it covers
    the fractions ``window`` of the way from the hold height z0 to the steady <z_I>; its error by
    the jackknife over releases (the window fixed by the full mean). NaN with fewer than 3 frames
    in the window or a steady height within 2 d-bins of z0 (no way to go)."""
    tau, z = np.asarray(tau, float), np.asarray(z, float)
    zbar = z.mean(axis=0)
    lo, hi = (_crossing(tau, zbar, z0, z_steady, f) for f in window)
    nan = {"u_s": math.nan, "u_s_err": math.nan, "window_lo_s": lo, "window_hi_s": hi}
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return nan
    sel = (tau >= lo) & (tau <= hi)
    if sel.sum() < 3:
        return nan

    def slope(zz):
        return float(np.polyfit(tau[sel], zz[sel], 1)[0])

    u = slope(zbar)
    R = len(z)
    jack = np.array([slope(np.delete(z, r, axis=0).mean(axis=0)) for r in range(R)])
    err = float(np.sqrt((R - 1) / R * np.sum((jack - jack.mean()) ** 2))) if R > 1 else math.nan
    return {"u_s": u, "u_s_err": err, "window_lo_s": lo, "window_hi_s": hi}


# -- friction ------------------------------------------------------------------------------------
def friction_coefficient(vx, force: float, blocks: int, relative: float = 1.0) -> dict:
    """The intruder's friction coefficient gamma = F / <v_rel> [g/s] under a steady horizontal
    force F, from its horizontal velocities vx (frames of the measured part); v_rel = relative
    <v_x>, ``relative`` = 1 + m_I / M_grains where the grains carry the opposite force (their mean
    velocity is then -m_I v_x / M_grains)."""
    vx = np.asarray(vx, float)
    per = [vx[p].mean() for p in np.array_split(np.arange(len(vx)), blocks)]
    v, v_err = float(vx.mean()), float(block_se(per))
    g = force / (relative * v)
    return {"v_drift": v, "v_drift_err": v_err, "gamma": g, "gamma_err": abs(g) * v_err / abs(v)}


def flight_gas_share(z, vz, z0: float, g: float, blocks: int, width: float) -> dict:
    """The share of the intruder's weight the gas carries while it is above z0 (above the floor's
    reach): the P-weighted mean of F_c(z)/(m_I g) over z > z0, which the steady momentum balance
    integrates in closed form to 1 - P(z0) <v_z^2 | z0> / (g P(z > z0)) (the momentum flux through
    z0 over the weight above it). P(z0) <v_z^2|z0> is taken over the slab of ``width`` centred on z0.
    An intruder thrown by the floor and ballistic between its contacts has a share near 0; one
    carried by the gas, near 1. NaN where it is above z0 in fewer than 1 % of the frames."""
    z, vz = np.asarray(z, float), np.asarray(vz, float)

    def share(idx):
        zz, vv = z[idx], vz[idx]
        above = np.mean(zz > z0)
        if above < 0.01:
            return math.nan
        near = np.abs(zz - z0) < 0.5 * width
        flux = np.sum(vv[near] ** 2) / (len(zz) * width)
        return float(1.0 - flux / (g * above))

    per = [share(p) for p in np.array_split(np.arange(len(z)), blocks)]
    return {"gas_share_flight": share(np.arange(len(z))), "gas_share_flight_err": float(block_se(per)),
            "above_reach_fraction": float(np.mean(z > z0))}


def contact_rates(grain_fraction, floor_fraction, grain_contact_time: float, floor_contact_time: float) -> dict:
    """How the intruder is kept moving: the fractions of the samples in which grains and the floor
    touch it (per chunk), turned into contact rates by each contact's duration, and their ratio,
    the grain collisions per floor contact. Below 1 the intruder flies ballistically between two
    floor contacts, meeting no grain on the way: thrown by the floor, not carried by the gas (the
    vibrated drive's ``floor_driven`` test). Infinite when it never touches the floor."""
    g, f = float(np.mean(grain_fraction)), float(np.mean(floor_fraction))
    rate_g, rate_f = g / grain_contact_time, f / floor_contact_time
    return {"grain_contact_fraction": g, "floor_contact_fraction": f, "grain_contact_rate": rate_g,
            "floor_contact_rate": rate_f, "collisions_per_flight": rate_g / rate_f if rate_f > 0 else math.inf}
