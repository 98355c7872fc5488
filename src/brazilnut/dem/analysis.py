"""What a vibrated-bed run measures, from its frames: pure functions of arrays.

A run's frames are snapshots at fixed phases of the drive (``frames_per_period`` per
period, the first at phase 0), each with every mobile grain's position and velocity.
The quantities are the paper's, measured instead of modelled:

- the intruder's height z(t), at a fixed phase and averaged over a window of two drive
  periods (a bed near Gamma = 3.6-4.6 can period-double, so one period is not enough);
- the granular temperature with the paper's definition, (D/2) T = mean fluctuation kinetic
  energy per grain (translations only; rotations are not part of the paper's T), taken
  after subtracting the mean velocity of the grains' own height bin in the same frame;
- at the intruder's height, in the slab |h - h_I| < r0 around it: the grains farther than
  r0 from the intruder ("far"), those with r_I < r < r0 ("shell", the region 1 of Fig. 1),
  and the intruder's own fluctuation energy.

Packing fractions count each grain's cross-section (a disc of its radius in D = 2, its
volume in D = 3). In the shell the grains' exact overlap with the annulus r_I < r < r0 is
used: counting whole grains by their centres would make the shell look dilute only
because no centre can come closer than r_I + r_grain to the intruder.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Frames:
    """A run's frames: F snapshots of the same n mobile grains (the intruder among them).

    t : (F,) time since the drive started [s]; pos, vel : (F, n, D) [cm, cm/s];
    radius, mass : (n,) [cm, g]; intruder : index of the intruder in 0..n-1;
    width : cell width [cm] (both horizontal directions in D = 3); periodic : side boundary.
    """

    t: np.ndarray
    pos: np.ndarray
    vel: np.ndarray
    radius: np.ndarray
    mass: np.ndarray
    intruder: int
    width: float
    periodic: bool

    @property
    def D(self) -> int:
        return self.pos.shape[2]

    @property
    def grains(self) -> np.ndarray:
        """Indices of the small grains (every mobile particle but the intruder)."""
        return np.delete(np.arange(self.pos.shape[1]), self.intruder)


def cross_section(radius: np.ndarray, D: int) -> np.ndarray:
    """Area (D = 2: a sphere cut through its centre) or volume (D = 3) of a grain."""
    return math.pi * radius**2 if D == 2 else 4.0 / 3.0 * math.pi * radius**3


def ball_measure(R, D: int):
    """Area of a disc (D = 2) or volume of a ball (D = 3) of radius R."""
    R = np.asarray(R, dtype=float)
    return math.pi * R**2 if D == 2 else 4.0 / 3.0 * math.pi * R**3


def overlap_with_ball(a: np.ndarray, R, c: np.ndarray, D: int) -> np.ndarray:
    """Area (D = 2) or volume (D = 3) of the intersection of a ball of radius a with a ball
    of radius R whose centre is at distance c: the lens formulas of two circles / spheres.
    a, R and c broadcast together (R an array too: every grain against every bin edge at once)."""
    a, c, R = np.broadcast_arrays(np.asarray(a, float), np.asarray(c, float), np.asarray(R, float))
    out = np.zeros(a.shape)
    inside = c <= np.abs(R - a)  # one ball inside the other
    out[inside] = ball_measure(np.minimum(a[inside], R[inside]), D)
    lens = (c < R + a) & ~inside
    if np.any(lens):
        aa, cc, RR = a[lens], c[lens], R[lens]
        if D == 2:
            x = np.clip((cc**2 + aa**2 - RR**2) / (2 * cc * aa), -1, 1)
            y = np.clip((cc**2 + RR**2 - aa**2) / (2 * cc * RR), -1, 1)
            k = (-cc + aa + RR) * (cc + aa - RR) * (cc - aa + RR) * (cc + aa + RR)
            out[lens] = aa**2 * np.arccos(x) + RR**2 * np.arccos(y) - 0.5 * np.sqrt(np.maximum(k, 0.0))
        else:
            out[lens] = (math.pi * (RR + aa - cc) ** 2
                         * (cc**2 + 2 * cc * aa - 3 * aa**2 + 2 * cc * RR + 6 * aa * RR - 3 * RR**2) / (12 * cc))
    return out


def separation(frames: Frames, f: int, points: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """Vectors from ``centre`` to ``points`` in frame f, horizontal minimum image if periodic."""
    sep = points - centre
    if frames.periodic:
        sep[..., :-1] -= frames.width * np.round(sep[..., :-1] / frames.width)
    return sep


def window_average(t: np.ndarray, values: np.ndarray, frames_per_window: int):
    """Means over consecutive windows of ``frames_per_window`` frames (the incomplete last
    window dropped): the window's mid time and the mean of ``values`` (last axis = frames)."""
    n = (len(t) // frames_per_window) * frames_per_window
    tw = t[:n].reshape(-1, frames_per_window).mean(axis=1)
    with warnings.catch_warnings():  # a window with no valid frame is NaN
        warnings.simplefilter("ignore", RuntimeWarning)
        vw = np.nanmean(np.asarray(values)[..., :n].reshape(*np.shape(values)[:-1], -1, frames_per_window), axis=-1)
    return tw, vw


def linear_fit(t: np.ndarray, z: np.ndarray):
    """Least-squares slope of z(t) and its standard error (None for fewer than 3 points)."""
    if len(t) < 3:
        return math.nan, math.nan
    A = np.vstack([t - t.mean(), np.ones_like(t)]).T
    coef, *_ = np.linalg.lstsq(A, z, rcond=None)
    resid = z - A @ coef
    s2 = resid @ resid / (len(t) - 2)
    return float(coef[0]), float(math.sqrt(s2 / np.sum((t - t.mean()) ** 2)))


def block_mean(values: np.ndarray, blocks: int = 5):
    """Mean of a time series and its standard error from ``blocks`` contiguous blocks
    (the frames of a run are correlated; blocks of a second or more are nearly independent)."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if len(v) < blocks:
        return (float(v.mean()) if len(v) else math.nan), math.nan
    means = np.array([b.mean() for b in np.array_split(v, blocks)])
    return float(v.mean()), float(means.std(ddof=1) / math.sqrt(blocks))


def fluctuation_energy(vel: np.ndarray, mass: np.ndarray, members: np.ndarray):
    """Sum of m |v - <v>|^2 over ``members`` (a boolean mask) and the number of degrees of
    freedom it carries, with <v> the members' own mean velocity; the sum over n grains of a
    sample mean loses one grain's worth, so the count is (n - 1) grains."""
    n = int(members.sum())
    if n < 2:
        return 0.0, 0
    v = vel[members]
    dv = v - v.mean(axis=0)
    return float(np.sum(mass[members] * np.sum(dv**2, axis=1))), n - 1


def height_profiles(frames: Frames, bin_height: float, top: float):
    """Cycle-averaged T(h) [erg] and nu(h) of the small grains in bins of ``bin_height``
    from the floor's rest height 0 to ``top``, over all frames given (whole periods).

    In each frame and bin the bin's mean velocity is subtracted before the fluctuation
    energy is taken (the bed's oscillation with the floor is mean flow, not temperature).
    """
    D, g = frames.D, frames.grains
    edges = np.arange(0.0, top + bin_height, bin_height)
    nb = len(edges) - 1
    energy, dof, area = np.zeros(nb), np.zeros(nb), np.zeros(nb)
    sections = cross_section(frames.radius[g], D)
    for f in range(len(frames.t)):
        h = frames.pos[f, g, -1]
        b = np.digitize(h, edges) - 1
        ok = (b >= 0) & (b < nb)
        np.add.at(area, b[ok], sections[ok])
        for k in np.unique(b[ok]):
            e, n = fluctuation_energy(frames.vel[f, g], frames.mass[g], b == k)
            energy[k] += e
            dof[k] += n
    slab = bin_height * frames.width ** (D - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        T = np.where(dof > 0, energy / (D * dof), np.nan)
    nu = area / (slab * len(frames.t))
    return 0.5 * (edges[1:] + edges[:-1]), T, nu


def local_fields(frames: Frames, r_I: float, r0: float):
    """Per frame, around the intruder: T_far, T_shell, T_intruder [erg], nu_far, nu_shell.

    The slab is |h - h_I| < r0 over the whole width; its grains' mean velocity is the local
    mean flow, subtracted before any fluctuation energy is taken (from the intruder's too).
    "far": grains in the slab farther than r0 from the intruder's centre; "shell": the grains
    overlapping the annulus r_I < r < r0, each weighted by its overlap with it. nu_far counts centres (unbiased away from the intruder) and is NaN in a
    frame whose slab reaches below the floor's rest height 0 (its area would count space no
    grain can fill); nu_shell is the exact overlap of the grains with the annulus (see the
    module's docstring).

    T_intruder is m_I |v_I - <v>|^2 / D with <v> the slab's sample mean, so it includes the
    sample mean's own variance, about T m_I / (n m_F) for n grains in the slab if the
    intruder's velocity is independent of it: a bias of order T_far at phi = 4 (m_I = 64 m_F,
    n ~ 150), small against the measured T_intruder / T_far (docs/dem.md).
    """
    D, g = frames.D, frames.grains
    mass, rad = frames.mass[g], frames.radius[g]
    sections = cross_section(rad, D)
    W = frames.width
    shell_measure = ball_measure(r0, D) - ball_measure(r_I, D)
    out = {k: np.full(len(frames.t), np.nan) for k in ("T_far", "T_shell", "T_intruder", "nu_far", "nu_shell")}
    for f in range(len(frames.t)):
        centre = frames.pos[f, frames.intruder]
        sep = separation(frames, f, frames.pos[f, g], centre)
        r = np.sqrt(np.sum(sep**2, axis=1))
        slab = np.abs(sep[:, -1]) < r0
        if slab.sum() < 3:
            continue
        v = frames.vel[f, g]
        mean = v[slab].mean(axis=0)
        n = int(slab.sum())
        correction = n / (n - 1)  # the slab's mean is estimated from the same grains
        energy = mass * np.sum((v - mean) ** 2, axis=1)
        far = slab & (r > r0)
        if far.any():
            out["T_far"][f] = correction * np.mean(energy[far]) / D
        # the shell's grains: every grain overlapping the annulus, weighted by its overlap (as
        # in nu_shell); a shell thinner than a grain (phi = 1) still holds its neighbours
        near = r < r0 + rad
        weight = np.zeros(len(r))
        weight[near] = (overlap_with_ball(rad[near], r0, r[near], D) - overlap_with_ball(rad[near], r_I, r[near], D))
        if weight.sum() > 0:
            out["T_shell"][f] = correction * np.sum(weight * energy) / (D * weight.sum())
        dv = frames.vel[f, frames.intruder] - mean
        out["T_intruder"][f] = frames.mass[frames.intruder] * float(dv @ dv) / D
        # far region: the slab (height 2 r0, full width) less the part of the r0-ball inside it
        slab_measure = 2 * r0 * W ** (D - 1) - ball_measure(r0, D)
        if centre[-1] - r0 >= 0.0:
            out["nu_far"][f] = sections[slab & (r > r0)].sum() / slab_measure
        out["nu_shell"][f] = weight.sum() / shell_measure
    return out


def bed_surface(frames: Frames, per_layer: int) -> np.ndarray:
    """Height of the bed's free surface per frame: the mean top (h + r) of the ``per_layer``
    highest small grains, i.e. of the top layer."""
    g = frames.grains
    tops = frames.pos[:, g, -1] + frames.radius[g]
    k = min(per_layer, len(g))
    return np.sort(tops, axis=1)[:, -k:].mean(axis=1)


def rise(tw: np.ndarray, zw: np.ndarray, sw: np.ndarray, *, r_I: float, d: float, transient_s: float) -> dict:
    """The intruder's rise from its cycle-averaged height zw(tw) and the bed's surface sw(tw).

    The measured part starts after ``transient_s`` and ends with the run, or when the
    intruder has reached the surface (its top within one grain diameter ``d`` of the top
    layer's mean top). The climb is from the start level (the mean of the measured part's
    first three windows) to the final level (the median of its last half, or the height
    where the intruder reached the surface). The rising part is where the intruder climbs:
    from ``transient_s`` until the cycle-averaged z first comes within 10 % of the final level. The rise
    velocity is the least-squares slope of the cycle-averaged z over the rising part (its
    error the fit's standard error, which ignores correlations between windows; the seeds'
    spread is the error the stage reports for a phi). An intruder that climbs less than
    ``d`` has no rising part: its slope is taken over the whole measured part.
    """
    measured = tw >= transient_s
    reached = np.nonzero((zw + r_I >= sw - d) & measured)[0]
    t_surface = float(tw[reached[0]]) if len(reached) else math.nan
    end = t_surface if len(reached) else float(tw[-1])
    measured &= tw <= end
    zm = zw[measured]
    if len(zm) < 3:  # too short a run to say anything about a rise
        nan = math.nan
        return {"rise_velocity_cm_s": nan, "rise_velocity_err": nan, "rise_height_cm": nan, "z_start_cm": nan,
                "z_final_cm": nan, "t_rise_end_s": nan, "t_surface_s": t_surface, "surface_cm": nan,
                "measured_from_s": float(transient_s), "measured_to_s": end}
    z_start = float(zm[:3].mean())
    z_final = float(zw[reached[0]]) if len(reached) else float(np.median(zm[len(zm) // 2:]))
    climb = z_final - z_start
    rising = measured.copy()
    if climb >= d:
        climbed = np.nonzero(measured & (zw >= z_start + 0.9 * climb))[0]
        rising &= tw <= tw[climbed[0]]
    velocity, velocity_err = linear_fit(tw[rising], zw[rising])
    return {"rise_velocity_cm_s": velocity, "rise_velocity_err": velocity_err, "rise_height_cm": climb,
            "z_start_cm": z_start, "z_final_cm": z_final, "t_rise_end_s": float(tw[rising][-1]),
            "t_surface_s": t_surface, "surface_cm": float(np.median(sw[measured])),
            "measured_from_s": float(transient_s), "measured_to_s": end}


def measure(frames: Frames, *, r_I: float, r0: float, d: float, per_layer: int, frames_per_period: int,
            transient_s: float, profile_top: float):
    """Everything one run measures.

    Returns (summary, trajectory, profile): ``summary`` a dict of scalars with their
    standard errors (the rise, see :func:`rise`; the local fields of :func:`local_fields`
    averaged over the measured part, with block errors); ``trajectory`` a dict of arrays,
    one row per two-period window (t, z at phase 0, cycle-averaged z, the bed's surface,
    and the local fields averaged over the window); ``profile`` a dict of arrays, T(h) and
    nu(h) over the measured part.
    """
    window = 2 * frames_per_period
    z = frames.pos[:, frames.intruder, -1]
    tw, zw = window_average(frames.t, z, window)
    z_phase = z[: len(tw) * window : window]
    _, sw = window_average(frames.t, bed_surface(frames, per_layer), window)
    summary = rise(tw, zw, sw, r_I=r_I, d=d, transient_s=transient_s)
    in_window = (frames.t >= transient_s) & (frames.t <= summary["measured_to_s"])
    local = local_fields(frames, r_I, r0)
    for name, series in local.items():
        unit = "_erg" if name.startswith("T_") else ""
        mean, err = block_mean(series[in_window])
        summary[f"{name}{unit}"] = mean
        summary[f"{name}_err"] = err
    _, gw = window_average(frames.t, frames.pos[:, frames.grains, -1].mean(axis=1), window)
    trajectory = {"t": tw, "z_phase0": z_phase, "z_mean": zw, "surface": sw, "z_grains": gw}
    for name, series in local.items():
        trajectory[name] = window_average(frames.t, series, window)[1]
    sub = Frames(t=frames.t[in_window], pos=frames.pos[in_window], vel=frames.vel[in_window],
                 radius=frames.radius, mass=frames.mass, intruder=frames.intruder, width=frames.width,
                 periodic=frames.periodic)
    h, T, nu = height_profiles(sub, d, profile_top)
    return summary, trajectory, {"h": h, "T": T, "nu": nu}
