"""The drag on the intruder in the DEM: run names, the sweep the config asks for, the committed data.

data/dem/drag/runs.csv          one row per run: its box, what it measured (with errors), provenance
data/dem/drag/relaxation.csv    U in consecutive windows from the force's start, per run
data/dem/drag/correlations.csv  the intruder's velocity autocorrelation to its cutoff, per F = 0 run
data/dem/drag/inputs/           in.RUN, the LAMMPS input scripts as they ran
data/dem/drag/starts/           RUN.start.csv: the first steps of a few atoms (the rerun check)

A point is (D, phi, e, nu_set, r0_ratio): the paper's scene with a free intruder
(:class:`brazilnut.dem.gas.GasBox`, the ``dem_scene:`` block's defaults under the ``dem_drag:``
block's), one run per force of the point's list (F = 0 among them), the i-th with seed
``seed + i``. docs/dem-drag.md.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from brazilnut.dem import gas_input
from brazilnut.dem.drag import autocorrelation, diffusion_coefficient, drift, intruder_temperature
from brazilnut.dem.gas import DRAG_KEYS, GasBox
from brazilnut.dem.gas_analysis import summarise
from brazilnut.dem.radial import RadialBins, frame_sums

from .scene import BOX_KEYS as SCENE_BOX_KEYS
from .scene import publish_tables, write_table

#: Keys of a GasBox a drag run's row carries (the scene's and the drag's own).
BOX_KEYS = (*SCENE_BOX_KEYS, *DRAG_KEYS)

#: The point's keys, in the order of its name.
POINT_KEYS = ("D", "phi", "e", "nu", "r0_ratio")

DATA = "data/dem/drag"


def run_name(D: int, phi: float, e: float, nu: float, r0_ratio: float, force: float, seed: int) -> str:
    """``3d_phi4_e1_nu0.25_r2_F900_s2``: the point, the force in dyn, the seed."""
    return f"{D}d_phi{phi:g}_e{e:g}_nu{nu:g}_r{r0_ratio:g}_F{force:g}_s{seed}"


def sweep(block: dict, scene_defaults: dict) -> dict:
    """Every run the ``dem_drag:`` block asks for, stage by stage and in the config's order:
    name -> {"point": (D, phi, e, nu, r0_ratio), "stage": int, "box": GasBox keyword arguments}.

    A box is the scene's defaults, then the drag's defaults, then the point's own keys of a box
    (sim_time_s, ...): the scene's T_set, kn and bath unless a point says otherwise. A point's
    sim_time_s may be a list, one length per force."""
    runs = []
    for order, point in enumerate(block["points"].values()):
        point = dict(point)
        stage = int(point.pop("stage", 1))
        forces = [float(f) for f in point.pop("forces")]
        at = {k: point.pop(k) for k in POINT_KEYS}
        keys = {k: scene_defaults[k] for k in SCENE_BOX_KEYS if k in scene_defaults}
        keys.update(block["defaults"])
        keys.update(point)
        lengths = keys.pop("sim_time_s")
        lengths = lengths if isinstance(lengths, list) else [lengths] * len(forces)
        if len(lengths) != len(forces):
            raise ValueError(f"dem_drag: a point at {at} has {len(forces)} forces and {len(lengths)} sim_time_s")
        for i, force in enumerate(forces):
            seed = int(block["seed"]) + i
            name = run_name(int(at["D"]), float(at["phi"]), float(at["e"]), float(at["nu"]), float(at["r0_ratio"]),
                            force, seed)
            box = {"D": int(at["D"]), "phi": float(at["phi"]), "e": float(at["e"]), "nu": float(at["nu"]),
                   "intruder": "free", "seed": seed, **keys, "sim_time_s": float(lengths[i]),
                   "r0_ratio": float(at["r0_ratio"]), "force_dyn": force}
            spec = {"point": (int(at["D"]), float(at["phi"]), float(at["e"]), float(at["nu"]), float(at["r0_ratio"])),
                    "stage": stage, "box": box}
            runs.append((stage, order, i, name, spec))
    names = [r[3] for r in runs]
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise ValueError(f"dem_drag: the runs {', '.join(twice)} are asked for twice")
    return {name: spec for *_, name, spec in sorted(runs, key=lambda r: r[:3])}


def box_from_row(row) -> GasBox:
    """The box a row of runs.csv was run with (its keys round-trip: FLOAT_FORMAT)."""
    keys = {k: row[k] for k in BOX_KEYS}
    for k in ("box_d", "r0_ratio", "series_every_s"):
        keys[k] = None if pd.isna(keys[k]) else float(keys[k])
    keys["thermostat_zero"] = bool(keys["thermostat_zero"])
    return GasBox(D=int(row["D"]), phi=float(row["phi"]), e=float(row["e"]), nu=float(row["nu_set"]),
                  intruder="free", seed=int(row["seed"]), **keys)


# ---- the engine job's side: the dump and the series as LAMMPS writes them ------------------------
def read_series(path, D: int):
    """series.RUN of :func:`brazilnut.dem.gas_input.series_lines`: (steps, v_I (n, D), v_b (n, D), n_bath)."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    expected = 1 + len(gas_input.SERIES_COLUMNS[D])
    if data.shape[1] != expected:
        raise ValueError(f"{path}: {data.shape[1]} columns, expected {expected} (step, {gas_input.SERIES_COLUMNS[D]})")
    return data[:, 0].astype(np.int64), data[:, 1:1 + D], data[:, 1 + D:1 + 2 * D], data[:, -1]


def reduce_frames(frames, box: GasBox, bins: RadialBins):
    """The dump's frames (an iterator of (step, data) with gas_input.DUMP_COLUMNS) reduced one at a
    time to radial sums around the intruder (:func:`brazilnut.dem.radial.frame_sums`).

    Returns (t (F,), stacked sums, the largest |z| or |vz| in D = 2, grains in the first frame)."""
    cols = gas_input.DUMP_COLUMNS
    D = box.D
    t, sums, out_of_plane, first = [], [], 0.0, None
    for step, frame in frames:
        kind, radius = frame[:, cols.index("type")], frame[:, cols.index("radius")]
        pos = frame[:, [cols.index(c) for c in ("x", "y", "z")[:D]]]
        vel = frame[:, [cols.index(c) for c in ("vx", "vy", "vz")[:D]]]
        if D == 2:
            out_of_plane = max(out_of_plane, float(np.abs(frame[:, [cols.index("z"), cols.index("vz")]]).max()))
        grain = kind == 1
        if first is None:
            first = int(grain.sum())
        mass = 4.0 / 3.0 * np.pi * box.rho * radius**3
        intruder = int(np.flatnonzero(kind == 2)[0])
        sums.append(frame_sums(pos, vel, mass, radius, grain, pos[intruder], box.box_cm, bins, intruder))
        t.append(step * box.dt)
    stacked = {key: np.array([s[key] for s in sums]) for key in sums[0]}
    return np.array(t), stacked, out_of_plane, first


def bins_of(box: GasBox) -> RadialBins:
    """The fine radial bins of a drag run: from the intruder's surface to r0 + margin."""
    return RadialBins.spanning(box.r_I, box.r0 + box.margin * box.d, box.r_F, box.D)


# ---- the measurement ------------------------------------------------------------------------------
def measure(box: GasBox, series, frames_t, sums, bins: RadialBins, analysis: dict):
    """What one drag run measured: its summary row (dict), U in windows (relaxation table) and,
    at F = 0, the velocity autocorrelation to its cutoff (correlation table, else None).

    series = (steps, v_I, v_b, n_bath) of :func:`read_series`; frames_t, sums the frames' radial sums.
    analysis: blocks, cutoff_factor, window_s (the config's ``dem_drag: analysis:``)."""
    steps, v_I, v_b, nb = series
    t = steps * box.dt
    keep = t >= box.measured_from_s - 1e-12
    blocks = int(analysis["blocks"])
    h = box.series_steps * box.dt
    vI, vb = v_I[keep], v_b[keep]
    row = {"samples": int(keep.sum()), "sample_every_s": h}
    diff = diffusion_coefficient(vI, h, float(analysis["cutoff_factor"]))
    lag = diff.pop("cutoff_lag")
    row.update(drift(vI, vb, blocks, lag))
    F = box.force_dyn
    n_bath = float(nb[keep].mean())
    row["n_bath"] = n_bath
    row["v_bath_expected"] = F * box.thermostat_damp_s / (box.m_F * n_bath)
    if F != 0:
        row["zeta"] = F / row["U"]
        row["zeta_err"] = abs(F) * row["U_err"] / row["U"] ** 2
    else:
        row["zeta"], row["zeta_err"] = math.nan, math.nan
    row["T_I_erg"], row["T_I_err"] = intruder_temperature(vI, box.m_I, blocks, lag)
    row.update(diff)
    row["zeta_einstein"] = row["T_I_erg"] / diff["D_I"]
    row["zeta_einstein_err"] = row["zeta_einstein"] * math.hypot(row["T_I_err"] / row["T_I_erg"],
                                                                 diff["D_I_err"] / diff["D_I"])
    # the two halves of the measurement: U's drift, in their combined errors (has it settled?)
    halves = [drift(vI[p], vb[p], max(2, blocks // 2), lag) for p in np.array_split(np.arange(len(vI)), 2)]
    row["drift_sigma"] = (halves[1]["U"] - halves[0]["U"]) / math.hypot(halves[0]["U_err"], halves[1]["U_err"])
    # the grains next to the intruder: the shell from contact to the paper's r0 = 2 r_I (every box),
    # and the ring at the box's own r0 (the bath's edge)
    geometry = dict(r_I=box.r_I, r_F=box.r_F, D=box.D, measured_from_s=box.measured_from_s, blocks=blocks)
    near, _ = summarise(frames_t, sums, bins, r0=2.0 * box.r_I, **geometry)
    ring, _ = summarise(frames_t, sums, bins, r0=box.r0, **geometry)
    row.update({"frames": near["frames"], "nu_near": near["nu_shell"], "nu_near_err": near["nu_shell_err"],
                "T_near_erg": near["T_shell_erg"], "T_near_err": near["T_shell_err"],
                "nu_r0": ring["nu_r0"], "nu_r0_err": ring["nu_r0_err"], "T_r0_erg": ring["T_r0_erg"],
                "T_r0_err": ring["T_r0_err"]})
    # U in windows from the force's start (the end of the melt): the approach to the steady drift
    start = box.melt_steps * box.dt
    window = float(analysis["window_s"])
    edges = np.arange(start, t[-1] + window, window)
    mids, values = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (t >= lo) & (t < hi)
        if sel.sum() >= 2:
            mids.append(0.5 * (lo + hi) - start)
            values.append(float((v_I[sel, 0] - v_b[sel, 0]).mean()))
    relaxation = pd.DataFrame({"t_s": mids, "U": values})
    correlation = None
    if F == 0:
        correlation = pd.DataFrame({"lag_s": np.arange(lag + 1) * h, "C_cm2_s2": autocorrelation(vI, lag)})
    return row, relaxation, correlation


def point_mean(values, errors) -> tuple[float, float]:
    """Weighted mean of a point's runs (weights 1/err^2) and its error."""
    v, s = np.asarray(values, float), np.asarray(errors, float)
    ok = np.isfinite(v) & np.isfinite(s) & (s > 0)
    if not ok.any():
        return math.nan, math.nan
    w = 1.0 / s[ok] ** 2
    return float(np.sum(w * v[ok]) / w.sum()), float(1.0 / math.sqrt(w.sum()))


def publish(runs_csv, relaxation_csv, correlations_csv, inputs, starts, data_dir) -> None:
    """Write the drag's tables into data/dem/drag/ (:func:`common.dem.scene.publish_tables`)."""
    publish_tables(runs_csv, {"relaxation": relaxation_csv, "correlations": correlations_csv}, inputs, starts, data_dir)
