"""The bed under gravity's measured points: each (D, drive, phi, s, e) over its seeds, and s*
where the intruder's mean height crosses the grains'. What the models' comparison reads
(figures/dem_gravity_measured.csv) and docs/dem-gravity.md quotes.

A point's numbers are means over its steady runs (seeds) with a standard error, the larger of
the seeds' spread (std / sqrt(n)) and the runs' own block errors propagated (sqrt(sum err^2) / n),
as the scene's (common/confront/scene.py). Its flags: ``condensed`` or ``floor_driven`` if any
seed's run is; ``fluid`` and ``stationary`` if every seed's is. A release point adds its u_s.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

POINT = ["D", "drive", "phi", "s", "e"]
#: Means over seeds with errors: (column, its error column).
WITH_ERRORS = [("z_rel_d", "z_rel_err_d"), ("T_ratio", "T_ratio_err"), ("gas_share_flight", "gas_share_flight_err"),
               ("F_c_mean", "F_c_mean_err")]
#: Means over seeds without errors.
MEANS = ["z_I_d", "z_F_d", "z_I_std_d", "tau_z_s", "nu_at_intruder", "nu_bulk", "T_bulk_erg", "T_z_bulk_erg",
         "T_F_at_intruder_erg", "collision_time_s", "bath_damp_over_collision_time", "nu_max", "measured_s",
         "balance_max_sigma", "balance_rms_rel", "force_chi2", "drift_chi2_nu", "drift_chi2_T_h", "floor_share",
         "floor_contact_fraction", "collisions_per_flight"]
#: The scene of a point (the same in every seed's run).
SCENE = ["n_grains", "width_d", "ceiling_d", "r_F", "rho", "g", "kn", "dt_fraction", "T_bath_erg", "bath_damp_s",
         "Gamma", "f_hz", "m_I_g", "m_F_g"]


def mean_with_error(values, errors) -> tuple[float, float, int]:
    """Mean over seeds and its error: the larger of the seeds' spread and the runs' own errors
    propagated (with three seeds the spread has two degrees of freedom and can come out far below
    what each run's statistics allow; the larger is the honest one)."""
    v, e = np.asarray(values, float), np.asarray(errors, float)
    ok = np.isfinite(v)
    v, e = v[ok], e[ok]
    n = len(v)
    if not n:
        return math.nan, math.nan, 0
    spread = float(v.std(ddof=1) / math.sqrt(n)) if n > 1 else math.nan
    own = float(np.sqrt(np.sum(e**2)) / n) if np.all(np.isfinite(e)) else math.nan
    se = np.nanmax([spread, own]) if np.isfinite(spread) or np.isfinite(own) else math.nan
    return float(v.mean()), float(se), n


def point_table(runs: pd.DataFrame, releases: pd.DataFrame | None = None,
                friction: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per measured point of the steady sweep (scan and variant runs apart)."""
    steady = runs[runs["kind"] == "steady"]
    rows = []
    for key, group in steady.groupby(POINT, sort=True):
        row = dict(zip(POINT, key))
        row["D"] = int(row["D"])
        row["seeds"] = len(group)
        for column, error in WITH_ERRORS:
            row[column], row[error], _ = mean_with_error(group[column], group[error])
        for column in MEANS:
            row[column] = float(group[column].mean())
        for column in SCENE:
            row[column] = group[column].iloc[0]
        row["condensed"] = bool(group["condensed"].astype(bool).any())
        row["floor_driven"] = bool(group["floor_driven"].astype(bool).any())
        row["fluid"] = bool(group["fluid"].astype(bool).all())
        row["stationary"] = bool(group["stationary"].astype(bool).all())
        row["long_enough"] = bool(group["long_enough"].astype(bool).all())
        row["judged"] = bool(not row["condensed"] and not row["floor_driven"])
        row["sign_dem"] = _sign(row["z_rel_d"], row["z_rel_err_d"])
        rows.append(row)
    table = pd.DataFrame(rows)
    if table.empty:
        return table
    table["u_s"], table["u_s_err"], table["releases"] = math.nan, math.nan, 0
    if releases is not None and len(releases):
        for _, r in releases.drop_duplicates("run").iterrows():
            at = np.ones(len(table), bool)
            for k in POINT:
                at &= (table[k] == r[k]).to_numpy()
            table.loc[at, ["u_s", "u_s_err", "releases"]] = [r["u_s"], r["u_s_err"], r["releases"]]
    return table


def maybe(x, se=math.nan) -> str:
    """A table's cell: "x ± se" (x to 3 digits where there is no error), "—" for a value that does
    not exist (the scene's tables' convention)."""
    from ..markdown import fmt, measured

    if not np.isfinite(x):
        return "—"
    return measured(x, se) if np.isfinite(se) else fmt(x, 3)


def flags(point) -> str:
    """A point's flags as the tables print them: condensed, floor_driven, and "not fluid" where its
    bulk packing is outside the fluid range; "" for none."""
    named = [k for k in ("condensed", "floor_driven") if point[k]]
    if not point["fluid"]:
        named.append("not fluid")
    return ", ".join(named)


def _sign(x, se, k: float = 2.0) -> int:
    """+1 above the grains, -1 below, 0 within k SE of them."""
    if not (np.isfinite(x) and np.isfinite(se)):
        return 0
    return int(np.sign(x)) if abs(x) > k * se else 0


def s_star_table(points: pd.DataFrame) -> pd.DataFrame:
    """s*, the density ratio where <z_I> - <z_F> crosses zero, per (D, drive, phi, e): linear in
    log s between the two neighbouring judged points whose z_rel changes sign (the lightest
    crossing from above to below); its error from theirs, propagated through the interpolation
    (independent runs). NaN with no crossing among the judged points (``bracket`` says which side)."""
    rows = []
    for key, group in points.groupby(["D", "drive", "phi", "e"], sort=True):
        g = group[group["judged"]].sort_values("s")
        s, z, ze = (g[c].to_numpy(float) for c in ("s", "z_rel_d", "z_rel_err_d"))
        row = {"D": int(key[0]), "drive": key[1], "phi": key[2], "e": key[3], "s_values": len(g),
               "s_star_dem": math.nan, "s_star_dem_err": math.nan, "bracket": "none judged" if not len(g) else ""}
        for i in range(len(g) - 1):
            if z[i] > 0 >= z[i + 1]:
                x1, x2 = math.log(s[i]), math.log(s[i + 1])
                f = z[i] / (z[i] - z[i + 1])
                x = x1 + f * (x2 - x1)
                # d x / d z1 and d x / d z2 of x = x1 + z1 (x2 - x1) / (z1 - z2)
                dz1 = (x2 - x1) * (-z[i + 1]) / (z[i] - z[i + 1]) ** 2
                dz2 = (x2 - x1) * z[i] / (z[i] - z[i + 1]) ** 2
                row["s_star_dem"] = math.exp(x)
                row["s_star_dem_err"] = math.exp(x) * math.hypot(dz1 * ze[i], dz2 * ze[i + 1])
                row["bracket"] = f"{s[i]:g}-{s[i + 1]:g}"
                break
        else:
            if len(g):
                row["bracket"] = "all above" if np.all(z > 0) else ("all below" if np.all(z <= 0) else "no crossing")
        rows.append(row)
    return pd.DataFrame(rows)


#: What the convergence study compares: (column, its error column or None).
CONVERGED = [("z_rel_d", "z_rel_err_d"), ("T_ratio", "T_ratio_err"), ("nu_bulk", "nu_bulk_err"),
             ("T_bulk_erg", "T_bulk_err"), ("z_F_d", None), ("nu_at_intruder", None)]


def convergence_table(runs: pd.DataFrame) -> pd.DataFrame:
    """Each variant run (one key changed at one point) against its point's default run of the same
    seed: each quantity (``<q>``, ``<q>_err``) and the default's (``<q>_default``, ``<q>_err_default``)
    and, where it has an error, their difference in combined errors (``<q>_shift_sigma``)."""
    rows = []
    for _, v in runs[runs["kind"] == "variant"].iterrows():
        base = runs[(runs["kind"] == "steady") & (runs["seed"] == v["seed"])]
        for k in POINT:
            base = base[base[k] == v[k]]
        if base.empty:
            continue
        b = base.iloc[0]
        row = {"variant": v["variant"], **{k: v[k] for k in POINT}}
        for column, error in CONVERGED:
            row[column], row[f"{column}_default"] = v[column], b[column]
            if error:
                row[f"{column}_err"], row[f"{column}_err_default"] = v[error], b[error]
                row[f"{column}_shift_sigma"] = (v[column] - b[column]) / math.hypot(v[error], b[error])
        rows.append(row)
    columns = ["variant", *POINT] + [f"{c}{x}" for c, e in CONVERGED
                                     for x in (("", "_default", "_err", "_err_default", "_shift_sigma") if e else ("", "_default"))]
    return pd.DataFrame(rows, columns=columns)
