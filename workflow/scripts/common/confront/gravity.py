"""The models of the intruder under gravity (brazilnut.intruder) against the DEM's bed under gravity,
point by point and group by group, and what the figure draws (docs/dem-gravity.md, "What the run
shows"); each model at one run's measured scene is common/confront/gravity_scene.py's.

The DEM's side is the bed under gravity's committed data: data/dem/gravity/runs.csv and
profiles.csv (each steady run, with its gas's profiles), releases.csv, friction.csv, and the
measured points over seeds with s* (figures/dem_gravity_measured.csv, _sstar.csv; their
definitions are common/dem/gravity_points.py's: a point's numbers are means over its seeds, its
error the larger of the seeds' spread and the runs' own block errors; s* is interpolated in
log s between the two judged points whose z_rel changes sign, its error propagated from theirs).

Each measured point (:func:`evaluate`): every model at each of its runs (gravity_scene's
predict_run and release_velocities), the means over the point's seeds, and the force beyond
Archimedes' (:func:`archimedes_above`): the DEM's measured share of the intruder's weight the gas
carries above the floor's reach + r_I + margin (its momentum balance's P-weighted mean there,
``gas_share_flight`` of the measured points, with its block SE) less Archimedes' share over the
same heights and weights, against the paper's thermal term alpha Delta T / s, f_b over the
intruder's weight.

s* per (D, drive, phi, e) (:func:`thresholds`): each model's s* in the gas of the runs at the
judged s that bracket the DEM's crossing (or, without one, at the s nearest it).

The least model per (D, drive, phi, e) (:func:`least_models`): the first model of
:data:`MODELS` whose sign agrees with the DEM's at every judged s of the group (the DEM's z_rel
not beyond k SE on the other side: intruder.sign_agrees) and, where the DEM's s* exists, whose
s* lies within k SE of it; reported over the library's four (``least_library``) and with the
project's rung (``least``).

What the figure draws: the models' F_c(z) and P(z) beside the DEM's, its coarse momentum balance
among them (:func:`forces_table`, :func:`coarse_force`), and each model's z(t) after a release
(:func:`release_curves_table`).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from brazilnut import intruder as bi

from ..dem.gravity_points import mean_with_error
from .gravity_scene import (HYDROSTATIC, LIBRARY_MODEL, LIBRARY_MODELS, MODELS, POINT, _intruder_weights,
                            force_profiles, friction_model, gas_profile, intruder_scene, local_scenes,
                            local_threshold, predict_run, profile_threshold, release_curve, release_velocities)

GROUP = ["D", "drive", "phi", "e"]
#: The DEM's F_c(z)/(m_I g) of the figure: its momentum balance over coarse bins (the intruder's
#: trajectory re-binned, brazilnut.dem.gravity_analysis.intruder_profiles) of this many d.
COARSE_D = 2.0
#: The scene of every row (the bed's keys; the same for every seed of a point).
SCENE = ["n_grains", "width_d", "ceiling_d", "r_F", "rho", "g", "kn", "dt_fraction", "T_bath_erg", "bath_damp_s",
         "Gamma", "f_hz", "m_I_g", "m_F_g"]


# ------------------------------------------------------------------ the points and the groups
def _flags(point) -> str:
    named = [k for k in ("condensed", "floor_driven") if bool(point[k])]
    if not bool(point["fluid"]):
        named.append("not fluid")
    return ", ".join(named)


def archimedes_above(run: pd.Series, profile: pd.DataFrame, margin_d: float) -> dict:
    """Over the intruder's heights above z0 = the floor's reach + r_I + margin (the DEM's
    gas_share_flight, the P-weighted mean of its measured F_c/(m_I g) there): the P-weighted mean of
    Archimedes' F_c/(m_I g) (the archimedes model's, in the same bins) and of the enskog model's, the share of the
    intruder's time there, and the paper's thermal term alpha Delta T / s at the intruder's height
    (printed C; and the corrected C's)."""
    gas = gas_profile(profile, run)
    scene = intruder_scene(run, profile, gas)
    w = _intruder_weights(profile, gas)
    above = gas.z > gas.z_floor + scene.r_I + margin_d * 2.0 * scene.r_F
    scenes = local_scenes(scene, gas)
    arch = np.array([bi.force_ratio(sc, "archimedes") for sc in scenes])
    ensk = np.array([bi.force_ratio(sc, *LIBRARY_MODEL["enskog"]) for sc in scenes])
    share = float(w[above].sum())
    return {"archimedes_above": float(w[above] @ arch[above] / share) if share > 0 else math.nan,
            "enskog_above": float(w[above] @ ensk[above] / share) if share > 0 else math.nan,
            "above_share": share, "thermal_printed": bi.force_ratio(scene, "paper"),
            "thermal_corrected": bi.force_ratio(scene, "weight") - scene.nu / scene.s}


def _seed_mean(values, errors=None):
    """Mean over seeds and its SE as the measured points' (common/dem/gravity_points.py,
    mean_with_error: the larger of the seeds' spread and the runs' own errors); NaN SE without errors."""
    if errors is None:
        v = np.asarray(values, float)
        return (float(np.mean(v[np.isfinite(v)])) if np.isfinite(v).any() else math.nan), math.nan
    return mean_with_error(values, errors)[:2]


def evaluate(runs: pd.DataFrame, profiles: pd.DataFrame, points: pd.DataFrame, releases: pd.DataFrame | None,
             friction: pd.DataFrame | None, margin_d: float = 1.0) -> pd.DataFrame:
    """figures/dem_gravity.csv: one row per measured point (D, drive, phi, s, e) of
    figures/dem_gravity_measured.csv, the DEM's numbers and each model's at the point's runs
    (means over its seeds), the models' u_s at release points, the force balance's excess over
    Archimedes' and the paper's thermal term."""
    steady = runs[runs["kind"] == "steady"]
    frictions = friction_model(friction, runs, profiles)
    rel = releases.drop_duplicates("run") if releases is not None and len(releases) else pd.DataFrame(columns=POINT)
    by_run = {r: g for r, g in profiles.groupby("run")}
    rows = []
    for _, pt in points.iterrows():
        mine = steady
        for k in POINT:
            mine = mine[mine[k] == pt[k]]
        row = {k: pt[k] for k in POINT}
        row.update(seeds=int(pt["seeds"]), judged=bool(pt["judged"]), flags=_flags(pt),
                   z_rel_d=pt["z_rel_d"], z_rel_err_d=pt["z_rel_err_d"], sign_dem=int(pt["sign_dem"]),
                   T_ratio=pt["T_ratio"], T_ratio_err=pt["T_ratio_err"], nu_at_intruder=pt["nu_at_intruder"],
                   u_s=pt["u_s"], u_s_err=pt["u_s_err"], z_I_d=pt["z_I_d"], z_F_d=pt["z_F_d"])
        per = [predict_run(r, by_run[r["run"]], with_threshold=False) for _, r in mine.iterrows()]
        for model in MODELS:
            z = _seed_mean([p[model]["z_rel_d"] for p in per])[0]
            ratio = _seed_mean([p[model]["force_ratio"] for p in per])[0]
            if model in HYDROSTATIC:
                sign = int(np.sign(z)) if math.isfinite(z) else 0
            elif model == "weight":
                sign = int(np.sign(ratio - 1.0)) if math.isfinite(ratio) else 0
            else:
                sign = int(np.sign(np.mean([p[model]["sign"] for p in per]))) if per else 0
            row[f"sign_{model}"] = sign
            row[f"z_rel_d_{model}"] = z
            row[f"force_ratio_{model}"] = ratio
            row[f"T_ratio_{model}"] = _seed_mean([p[model]["T_ratio"] for p in per])[0]
            row[f"u_s_{model}"] = math.nan
        ex = [archimedes_above(r, by_run[r["run"]], margin_d) for _, r in mine.iterrows()]
        for name in ("archimedes_above", "enskog_above", "above_share", "thermal_printed", "thermal_corrected"):
            row[name] = _seed_mean([x[name] for x in ex])[0]
        # the measured share of the weight the gas carries above z0 (over seeds, with its SE), less Archimedes'
        row["gas_share"], row["gas_share_err"] = pt["gas_share_flight"], pt["gas_share_flight_err"]
        row["excess"] = pt["gas_share_flight"] - row["archimedes_above"]
        row["excess_err"] = pt["gas_share_flight_err"]
        row["excess_enskog"] = pt["gas_share_flight"] - row["enskog_above"]
        row["measured_s_total"] = float(mine["measured_s"].sum())
        match = rel
        for k in POINT:
            match = match[match[k] == pt[k]] if len(match) else match
        if len(match) and len(mine):
            first = mine.sort_values("seed").iloc[0]
            u = release_velocities(first, by_run[first["run"]], match.iloc[0], frictions)
            for model in MODELS:
                row[f"u_s_{model}"] = u[model]
        key = (int(pt["D"]), pt["drive"], float(pt["e"]))
        f = frictions.get(key) or frictions.get((int(pt["D"]), pt["drive"], 0.85))
        row["friction_c"] = f["c"] if f else math.nan
        row["friction_c_err"] = f["c_err"] if f else math.nan
        for k in SCENE:
            row[k] = pt[k]
        rows.append(row)
    return pd.DataFrame(rows)


def _bracket_s(bracket: str) -> list[float]:
    try:
        return [float(x) for x in str(bracket).split("-")]
    except ValueError:
        return []


def thresholds(runs: pd.DataFrame, profiles: pd.DataFrame, table: pd.DataFrame, sstar: pd.DataFrame) -> pd.DataFrame:
    """figures/dem_gravity_sstar.csv: per (D, drive, phi, e) the DEM's s* with its SE (from the
    measured s* table) and each model's: the geometric mean of its s* over the runs of the two
    judged s that bracket the DEM's crossing, or, without a crossing, over the runs of the s whose
    DEM z_rel is nearest zero in SE (the gas barely depends on s; the range over the runs used is
    s_star_<model>_lo, _hi)."""
    steady = runs[runs["kind"] == "steady"]
    by_run = {r: g for r, g in profiles.groupby("run")}
    rows = []
    for _, g in sstar.iterrows():
        key = {k: g[k] for k in GROUP}
        pts = table
        for k, v in key.items():
            pts = pts[pts[k] == v]
        judged = pts[pts["judged"]]
        row = {**key, "s_values": int(g["s_values"]), "bracket": g["bracket"], "s_star_dem": g["s_star_dem"],
               "s_star_dem_err": g["s_star_dem_err"]}
        use = _bracket_s(g["bracket"]) if math.isfinite(float(g["s_star_dem"])) else []
        if not use and len(judged):
            nearest = judged.iloc[int(np.argmin(np.abs(judged["z_rel_d"] / judged["z_rel_err_d"]).to_numpy()))]
            use = [float(nearest["s"])]
        chosen = steady
        for k, v in key.items():
            chosen = chosen[chosen[k] == v]
        chosen = chosen[chosen["s"].isin(use)]
        values = {m: [] for m in MODELS}
        for _, r in chosen.iterrows():
            gas = gas_profile(by_run[r["run"]], r)
            scene = intruder_scene(r, by_run[r["run"]], gas)
            for m in MODELS:
                values[m].append(profile_threshold(scene, gas, m) if m in HYDROSTATIC else local_threshold(scene, m))
        row["s_star_from"] = ", ".join(f"{s:g}" for s in use)
        for m in MODELS:
            v = np.asarray(values[m], float)
            fin = v[np.isfinite(v) & (v > 0)]
            row[f"s_star_{m}"] = float(np.exp(np.mean(np.log(fin)))) if len(fin) == len(v) and len(v) else math.nan
            row[f"s_star_{m}_lo"] = float(fin.min()) if len(fin) else math.nan
            row[f"s_star_{m}_hi"] = float(fin.max()) if len(fin) else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def least_models(table: pd.DataFrame, sstar: pd.DataFrame, k: float = 2.0) -> pd.DataFrame:
    """Per (D, drive, phi, e) of ``sstar``: each model's pass (sign at every judged s, s* within k
    SE where the DEM has one; intruder.sign_agrees), the least of the library's four (least_library)
    and of all five (least), '' where none passes; ``least_note`` says why a group is not judged."""
    out = sstar.copy()
    for m in MODELS:
        out[f"passes_{m}"] = pd.Series([None] * len(out), dtype=object)
    out["least_library"], out["least"], out["least_note"], out["judged_s"] = "", "", "", 0
    for i, g in out.iterrows():
        pts = table
        for k_ in GROUP:
            pts = pts[pts[k_] == g[k_]]
        judged = pts[pts["judged"]]
        out.at[i, "judged_s"] = len(judged)
        if not len(judged):
            out.at[i, "least_note"] = "no judged point (condensed or floor-driven)" if len(pts) else "no point"
            continue
        s_dem, s_err = float(g["s_star_dem"]), float(g["s_star_dem_err"])
        passes = {}
        for m in MODELS:
            ok = bool(np.all(bi.sign_agrees(judged[f"sign_{m}"], judged["z_rel_d"], judged["z_rel_err_d"], k)))
            if math.isfinite(s_dem):
                s_m = float(g[f"s_star_{m}"])
                ok = ok and math.isfinite(s_m) and abs(s_m - s_dem) <= k * s_err
            passes[m] = ok
            out.at[i, f"passes_{m}"] = ok
        out.at[i, "least_library"] = next((m for m in LIBRARY_MODELS if passes[m]), "")
        out.at[i, "least"] = next((m for m in MODELS if passes[m]), "")
        if len(judged) < 2:
            out.at[i, "least_note"] = "one s: the signs alone"
    return out


# ------------------------------------------------------------------ what the figure draws
def coarse_force(run: pd.Series, trajectory: pd.DataFrame, profile: pd.DataFrame | None = None,
                 width_d: float = COARSE_D) -> pd.DataFrame:
    """The DEM's F_c(z)/(m_I g) from the intruder's momentum balance over bins ``width_d`` grain
    diameters wide (its committed trajectory's measured part, the run's blocks; the estimator of
    brazilnut.dem.gravity_analysis.intruder_profiles, whose bin-by-bin noise the coarser bins
    average: the balance's P-weighted mean over a bin telescopes to its edges' momentum flux); beside
    it LAMMPS's contact force of ``profile``'s bins averaged over each coarse bin with weights P
    (errors of the fine bins independent)."""
    from brazilnut.dem import gravity_analysis as ga

    d = 2.0 * float(run["r_F"])
    part = trajectory[trajectory["t"] >= float(run["measured_from_s"]) - 1e-9]
    z = part["z_I"].to_numpy(float)
    lo = float(run["amplitude_cm"]) + float(run["phi"]) * float(run["r_F"])
    edges = lo + width_d * d * np.arange(int(math.ceil((z.max() - lo) / (width_d * d))) + 2)
    out = ga.intruder_profiles(z, part["v_z"].to_numpy(float), edges, float(run["g"]), int(run["blocks"]))
    table = pd.DataFrame({"run": run["run"], "z_cm": 0.5 * (edges[1:] + edges[:-1]), "F_c_coarse": out["F_c_balance"],
                          "F_c_coarse_err": out["F_c_balance_err"], "P_coarse": out["P"],
                          "F_c_lammps_coarse": math.nan, "F_c_lammps_coarse_err": math.nan})
    if profile is not None:  # LAMMPS's sampled contact force, averaged over each coarse bin's fine bins by P
        p = profile.sort_values("z_cm")
        zc, P = p["z_cm"].to_numpy(float), np.nan_to_num(p["P_intruder"].to_numpy(float))
        F, Fe = p["F_c_lammps"].to_numpy(float), p["F_c_lammps_err"].to_numpy(float)
        for i in range(len(edges) - 1):
            sel = (zc >= edges[i]) & (zc < edges[i + 1]) & np.isfinite(F) & np.isfinite(Fe) & (P > 0)
            if sel.any():
                w = P[sel] / P[sel].sum()
                table.loc[i, "F_c_lammps_coarse"] = float(w @ F[sel])
                table.loc[i, "F_c_lammps_coarse_err"] = float(math.sqrt(np.sum((w * Fe[sel]) ** 2)))
    return table


def forces_table(runs: pd.DataFrame, profiles: pd.DataFrame, trajectories: dict | None = None) -> pd.DataFrame:
    """force_profiles of every steady run of seed 1 (the figure's F_c(z) and P(z) panels), with
    its point's keys; and, from ``trajectories`` ({run: table}), coarse_force's bins as rows of
    their own (their z_cm the coarse bins' centres, the other columns empty)."""
    steady = runs[(runs["kind"] == "steady") & (runs["seed"] == runs["seed"].min())] if len(runs) else runs
    by_run = {r: g for r, g in profiles.groupby("run")}
    parts = []
    for _, r in steady.iterrows():
        if r["run"] not in by_run:
            continue
        f = force_profiles(r, by_run[r["run"]])
        if trajectories and r["run"] in trajectories:
            f = pd.concat([f, coarse_force(r, trajectories[r["run"]], by_run[r["run"]])], ignore_index=True)
        for i, k in enumerate(POINT, 1):
            f.insert(i, k, r[k])
        parts.append(f)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=["run", *POINT, "z_cm"])


def release_curves_table(runs: pd.DataFrame, profiles: pd.DataFrame, releases: pd.DataFrame | None,
                         friction: pd.DataFrame | None) -> pd.DataFrame:
    """Per release point and time since the release: the DEM's mean z(t) with its SE and each
    model's z(t) from the same hold height in the point's gas (release_curve); in grain diameters.
    The paper's is left out in 2D, where its z(t) is not a length (docs/errata.md, (drag))."""
    if releases is None or not len(releases):
        return pd.DataFrame(columns=["run", *POINT, "t_s", "z_mean_d", "z_se_d"])
    frictions = friction_model(friction, runs, profiles)
    steady = runs[runs["kind"] == "steady"]
    by_run = {r: g for r, g in profiles.groupby("run")}
    parts = []
    for run, rel in releases.groupby("run", sort=False):
        rel = rel.sort_values("t_s")
        first = rel.iloc[0]
        mine = steady
        for k in POINT:
            mine = mine[mine[k] == first[k]]
        out = rel[["run", *POINT, "t_s", "z_mean_d", "z_se_d", "hold_d", "z_steady_d"]].copy()
        if len(mine):
            point_run = mine.sort_values("seed").iloc[0]
            d = 2.0 * float(point_run["r_F"])
            t = rel["t_s"].to_numpy(float)
            for m in MODELS:
                if m == "paper" and int(first["D"]) == 2:
                    out[f"z_{m}_d"] = math.nan
                    continue
                out[f"z_{m}_d"] = release_curve(point_run, by_run[point_run["run"]], float(first["hold_d"]) * d, t, m,
                                                frictions) / d
        else:
            for m in MODELS:
                out[f"z_{m}_d"] = math.nan
        parts.append(out)
    return pd.concat(parts, ignore_index=True)


def sign_symbol(sign) -> str:
    """+ above the grains, − below, 0 neither (the tables' and the claims' symbol)."""
    return {1: "+", -1: "−", 0: "0"}[int(sign)]
