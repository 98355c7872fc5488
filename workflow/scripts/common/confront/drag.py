"""The drag models at the DEM's drag points, and the numbers that confront the two.

A point is (D, phi, e, nu_set, r0_ratio): its runs (one per force, F = 0 among them; data/dem/drag/
runs.csv, common/dem/drag.py) give

- zeta, the weighted slope of F against U through zero (U = F / zeta fitted to the runs with
  F != 0, weights 1 / U_err^2), its error and the fit's chi^2; zeta at the smallest and at the
  largest force (F / U of those runs) and their difference in combined SE (linearity);
- the null: U of the F = 0 run in its SE; the Einstein estimate zeta_einstein = T_I / D_I of
  the F = 0 run and its ratio to the lab frame's drag zeta_lab, the slope of F against the
  intruder's own drift U + v_bath (the fluctuation-dissipation theorem relates D_I, the lab
  frame's diffusion, to the lab frame's mobility; the bath drifts by a few per cent of U in 3D, up
  to a fifth in the small 2D boxes; its error taken as hypot(U_err, v_bath_err), the two series'
  correlation not measured);
- nu_near and T_near, the weighted means over the runs of the shell from the intruder's contact to
  the paper's r0 = 2 r_I (the models are evaluated there), and the largest U over the thermal
  speed sqrt(T_near / m_F) and Reynolds number.

The models (brazilnut.drag) at the point's measured scene: nu = nu_near, T0 = T_near, the run's
r0_ratio, N = the box's grains, r_F and rho of the runs, g = the paper's 100 cm/s^2 (no quantity
here depends on it). The unbounded fluid's drag, where a point is run at several r0: the limit
zeta_inf of zeta(r0) = zeta_inf (1 + c r_I / r0) fitted to the two smallest r0 (c free), checked
against the largest when there are three; a row of its own with r0_ratio = inf.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from brazilnut import Scene
from brazilnut.drag import DRAG_MODELS, drag_coefficient, reynolds_number
from brazilnut.motion import relaxation_time

from ..dem.drag import point_mean

POINT = ("D", "phi", "e", "nu_set", "r0_ratio")
PAPER_G = 100.0  # cm/s^2, the paper's captions' (nothing evaluated here depends on it)
#: The models' columns; the Stokes forms also with the inelastic viscosity (``_inelastic``).
MODEL_COLUMNS = [f"zeta_{m}" for m in DRAG_MODELS]
INELASTIC_COLUMNS = [f"zeta_{m}_inelastic" for m in ("paper", "slip", "parallel")]


def slope_through_zero(F, U, U_err) -> tuple[float, float, float, int]:
    """zeta of U = F / zeta by weighted least squares over the runs with F != 0:
    1/zeta = sum(F U / s^2) / sum(F^2 / s^2), var(1/zeta) = 1 / sum(F^2 / s^2); returns zeta,
    its error (first order), chi^2 of the fit and its degrees of freedom."""
    F, U, s = (np.asarray(v, float) for v in (F, U, U_err))
    ok = (F != 0) & np.isfinite(U) & np.isfinite(s) & (s > 0)
    if not ok.any():
        return math.nan, math.nan, math.nan, 0
    F, U, w = F[ok], U[ok], 1.0 / s[ok] ** 2
    sff = np.sum(w * F * F)
    mobility = np.sum(w * F * U) / sff
    zeta = 1.0 / mobility
    chi2 = float(np.sum(w * (U - mobility * F) ** 2))
    return float(zeta), float(zeta**2 / math.sqrt(sff)), chi2, int(ok.sum() - 1)


def _scene(row, r0_ratio=None) -> Scene:
    return Scene(D=int(row["D"]), e=float(row["e"]), nu=float(row["nu_near"]), phi=float(row["phi"]),
                 N=float(row["n_grains"]), r0_ratio=float(row["r0_ratio"] if r0_ratio is None else r0_ratio),
                 r_F=float(row["r_F"]), rho=float(row["rho"]), T0=float(row["T_near_erg"]), g=PAPER_G)


def point_table(runs: pd.DataFrame) -> pd.DataFrame:
    """One row per point: the slope, the null, the Einstein estimate, the shell next to the intruder."""
    rows = []
    for key, part in runs.groupby(list(POINT), sort=False):
        part = part.sort_values("force_dyn")
        pushed = part[part["force_dyn"] != 0]
        null = part[part["force_dyn"] == 0]
        zeta, zeta_err, chi2, dof = slope_through_zero(pushed["force_dyn"], pushed["U"], pushed["U_err"])
        zeta_lab, zeta_lab_err, _, _ = slope_through_zero(pushed["force_dyn"], pushed["U"] + pushed["v_bath"],
                                                          np.hypot(pushed["U_err"], pushed["v_bath_err"]))
        nu_near, nu_near_err = point_mean(part["nu_near"], part["nu_near_err"])
        T_near, T_near_err = point_mean(part["T_near_erg"], part["T_near_err"])
        first = part.iloc[0]
        m_F, m_I = float(first["m_F_g"]), float(first["m_I_g"])
        row = dict(zip(POINT, key))
        row.update({
            "nu_near": nu_near, "nu_near_err": nu_near_err, "T_near_erg": T_near, "T_near_err": T_near_err,
            "n_grains": int(first["n_grains"]), "nu_box": float(first["nu_box"]), "r_F": float(first["r_F"]),
            "rho": float(first["rho"]), "T_set_erg": float(first["T_set_erg"]), "m_I_g": m_I, "m_F_g": m_F,
            "r_I_cm": float(first["r_I_cm"]), "forces": len(pushed), "F_max": float(part["force_dyn"].max()),
            "zeta": zeta, "zeta_err": zeta_err, "chi2": chi2, "dof": dof, "zeta_lab": zeta_lab,
            "zeta_lab_err": zeta_lab_err,
            "U_max": float(pushed["U"].max()) if len(pushed) else math.nan,
            "U_max_over_vth": (float(pushed["U"].max()) / math.sqrt(T_near / m_F)) if len(pushed) else math.nan,
            "drift_sigma_max": float(part["drift_sigma"].abs().max()),
            "U_perp_sigma_max": float((part["U_perp"] / part["U_perp_err"]).abs().max()),
            "wall_s": float(part["wall_s"].sum()),
        })
        if len(pushed) >= 2:
            lo, hi = pushed.iloc[0], pushed.iloc[-1]
            row.update(zeta_low=float(lo["zeta"]), zeta_low_err=float(lo["zeta_err"]), zeta_high=float(hi["zeta"]),
                       zeta_high_err=float(hi["zeta_err"]),
                       linearity_sigma=float((hi["zeta"] - lo["zeta"]) / math.hypot(lo["zeta_err"], hi["zeta_err"])))
        else:
            row.update(zeta_low=math.nan, zeta_low_err=math.nan, zeta_high=math.nan, zeta_high_err=math.nan,
                       linearity_sigma=math.nan)
        if len(pushed):  # the momentum the force puts in leaves through the bath's drag
            top = pushed.iloc[-1]
            row.update(v_bath=float(top["v_bath"]), v_bath_err=float(top["v_bath_err"]),
                       v_bath_expected=float(top["v_bath_expected"]))
        else:
            row.update(v_bath=math.nan, v_bath_err=math.nan, v_bath_expected=math.nan)
        if len(null):
            n0 = null.iloc[0]
            ratio = n0["zeta_einstein"] / zeta_lab
            row.update(U_null=float(n0["U"]), U_null_err=float(n0["U_err"]), v_bath_null=float(n0["v_bath"]),
                       v_bath_null_err=float(n0["v_bath_err"]),
                       T_I_over_T_near=float(n0["T_I_erg"] / T_near),
                       T_I_over_T_near_err=float(math.hypot(n0["T_I_err"] / T_near, n0["T_I_erg"] * T_near_err / T_near**2)),
                       D_I=float(n0["D_I"]), D_I_err=float(n0["D_I_err"]), tau_v_s=float(n0["tau_v_s"]),
                       zeta_einstein=float(n0["zeta_einstein"]), zeta_einstein_err=float(n0["zeta_einstein_err"]),
                       einstein_ratio=float(ratio),
                       einstein_ratio_err=float(abs(ratio) * math.hypot(n0["zeta_einstein_err"] / n0["zeta_einstein"],
                                                                        zeta_lab_err / zeta_lab)))
        else:
            row.update({k: math.nan for k in ("U_null", "U_null_err", "v_bath_null", "v_bath_null_err", "T_I_over_T_near", "T_I_over_T_near_err", "D_I",
                                             "D_I_err", "tau_v_s", "zeta_einstein", "zeta_einstein_err",
                                             "einstein_ratio", "einstein_ratio_err")})
        rows.append(row)
    return pd.DataFrame(rows)


def with_models(table: pd.DataFrame, k: float) -> pd.DataFrame:
    """The table with every model's zeta at each point's measured scene (and the kinetic one at the
    box's nu, zeta_kinetic_box), the paper's relaxation time
    t0 phi^{D-1} against m_I / zeta, the Reynolds number of the largest drift and the least model
    within k SE (in the order of DRAG_MODELS: the paper's first)."""
    out = table.copy()
    for name in ("scene_D", "Re_max", "tau_dem_s", "tau_paper_s", "least_model", *MODEL_COLUMNS, *INELASTIC_COLUMNS,
                 "zeta_kinetic_box"):
        out[name] = np.nan if name != "least_model" else ""
    for i, row in out.iterrows():
        if not (np.isfinite(row["nu_near"]) and np.isfinite(row["T_near_erg"])):
            continue
        r0 = 2.0 if not np.isfinite(row["r0_ratio"]) else float(row["r0_ratio"])
        scene = _scene(row, r0)
        for m in DRAG_MODELS:
            out.at[i, f"zeta_{m}"] = float(drag_coefficient(scene, m))
        for m in ("paper", "slip", "parallel"):
            out.at[i, f"zeta_{m}_inelastic"] = float(drag_coefficient(scene, m, "inelastic"))
        # the kinetic friction at the box's packing: the shell's nu_near holds the first layer at the
        # intruder, which g_IF already counts (the choice's weight, docs/dem-drag.md)
        out.at[i, "zeta_kinetic_box"] = float(drag_coefficient(_scene({**row, "nu_near": row["nu_box"]}, r0), "kinetic"))
        out.at[i, "Re_max"] = float(reynolds_number(scene, row["U_max"])) if np.isfinite(row["U_max"]) else math.nan
        out.at[i, "tau_dem_s"] = row["m_I_g"] / row["zeta"]
        out.at[i, "tau_paper_s"] = float(relaxation_time(scene))
        agree = [m for m in DRAG_MODELS if abs(row["zeta"] - out.at[i, f"zeta_{m}"]) <= k * row["zeta_err"]]
        out.at[i, "least_model"] = agree[0] if agree else "none"
    out = out.drop(columns=["scene_D"])
    return out


def extrapolate_r0(table: pd.DataFrame) -> pd.DataFrame:
    """The unbounded fluid's drag where a point ran at several r0: zeta(r0) = zeta_inf (1 + c x),
    x = r_I / r0, through the two smallest r0 (zeta = a + b x: a = zeta_inf, c = b / a, errors
    propagated from the two points, independent runs); checked against the largest r0 when there
    are three or more (check_sigma: measured minus predicted, in their combined SE). A row per
    point, r0_ratio = inf, with the r0 = 2 r_I point's shell (the models' scene)."""
    rows = []
    keys = [k for k in POINT if k != "r0_ratio"]
    for key, part in table[np.isfinite(table["zeta"])].groupby(keys, sort=False):
        part = part.sort_values("r0_ratio")
        if len(part) < 2:
            continue
        p1, p2 = part.iloc[0], part.iloc[1]
        x1, x2 = 1.0 / p1["r0_ratio"], 1.0 / p2["r0_ratio"]
        z1, z2, s1, s2 = p1["zeta"], p2["zeta"], p1["zeta_err"], p2["zeta_err"]
        b = (z1 - z2) / (x1 - x2)
        a = z1 - b * x1
        var_a = (x2**2 * s1**2 + x1**2 * s2**2) / (x1 - x2) ** 2
        var_b = (s1**2 + s2**2) / (x1 - x2) ** 2
        cov_ab = -(x2 * s1**2 + x1 * s2**2) / (x1 - x2) ** 2
        c = b / a
        c_err = abs(c) * math.sqrt(var_b / b**2 + var_a / a**2 - 2 * cov_ab / (a * b)) if b != 0 else math.nan
        row = p1.to_dict()
        row.update(r0_ratio=math.inf, zeta=a, zeta_err=math.sqrt(var_a), c_bath=c, c_bath_err=c_err,
                   fit_r0=f"{p1['r0_ratio']:g}, {p2['r0_ratio']:g}")
        for name in ("forces", "F_max", "U_max", "U_max_over_vth", "drift_sigma_max", "U_perp_sigma_max",
                     "T_I_over_T_near", "T_I_over_T_near_err", "D_I", "D_I_err", "tau_v_s",
                     "chi2", "dof", "zeta_lab", "zeta_lab_err", "zeta_low", "zeta_low_err", "zeta_high", "zeta_high_err", "linearity_sigma",
                     "zeta_einstein", "zeta_einstein_err", "einstein_ratio", "einstein_ratio_err", "U_null",
                     "U_null_err", "v_bath_null", "v_bath_null_err", "v_bath", "v_bath_err", "v_bath_expected", "wall_s"):
            row[name] = math.nan
        if len(part) >= 3:
            p3 = part.iloc[-1]
            x3 = 1.0 / p3["r0_ratio"]
            pred = a + b * x3
            pred_err = math.sqrt(var_a + x3**2 * var_b + 2 * x3 * cov_ab)
            row.update(check_r0=float(p3["r0_ratio"]), check_predicted=pred, check_predicted_err=pred_err,
                       check_measured=float(p3["zeta"]), check_measured_err=float(p3["zeta_err"]),
                       check_sigma=float((p3["zeta"] - pred) / math.hypot(p3["zeta_err"], pred_err)))
        rows.append(row)
    return pd.DataFrame(rows)


def exponents(table: pd.DataFrame, columns) -> dict:
    """zeta ~ phi^beta: beta fitted by weighted least squares to log zeta against log phi over a
    series' points (weights (zeta / zeta_err)^2, the DEM's), for the DEM and for each model column
    with the same weights. Returns {column: (beta, its error)} (the models' errors are the DEM's
    weights' own: the fit's, not the model's)."""
    x = np.log(table["phi"].to_numpy(float))
    w = (table["zeta"].to_numpy(float) / table["zeta_err"].to_numpy(float)) ** 2
    xm = np.sum(w * x) / w.sum()
    sxx = np.sum(w * (x - xm) ** 2)
    out = {}
    for col in ("zeta", *columns):
        y = np.log(table[col].to_numpy(float))
        beta = float(np.sum(w * (x - xm) * (y - np.sum(w * y) / w.sum())) / sxx)
        out[col] = (beta, float(1.0 / math.sqrt(sxx)) if col == "zeta" else 0.0)
    return out


#: The φ series whose exponent the claims fit: (D, nu_set, e), r0 = 2 r_I.
SERIES = ((3, 0.25, 1.0), (2, 0.34, 1.0), (2, 0.34, 0.83))


def evaluate(runs: pd.DataFrame, k: float) -> pd.DataFrame:
    """The figure's table: every point with its models, then the r0 -> infinity rows; each φ series'
    exponents on its rows (exponent_zeta and exponent_zeta_<model>)."""
    points = with_models(point_table(runs), k)
    limits = extrapolate_r0(points)
    if len(limits):
        limits = with_models(limits, k)  # the models again, at the r0 = 2 r_I point's shell
    table = pd.concat([points, limits], ignore_index=True) if len(limits) else points
    table["source"] = np.where(np.isfinite(table["r0_ratio"]), "runs", "fit")
    # the same columns whatever the sweep holds yet (the r0 limit's, the exponents')
    for col in ("c_bath", "c_bath_err", "check_r0", "check_predicted", "check_predicted_err", "check_measured",
                "check_measured_err", "check_sigma", "exponent_zeta", "exponent_zeta_err",
                *(f"exponent_{c}" for c in MODEL_COLUMNS)):
        if col not in table:
            table[col] = math.nan
    if "fit_r0" not in table:
        table["fit_r0"] = ""
    for D, nu, e in SERIES:
        sel = ((table["D"] == D) & np.isclose(table["nu_set"], nu) & np.isclose(table["e"], e)
               & np.isclose(table["r0_ratio"], 2.0) & np.isfinite(table["zeta"]))
        if sel.sum() < 3:
            continue
        fits = exponents(table[sel], MODEL_COLUMNS)
        for col, (beta, err) in fits.items():
            table.loc[sel, f"exponent_{col}"] = beta
        table.loc[sel, "exponent_zeta_err"] = fits["zeta"][1]
    table.insert(0, "point", [f"{int(r.D)}d_phi{r.phi:g}_e{r.e:g}_nu{r.nu_set:g}_r{r.r0_ratio:g}"
                              for r in table.itertuples()])
    # the full scene on every row (the models' scene)
    table["nu"] = table["nu_near"]
    table["T0"] = table["T_near_erg"]
    table["N"] = table["n_grains"]
    table["g"] = PAPER_G
    return table
