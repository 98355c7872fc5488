"""The bed under gravity in the DEM: run names, the sweep the config asks for, each run's
measurement from what the engine wrote, and the committed data.

data/dem/gravity/runs.csv                one row per steady run: its bed, what it measured (with
                                         errors), its flags and provenance
data/dem/gravity/profiles.csv            per steady run and height bin: the gas's nu, T_h, T_z,
                                         p_zz and the weight above; the intruder's P(z),
                                         <v_z^2|z> and F_c(z)/(m_I g) by its momentum balance and
                                         by LAMMPS's time-averaged contact force
data/dem/gravity/trajectories/RUN.csv    per run, every frame: t, z_I, v_z, v_x (v_y in 3D), z_F
                                         [cm, cm/s; t in s since the input's first step]
data/dem/gravity/releases.csv            per release point and time since the release: the mean
                                         z(t) and u(t) over the releases with their SE; u_s
data/dem/gravity/friction.csv            per friction run: the push, the drift and gamma
data/dem/gravity/engine.csv              per run of every kind: steps, grain-steps, engine time
data/dem/gravity/inputs/in.RUN           the LAMMPS input scripts as they ran
data/dem/gravity/starts/RUN.start.csv    the first steps of a few atoms (the rerun check)

A point is (D, drive, phi, s, e). Its steady runs (one per seed) measure where the intruder
sits; a release point's one run releases it ``releases`` times; a friction run holds it at one
height and pushes it sideways; the vibrated drive's scan runs a grain-sized intruder at each
(Gamma, f) of the scan; a variant changes one key at one point (the convergence study).
"""

from __future__ import annotations

import json
import math
import shutil
from dataclasses import fields
from pathlib import Path

import numpy as np
import pandas as pd

from brazilnut.dem import gravity_analysis as ga
from brazilnut.dem import gravity_input
from brazilnut.dem.gravity import GravityBed

from .scene import publish_run_files, write_table

#: Keys of a GravityBed the config sets over its ``defaults`` (every field but the point's and the mode).
POINT_KEYS = ("D", "drive", "phi", "s", "e")
BED_KEYS = tuple(f.name for f in fields(GravityBed) if f.name not in (*POINT_KEYS, "seed", "mode"))
KINDS = ("steady", "scan", "variant", "release", "friction")
#: Columns of a committed trajectory; D = 3 adds v_y.
TRAJECTORY_COLUMNS = {2: ("t", "z_I", "v_z", "v_x", "z_F"), 3: ("t", "z_I", "v_z", "v_x", "v_y", "z_F")}
TRAJECTORY_FORMAT = "%.7g"
#: The intruder is outside the gas where the packing is below this share of the bulk's: a vibrated
#: run whose intruder spends most of its time there is thrown, not carried (``floor_driven``).
OUTSIDE_GAS = 0.1
#: Grain diameters above the floor's reach below which the gas's momentum balance is not checked.
BALANCE_FLOOR_MARGIN_D = 3.0


def run_name(D: int, drive: str, phi: float, s: float, e: float, seed: int, tag: str = "") -> str:
    """``2d_bath_phi4_s0.25_e0.85_seed1``; a release, friction, scan or variant run adds its tag
    before the seed (``..._release_seed1``, ``..._friction_h10_seed1``, ``..._kn10_seed1``)."""
    stem = f"{D}d_{drive}_phi{phi:g}_s{s:g}_e{e:g}"
    return f"{stem}_{tag}_seed{seed}" if tag else f"{stem}_seed{seed}"


def _by_phi(table) -> dict:
    """A {phi: value} block of the config, its keys as floats."""
    return {float(k): v for k, v in (table or {}).items()}


def sweep(block: dict) -> dict:
    """Every run the ``dem_gravity:`` block asks for, in the order of the block:
    name -> {"kind", "stage", "point": (D, drive, phi, s, e), "variant", "bed": GravityBed keywords}."""
    defaults = {k: v for k, v in block["defaults"].items() if k in BED_KEYS}
    drives = block.get("drives", {})
    seeds = [int(s) for s in block["seeds"]]
    close_seeds = [int(s) for s in block.get("close_seeds", seeds)]
    runs: dict = {}

    def add(kind, stage, D, drive, phi, s, e, seed, tag="", variant="", **keys):
        bed = {**defaults, **{k: v for k, v in drives.get(drive, {}).items() if k in BED_KEYS}, **keys}
        bed.update(D=int(D), drive=drive, phi=float(phi), s=float(s), e=float(e), seed=int(seed),
                   mode={"release": "release", "friction": "friction"}.get(kind, "steady"))
        name = run_name(int(D), drive, float(phi), float(s), float(e), int(seed), tag)
        if name in runs:
            runs[name]["stage"] = min(runs[name]["stage"], int(stage))
            return
        runs[name] = {"kind": kind, "stage": int(stage), "point": (int(D), drive, float(phi), float(s), float(e)),
                      "variant": variant, "bed": bed}

    scan = block.get("scan")
    if scan:
        at = scan["at"]
        for state in scan["states"]:
            tag = f"scan_G{state['Gamma']:g}_f{state['f_hz']:g}"
            add("scan", scan.get("stage", 1), at["D"], "vibrated", at["phi"], at["s"], at["e"], seeds[0], tag=tag,
                variant=tag, **{**scan.get("keys", {}), **state})
    for group in block["points"].values():
        close = {phi: [float(s) for s in values] for phi, values in _by_phi(group.get("close")).items()}
        added = {phi: [float(s) for s in values] for phi, values in _by_phi(group.get("close_added")).items()}
        first_stage = group.get("stage", 2)
        for phi, svalues in _by_phi(group["s"]).items():
            for s in svalues:
                is_close, is_added = float(s) in close.get(phi, []), float(s) in added.get(phi, [])
                chosen = close_seeds if is_close or is_added else seeds
                for seed in chosen:  # the close points' further seeds may come in a later stage
                    if seed in seeds:
                        stage = first_stage
                    elif is_close:
                        stage = group.get("close_stage", first_stage)
                    else:
                        stage = group.get("close_added_stage", group.get("close_stage", first_stage))
                    add("steady", stage, group["D"], group["drive"], phi, s, group["e"], seed, **group.get("keys", {}))
    for group in (block.get("releases") or {}).values():
        for phi, entries in _by_phi(group["at"]).items():
            for entry in entries:
                keys = {**group.get("keys", {}), **{k: v for k, v in entry.items() if k != "s"}}
                add("release", group.get("stage", 3), group["D"], group["drive"], phi, entry["s"], group["e"], seeds[0],
                    tag="release", **keys)
    for group in (block.get("friction") or {}).values():
        for h in group["heights_d"]:
            add("friction", group.get("stage", 3), group["D"], group["drive"], group["phi"], group["s"], group["e"],
                seeds[0], tag=f"friction_h{h:g}", variant=f"h{h:g}", hold_d=float(h), **group.get("keys", {}))
    for variant, changes in (block.get("variants") or {}).items():
        changes = dict(changes)
        stage, at = int(changes.pop("stage", 3)), changes.pop("at")
        add("variant", stage, at["D"], at["drive"], at["phi"], at["s"], at["e"], seeds[0], tag=variant,
            variant=variant, **changes)
    for name in not_run(block, runs):
        del runs[name]
    return runs


def not_run(block: dict, runs: dict | None = None) -> dict:
    """The block's ``not_run``: runs the sweep asks for that the engine cannot complete at the
    bed's contact parameters, name -> why (docs/dem-gravity.md). Each must name a run of the sweep
    and give its reason; the sweep leaves them out, so no stage waits for them."""
    table = block.get("not_run") or {}
    if runs is None:
        runs = sweep({**block, "not_run": {}})
    for name, why in table.items():
        if name not in runs:
            raise ValueError(f"dem_gravity.not_run: {name!r} is not a run of the sweep (one of its run names)")
        if not isinstance(why, str) or not why.strip():
            raise ValueError(f"dem_gravity.not_run: {name!r} needs its reason, a non-empty string")
    return dict(table)


# -- the engine's outputs --------------------------------------------------------------------------
def read_histograms(path) -> tuple[np.ndarray, np.ndarray]:
    """``fix ave/histo`` output with ``ave one``: (the steps (C,), the counts or weights (C, B))."""
    steps, rows, current = [], [], None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            words = line.split()
            if len(words) == 6:  # TimeStep Number-of-bins Total-counts Missing-counts Min Max
                steps.append(int(words[0]))
                current = []
                rows.append(current)
            elif words:
                current.append(float(words[2]))
    return np.array(steps), np.array(rows)


def read_chunk_means(path) -> np.ndarray:
    """``fix ave/time`` output with one row per chunk: (C, values) after LAMMPS's step."""
    return np.loadtxt(path, comments="#", ndmin=2)[:, 1:]


def reduce_gas(bed: GravityBed, dump_path, iter_dump) -> tuple[dict, np.ndarray]:
    """The gas's frames reduced, as LAMMPS's dump is read, to per-chunk sums over height bins
    (brazilnut.dem.gravity_analysis.frame_sums over the grains): (sums {key: (C, B)}, frames (C,))."""
    D, edges = bed.D, bed.height_edges
    C = bed.run_steps // bed.chunk_steps
    sums = {k: np.zeros((C, len(edges) - 1)) for k in ga.SUM_KEYS}
    frames = np.zeros(C)
    cols = gravity_input.DUMP_COLUMNS[D]
    for step, frame in iter_dump(dump_path, cols):
        chunk = (step - bed.warmup_steps) // bed.chunk_steps
        if not 0 <= chunk < C:  # the frame at the run's last step opens no chunk
            continue
        grains = frame[:, 1] == 1
        z, v, stress = frame[grains, 2], frame[grains][:, 3:3 + D], frame[grains][:, 3 + D:]
        n = len(z)
        one = ga.frame_sums(z, v, np.full(n, bed.m_F), np.full(n, bed.r_F), stress[:, :D - 1].sum(axis=1),
                            stress[:, D - 1], edges, D)
        for key in ga.SUM_KEYS:
            sums[key][chunk] += one[key]
        frames[chunk] += 1
    return sums, frames


def trajectory_table(bed: GravityBed, traj_path) -> pd.DataFrame:
    """traj.RUN (LAMMPS's step, then the intruder's and grains' columns) as the committed
    trajectory: t = step dt [s since the first step]."""
    raw = np.loadtxt(traj_path, comments="#", ndmin=2)
    table = pd.DataFrame(raw[:, 1:], columns=TRAJECTORY_COLUMNS[bed.D][1:])
    table.insert(0, "t", raw[:, 0] * bed.dt)
    return table


def write_trajectory(table: pd.DataFrame, path) -> None:
    table.to_csv(path, index=False, float_format=TRAJECTORY_FORMAT, lineterminator="\n")


# -- a steady run's measurement ----------------------------------------------------------------------
def _probabilities(P_bin, edges, centres, r_reach):
    """From the intruder's per-bin probabilities: P(|z_I - z| < r_reach) and P(z_I > z) at each centre."""
    cdf = np.concatenate([[0.0], np.cumsum(P_bin)])

    def upto(z):
        return np.interp(z, edges, cdf)

    return upto(centres + r_reach) - upto(centres - r_reach), cdf[-1] - upto(centres)


def measure_steady(bed: GravityBed, sums: dict, frames, force_sums, force_counts, floor_means, trajectory: pd.DataFrame,
                   force_margin_d: float) -> tuple[dict, pd.DataFrame]:
    """One steady run's summary row and height profiles (the docstring of
    brazilnut.dem.gravity_analysis says what each is)."""
    D, d, edges = bed.D, bed.d, bed.height_edges
    centres = 0.5 * (edges[1:] + edges[:-1])
    measured = trajectory[trajectory["t"] >= bed.measured_from_s - 1e-9]
    z_I, v_z, z_F = (measured[c].to_numpy(float) for c in ("z_I", "v_z", "z_F"))
    v_h = measured[["v_x", "v_y"][:D - 1]].to_numpy(float)
    length = len(measured) * bed.frame_every_s
    tau = ga.correlation_time(z_I - z_F, bed.frame_every_s)
    blocks, long_enough = ga.intruder_blocks(tau, length)
    z_rel, z_rel_err = ga.segregation(z_I, z_F, blocks, d)
    gas = ga.gas_profiles(sums, frames, edges, bed.footprint, D)
    intruder = ga.intruder_profiles(z_I, v_z, edges, bed.g, blocks)
    lammps = ga.contact_force_profile(force_sums, force_counts, bed.m_I * bed.g, ga.MAX_BLOCKS)
    P_bin = intruder["P"] * np.diff(edges)
    k = np.searchsorted(edges, z_I, side="right") - 1
    k = np.where((k >= 0) & (k < len(centres)), k, -1)
    share = bed.m_I / (bed.m_I + bed.n_grains * bed.m_F) if bed.drive == "vibrated" else 0.0
    T_ratio, T_ratio_err, T_F_at = ga.temperature_ratio(v_h, gas["T_h"], k, bed.m_I, D, blocks, share)
    reach, above = _probabilities(P_bin, edges, centres, bed.r_I + d)
    bulk = (centres > bed.floor_reach + d) & (gas["nu"] >= ga.BULK_NU)
    # the pressure from per-atom stresses is smeared over a grain's contacts, so the floor's layering
    # (a few diameters) is left out of the balance
    layered = centres <= bed.floor_reach + BALANCE_FLOOR_MARGIN_D * d
    balance, weight = ga.momentum_balance(gas, centres, bed.g, reach, above, bed.m_I, bed.footprint, bulk & ~layered)
    margin = force_margin_d * d
    agreement = ga.force_agreement({**intruder, **lammps}, centres, bed.floor_reach, bed.r_I, margin)
    drift = ga.halves_drift(sums, frames, edges, bed.footprint, D, bulk)
    condensed = ga.condensation(gas["nu"], centres, bed.floor_reach, d, intruder["P"], D)
    flight = ga.flight_gas_share(z_I, v_z, bed.floor_reach + bed.r_I + margin, bed.g, blocks, d / ga.BINS_PER_D)
    def bulk_numbers(w, wmh2, wmz2, wmz, wm, count):
        """The bulk packing and the packing-weighted T_h and T_z over the bulk bins, from sums."""
        nu_ = w / (count * np.diff(edges) * bed.footprint)
        with np.errstate(invalid="ignore", divide="ignore"):
            th, tz = wmh2 / ((D - 1) * w), (wmz2 - wmz**2 / wm) / w
            return (ga.bulk_packing(nu_, centres, bed.floor_reach),
                    float(np.nansum((nu_ * th)[bulk]) / np.nansum(nu_[bulk])),
                    float(np.nansum((nu_ * tz)[bulk]) / np.nansum(nu_[bulk])))

    keys = ("w", "wmh2", "wmz2", "wmz", "wm")
    nu_bulk, T_bulk, T_z_bulk = bulk_numbers(*(np.asarray(sums[k]).sum(axis=0) for k in keys), np.sum(frames))
    per_block = [bulk_numbers(*(np.asarray(sums[k])[p].sum(axis=0) for k in keys), np.sum(np.asarray(frames)[p]))
                 for p in np.array_split(np.arange(len(frames)), min(ga.MAX_BLOCKS, len(frames)))]
    nu_bulk_err, T_bulk_err, T_z_bulk_err = (float(x) for x in ga.block_se(np.array(per_block)))
    nu = np.nan_to_num(gas["nu"])
    top = np.max(np.flatnonzero(nu >= 0.01 * nu.max())) if nu.max() > 0 else len(nu) - 1
    t_coll = float(bed.collision_time(nu_bulk, T_bulk))
    fluid = ga.FLUID_NU[0] <= nu_bulk <= ga.FLUID_NU[1]
    stationary = bool(drift["drift_chi2_nu"] < 2.0 and drift["drift_chi2_T_h"] < 2.0)  # NaN (too short): not
    means = np.asarray(floor_means, float)
    floor = means[:, 0] / (bed.m_I * bed.g)
    floor_share = float(floor.mean())
    floor_share_err = float(ga.block_se([p.mean() for p in np.array_split(floor, min(ga.MAX_BLOCKS, len(floor)))]))
    contacts = ga.contact_rates(means[:, 2], means[:, 3], bed.grain_intruder_contact_time,
                                bed.floor_intruder_contact_time)
    with np.errstate(invalid="ignore"):
        outside = np.nan_to_num(gas["nu"]) < OUTSIDE_GAS * nu_bulk
    above_gas = float(np.sum(P_bin[outside]))
    at_ceiling = float(np.mean(z_I + bed.r_I > bed.ceiling - d))
    floor_driven = bool(bed.drive == "vibrated" and (contacts["collisions_per_flight"] < 1.0 or above_gas > 0.5))
    summary = {
        "measured_from_s": bed.measured_from_s, "measured_s": length, "frames": len(measured),
        "z_rel_d": z_rel, "z_rel_err_d": z_rel_err, "z_I_d": float(z_I.mean() / d), "z_F_d": float(z_F.mean() / d),
        "z_I_std_d": float(z_I.std() / d), "tau_z_s": tau, "blocks": blocks, "long_enough": bool(long_enough),
        "T_ratio": T_ratio, "T_ratio_err": T_ratio_err, "T_F_at_intruder_erg": T_F_at,
        "nu_at_intruder": float(np.nansum(P_bin * gas["nu"])), "nu_bulk": nu_bulk, "nu_bulk_err": nu_bulk_err,
        "T_bulk_erg": T_bulk, "T_bulk_err": T_bulk_err, "T_z_bulk_erg": T_z_bulk, "T_z_bulk_err": T_z_bulk_err, "collision_time_s": t_coll,
        "bath_damp_over_collision_time": bed.bath_damp_s / t_coll if bed.drive == "bath" else math.nan,
        "z_nu_1pct_d": float(centres[top] / d), "ceiling_nu_ratio": float(nu[-1] / nu.max()) if nu.max() else math.nan,
        "F_c_mean": lammps["F_c_mean"], "F_c_mean_err": lammps["F_c_mean_err"], "floor_share": floor_share,
        "floor_share_err": floor_share_err, **contacts, "outside_gas_fraction": above_gas,
        "intruder_at_ceiling_fraction": at_ceiling, **flight, **condensed, **balance,
        **agreement, **drift, "fluid": bool(fluid), "stationary": stationary, "floor_driven": floor_driven,
    }
    profile = pd.DataFrame({
        "z_lo_cm": edges[:-1], "z_hi_cm": edges[1:], "z_cm": centres,
        "nu": gas["nu"], "nu_err": gas["nu_err"], "n": gas["n"], "T_h_erg": gas["T_h"], "T_h_err": gas["T_h_err"],
        "T_z_erg": gas["T_z"], "T_z_err": gas["T_z_err"], "p_zz": gas["p_zz"], "p_zz_err": gas["p_zz_err"],
        "p_zz_contact": gas["p_zz_contact"], "p_hh": gas["p_hh"], "p_hh_err": gas["p_hh_err"],
        "weight_above": weight, "weight_above_err": bed.g * gas["mass_above_err"],
        "P_intruder": intruder["P"], "P_intruder_err": intruder["P_err"],
        "vz2_intruder": intruder["vz2"], "vz2_intruder_err": intruder["vz2_err"],
        "F_c_balance": intruder["F_c_balance"], "F_c_balance_err": intruder["F_c_balance_err"],
        "F_c_lammps": lammps["F_c_lammps"], "F_c_lammps_err": lammps["F_c_lammps_err"],
        "intruder_within_reach": reach, "balance_checked": bulk & ~layered & (reach < 0.01),
    })
    return summary, profile


def measure_friction(bed: GravityBed, trajectory: pd.DataFrame) -> dict:
    """A friction run: the intruder's drift under the push and its friction coefficient (relative to
    the grains' mean velocity where they carry the opposite force, the vibrated drive)."""
    measured = trajectory[trajectory["t"] >= bed.measured_from_s - 1e-9]
    vx = measured["v_x"].to_numpy(float)
    tau = ga.correlation_time(vx, bed.frame_every_s)
    blocks, long_enough = ga.intruder_blocks(tau, len(vx) * bed.frame_every_s)
    relative = 1.0 + bed.m_I / (bed.n_grains * bed.m_F) if bed.drive == "vibrated" else 1.0
    out = ga.friction_coefficient(vx, bed.push_force, blocks, relative)
    thermal = math.sqrt(float(np.mean(vx**2) - np.mean(vx) ** 2))
    return {"height_d": bed.hold_height / bed.d, "push_dyn": bed.push_force, "measured_from_s": bed.measured_from_s,
            "measured_s": len(vx) * bed.frame_every_s, "tau_vx_s": tau, "blocks": blocks, "long_enough": long_enough,
            **out, "v_drift_over_thermal": out["v_drift"] / thermal, "z_F_d": float(measured["z_F"].mean() / bed.d),
            "gamma_stokes_units": out["gamma"] / bed.m_I}


def steady_height(runs: pd.DataFrame, bed: GravityBed) -> tuple[float, float]:
    """The steady <z_I> [cm] of a release run's point (its steady runs' mean over seeds) and its
    error: the larger of the seeds' spread and the runs' own errors propagated (each run's from its
    height's spread over its independent samples, sigma sqrt(tau / length)); NaN without one."""
    if not len(runs):
        return math.nan, math.nan
    same = runs[(runs["kind"] == "steady") & (runs["D"] == bed.D) & (runs["drive"] == bed.drive)
                & (runs["phi"] == bed.phi) & (runs["s"] == bed.s) & (runs["e"] == bed.e)]
    if not len(same):
        return math.nan, math.nan
    z = same["z_I_d"].to_numpy(float) * bed.d
    own = same["z_I_std_d"].to_numpy(float) * bed.d * np.sqrt(same["tau_z_s"].to_numpy(float)
                                                                 / same["measured_s"].to_numpy(float))
    spread = z.std(ddof=1) / math.sqrt(len(z)) if len(z) > 1 else 0.0
    return float(z.mean()), float(max(spread, math.sqrt(np.sum(own**2)) / len(z)))


def release_table(bed: GravityBed, trajectory: pd.DataFrame, z_steady: float, z_steady_err: float,
                  window) -> pd.DataFrame:
    """A release run's mean z(t) and u(t) over its releases with their SE, t counted from each
    release, and the point's u_s over the window of fractions ``window`` of the way from the hold
    height to the steady <z_I> (z_steady, cm; NaN: no steady run), with the late z(t) (its last
    quarter) against that steady height."""
    curves = ga.release_curves(trajectory["t"].to_numpy(float), trajectory["z_I"].to_numpy(float),
                               trajectory["v_z"].to_numpy(float), bed.release_times(), bed.release_s,
                               bed.frame_every_s)
    z, v, tau = curves["z"], curves["vz"], curves["tau"]
    R = len(z)
    u = ga.settling_velocity(tau, z, bed.hold_height, z_steady, tuple(window)) if math.isfinite(z_steady) else \
        {"u_s": math.nan, "u_s_err": math.nan, "window_lo_s": math.nan, "window_hi_s": math.nan}
    late = tau >= 0.75 * tau[-1]
    late_each = z[:, late].mean(axis=1)
    d = bed.d
    return pd.DataFrame({
        "t_s": tau, "z_mean_d": z.mean(axis=0) / d, "z_se_d": z.std(axis=0, ddof=1) / math.sqrt(R) / d,
        "u_mean": v.mean(axis=0), "u_se": v.std(axis=0, ddof=1) / math.sqrt(R), "releases": R,
        "hold_d": bed.hold_height / d, "z_steady_d": z_steady / d, "z_steady_err_d": z_steady_err / d,
        "z_late_d": late_each.mean() / d, "z_late_err_d": late_each.std(ddof=1) / math.sqrt(R) / d,
        "u_s": u["u_s"], "u_s_err": u["u_s_err"], "window_lo_s": u["window_lo_s"], "window_hi_s": u["window_hi_s"],
        "window_fractions": f"{window[0]:g}-{window[1]:g}",
    })


# -- publishing ------------------------------------------------------------------------------------
TABLES = ("runs", "profiles", "releases", "friction", "engine")


def publish(tables: dict, inputs, starts, trajectories, data_dir) -> None:
    """Write the stage's tables into data/dem/gravity/ and add the new runs' inputs, starts and
    trajectories; runs.csv last (its presence means the rest is there)."""
    data_dir = Path(data_dir)
    data_dir.mkdir(parents=True, exist_ok=True)
    runs = set(pd.read_csv(tables["engine"])["run"])
    publish_run_files(inputs, data_dir / "inputs", runs, prefix="in.")
    publish_run_files(starts, data_dir / "starts", runs, suffix=".start.csv")
    publish_run_files(trajectories, data_dir / "trajectories", runs, suffix=".csv")
    for name in TABLES:
        if name != "runs":
            shutil.copyfile(tables[name], data_dir / f"{name}.csv")
    shutil.copyfile(tables["runs"], data_dir / "runs.csv")


def facts(path) -> dict:
    return json.loads(Path(path).read_text())
