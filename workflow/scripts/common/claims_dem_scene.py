"""The claims table's section "The paper's scene in the DEM": the paper's Sec. III-IV claims
against the DEM runs of its own Fig. 1 scene (figures/dem_scene.csv, common/dem_scene.py).

Every criterion is stated in combined standard errors (``k`` of them, the config's
dem_scene.analysis.se_criterion); a DEM number is the seeds' mean ± its standard error.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .markdown import cell, fmt, quoted, table_header, table_row

FIELD = "exact"  # the model's field of the verdicts (the linearised one is listed beside it)


def _f(x, digits=3):
    return fmt(x, digits)


def _pm(x, se, digits=3):
    return f"{fmt(x, digits)} ± {fmt(se, 2)}"


def _points(table: pd.DataFrame, field=FIELD, expansion="corrected", **keys) -> pd.DataFrame:
    m = (table["field"] == field) & (table["expansion"] == expansion)
    for k, v in keys.items():
        m &= np.isclose(table[k], v) if isinstance(v, float) else (table[k] == v)
    return table[m].sort_values(["D", "nu_set", "e", "phi"])


def _label(row) -> str:
    core = " (condensed core)" if bool(row.get("condensed", False)) else ""
    return f"{int(row['D'])}D ν = {row['nu_set']:g} e = {row['e']:g} φ = {row['phi']:g}{core}"


def _sign_verdict(x, se, k):
    if not (np.isfinite(x) and np.isfinite(se)):
        return "not testable (one seed)"
    if x > k * se:
        return "above"
    if x < -k * se:
        return "below"
    return "within"


def _weighted_slope(x, y, se):
    x, y, se = (np.asarray(v, float) for v in (x, y, se))
    ok = np.isfinite(y) & np.isfinite(se) & (se > 0)
    if ok.sum() < 3:
        return math.nan, math.nan
    w = 1.0 / se[ok] ** 2
    xm = np.sum(w * x[ok]) / w.sum()
    sxx = np.sum(w * (x[ok] - xm) ** 2)
    slope = np.sum(w * (x[ok] - xm) * y[ok]) / sxx
    return float(slope), float(1.0 / math.sqrt(sxx))


def _joined(label_verdicts):
    by = {}
    for label, verdict in label_verdicts:
        by.setdefault(verdict, []).append(label)
    return "; ".join(f"{v}: {', '.join(ls)}" for v, ls in by.items())


def rows(table: pd.DataFrame, k: float) -> list[dict]:
    """The section's claims: id (a quote of data/paper_claims.yaml), criterion, DEM, model, verdict."""
    free = _points(table, variant="free")
    inelastic = free[(free["e"] < 1.0) & (free["phi"] > 1.0)]
    out = []

    # 1. the shell is hotter
    dem, verdicts = [], []
    for _, r in inelastic.iterrows():
        x = r["shell_ratio_dem"] - 1.0
        v = _sign_verdict(x, r["shell_ratio_err"], k)
        verdicts.append((_label(r), {"above": "hotter", "below": "colder", "within": "not resolved"}.get(v, v)))
        dem.append(f"{_label(r)}: {_pm(r['shell_ratio_dem'], r['shell_ratio_err'], 4)}")
    out.append(dict(id="shell_is_hotter", criterion=f"⟨T⟩shell,1/⟨T⟩shell,2 − 1 > {k:g} SE (hotter), < −{k:g} SE "
                    "(colder), each case's shell in units of its own T(r0); points with e < 1, φ > 1",
                    dem=dem, model=[f"{_label(r)}: {_f(r['shell_ratio_model'], 4)}" for _, r in inelastic.iterrows()],
                    verdict=_joined(verdicts) or "no point yet"))

    # 2. by the model's amount
    lin = _points(table, field="linearised", variant="free")
    verdicts, model = [], []
    for _, r in inelastic.iterrows():
        lr = lin[(lin["D"] == r["D"]) & np.isclose(lin["phi"], r["phi"]) & np.isclose(lin["e"], r["e"])
                 & np.isclose(lin["nu_set"], r["nu_set"])]
        diff = r["shell_ratio_dem"] - r["shell_ratio_model"]
        v = _sign_verdict(diff, r["shell_ratio_err"], k)
        verdicts.append((_label(r), {"within": "the model's amount", "above": "hotter than the model",
                                     "below": "less hot than the model"}.get(v, v)))
        excess = (r["shell_ratio_dem"] - 1) / (r["shell_ratio_model"] - 1) if r["shell_ratio_model"] != 1 else math.nan
        model.append(f"{_label(r)}: exact {_f(r['shell_ratio_model'], 4)}, linearised "
                     f"{_f(float(lr['shell_ratio_model'].iloc[0]) if len(lr) else math.nan, 4)}; DEM excess / model "
                     f"excess {_f(excess)}")
    out.append(dict(id="shell_is_hotter", criterion=f"by the model's amount: |DEM − ⟨T1⟩/⟨T2⟩| ≤ {k:g} SE, the model's "
                    "volume averages over the same shell r_I + r_F < r < r0 (exact field)",
                    dem=[f"{_label(r)}: {_pm(r['shell_ratio_dem'], r['shell_ratio_err'], 4)}"
                         for _, r in inelastic.iterrows()], model=model, verdict=_joined(verdicts) or "no point yet"))

    # 3. the excess grows with phi (3D, Fig. 5's nu and e, and 2D, Fig. 3's)
    dem, model, verdicts = [], [], []
    for D, nu, e in ((3, 0.25, 0.85), (2, 0.34, 0.83), (3, 0.34, 0.83)):
        pts = free[(free["D"] == D) & np.isclose(free["nu_set"], nu) & np.isclose(free["e"], e)
                   & np.isclose(free["r0_ratio"], 2.0)]  # phi = 1's r0 = 4 r_I is another scene
        slope, se = _weighted_slope(pts["phi"], pts["shell_ratio_dem"], pts["shell_ratio_err"])
        if not np.isfinite(slope):
            continue
        label = f"{D}D ν = {nu:g} e = {e:g} (φ = {', '.join(f'{p:g}' for p in pts['phi'])})"
        dem.append(f"{label}: d(ratio)/dφ = {_pm(slope, se)}")
        grows = bool(np.all(np.diff(pts["shell_ratio_model"].to_numpy()) > 0))
        model.append(f"{label}: {', '.join(_f(x, 4) for x in pts['shell_ratio_model'])} "
                     f"({'increasing' if grows else 'not increasing'})")
        verdicts.append((label, {"above": "supported", "below": "contradicted",
                                 "within": "not resolved"}[_sign_verdict(slope, se, k)]))
    out.append(dict(id="tau_grows_with_phi", criterion=f"the weighted least-squares slope of the shell ratio against φ "
                    f"(r0 = 2 r_I: φ > 1) exceeds {k:g} of its SE (below −{k:g}: contradicted)", dem=dem, model=model,
                    verdict=_joined(verdicts) or "fewer than three φ yet"))

    # 4. towards 1 as e -> 1, and 5. the e = 0.99 sentence (3D, phi = 4, nu = 0.25)
    es = free[(free["D"] == 3) & np.isclose(free["phi"], 4.0) & np.isclose(free["nu_set"], 0.25)]
    dem = [f"e = {r['e']:g}: {_pm(r['shell_ratio_dem'], r['shell_ratio_err'], 4)}" for _, r in es.iterrows()]
    model = [f"e = {r['e']:g}: {_f(r['shell_ratio_model'], 4)}" for _, r in es.iterrows()]
    slope, se = _weighted_slope(1 - es["e"], es["shell_ratio_dem"], es["shell_ratio_err"])
    at1 = es[es["e"] == 1.0]
    parts = []
    if np.isfinite(slope):
        parts.append(f"d(ratio)/d(1 − e) = {_pm(slope, se)}: "
                     + {"above": "falls towards 1 as e → 1", "below": "rises as e → 1",
                        "within": "no trend resolved"}[_sign_verdict(slope, se, k)])
    if len(at1):
        r = at1.iloc[0]
        parts.append(f"at e = 1 the ratio is {_pm(r['shell_ratio_dem'], r['shell_ratio_err'], 4)}: "
                     + ("1 within errors" if _sign_verdict(r['shell_ratio_dem'] - 1, r['shell_ratio_err'], k) == "within"
                        else "not 1"))
    out.append(dict(id="equipartition_restored", criterion=f"3D, φ = 4, ν = 0.25: the shell ratio falls with e (slope "
                    f"against 1 − e above {k:g} SE) and is 1 within {k:g} SE at e = 1", dem=dem, model=model,
                    verdict="; ".join(parts) or "no e sweep yet"))
    near = es[np.isclose(es["e"], 0.99)]
    if len(near):
        r = near.iloc[0]
        v = _sign_verdict(r["shell_ratio_dem"] - 1, r["shell_ratio_err"], k)
        verdict = ("supported: 1 within errors" if v == "within" else f"contradicted: {v} 1 by more than {k:g} SE")
        verdict += f" (the DEM resolves ±{_f(k * r['shell_ratio_err'], 2)}; the model's excess is "
        verdict += f"{_f(r['shell_ratio_model'] - 1, 2)})"
        dem, model = [f"e = 0.99: {_pm(r['shell_ratio_dem'], r['shell_ratio_err'], 4)}"], [f"{_f(r['shell_ratio_model'], 5)}"]
    else:
        verdict, dem, model = "not run yet", [], []
    out.append(dict(id="tau_near_unity_at_e_099", criterion=f"3D, φ = 4, ν = 0.25, e = 0.99: the shell ratio within "
                    f"{k:g} SE of 1", dem=dem, model=model, verdict=verdict))

    # 6. less dense, by alpha Delta T
    dens = free[np.isfinite(free["deficit_dem"])]
    printed = _points(table, expansion="printed", variant="free")
    dem, model, verdicts = [], [], []
    for _, r in dens.iterrows():
        p = printed[(printed["D"] == r["D"]) & np.isclose(printed["phi"], r["phi"]) & np.isclose(printed["e"], r["e"])
                    & np.isclose(printed["nu_set"], r["nu_set"])]
        dem.append(f"{_label(r)}: deficit {_pm(r['deficit_dem'], r['deficit_err'])}")
        a_p = float(p["alpha_dT_model"].iloc[0]) if len(p) else math.nan
        model.append(f"{_label(r)}: αΔT = {_f(r['alpha_dT_model'])} (corrected C), {_f(a_p)} (printed C); "
                     f"C⟨T1 − T2⟩shell/T0 = {_f(r['alpha_dT_shell_model'])}")
        sign = _sign_verdict(r["deficit_dem"], r["deficit_err"], k)
        centre = _sign_verdict(r["deficit_dem"] - r["alpha_dT_model"], r["deficit_err"], k)
        shell = _sign_verdict(r["deficit_dem"] - r["alpha_dT_shell_model"], r["deficit_err"], k)
        word = {"within": "within", "above": "above", "below": "below"}
        verdicts.append((_label(r), {"above": "less dense", "below": "denser", "within": "not resolved"}.get(sign, sign)
                         + f"; against αΔT at the centre: {word.get(centre, centre)}, against the shell's "
                           f"C⟨T1 − T2⟩/T0: {word.get(shell, shell)}"))
    out.append(dict(id="shell_is_less_dense", criterion=f"the deficit 1 − q/q(e = 1), q = ⟨ν_shell/ν(r0)⟩1/⟨ν_shell/ν(r0)⟩2, "
                    f"above {k:g} SE (less dense); by the model's amount: within {k:g} SE of αΔT (the paper's, at the "
                    "centre) and of C⟨T1 − T2⟩shell/T0 (the same expansion, of the shell's own temperature excess; "
                    "corrected C)", dem=dem, model=model, verdict=_joined(verdicts) or "no point with its e = 1 null yet"))

    # 7. the model's lambda_F against the one fitted to T2(r)
    dem, model, verdicts = [], [], []
    for field in ("exact", "linearised"):
        pts = _points(table, field=field, variant="free")
        pts = pts[(pts["e"] < 1.0) & np.isfinite(pts["lambda_F_fit"])]
        for _, r in pts.iterrows():
            dem.append(f"{field}, {_label(r)}: {_pm(r['lambda_F_fit'], r['lambda_F_fit_err'])} /cm")
            model.append(f"{field}, {_label(r)}: {_f(r['lambda_F_model'])} /cm (fit / model {_f(r['lambda_F_fit'] / r['lambda_F_model'])})")
            verdicts.append((f"{field} {_label(r)}", {"within": "agrees", "above": "the DEM decays faster",
                                                      "below": "the DEM decays slower"}.get(
                _sign_verdict(r["lambda_F_fit"] - r["lambda_F_model"], r["lambda_F_fit_err"], k), "one seed")))
    out.append(dict(id="lambda_f_definition", criterion=f"λ_F fitted to each case-2 profile T2(r), r ≤ r0, with the "
                    f"model's own form T0 (I(λr)/I(λr0))^p, within {k:g} SE (over seeds) of the model's "
                    "λ_F² = (1 or 3) ξ_F/(2κ0)", dem=dem, model=model, verdict=_joined(verdicts) or "no fit yet"))
    return out


def _holds(x, se, k, yes="holds", no="FAILS"):
    v = _sign_verdict(x, se, k)
    return yes if v == "within" else (no if v in ("above", "below") else "not testable")


def checks(table: pd.DataFrame, k: float) -> list[str]:
    """The nulls and the convergence study, one line each: what must hold before the rest is believed."""
    free = _points(table)
    lines = []
    for _, r in free[free["e"] == 1.0].iterrows():
        v = _holds(r["shell_ratio_dem"] - 1, r["shell_ratio_err"], k)
        w = _holds(r["T_intruder_over_T_r0"] - 1, r["T_intruder_over_T_r0_err"], k, "equipartition holds",
                   "equipartition FAILS")
        lines.append(f"null e = 1, {_label(r)} ({r['variant']}): shell ratio {_pm(r['shell_ratio_dem'], r['shell_ratio_err'], 4)} "
                     f"({v}); T_intruder/T_r0 = {_pm(r['T_intruder_over_T_r0'], r['T_intruder_over_T_r0_err'])} ({w})")
    for _, r in free[(free["phi"] == 1.0) & (free["variant"] == "free")].iterrows():
        v = _holds(r["shell_ratio_dem"] - 1, r["shell_ratio_err"], k)
        lines.append(f"null φ = 1 (a tagged grain, r0 = 4 r_I), {_label(r)}: shell ratio "
                     f"{_pm(r['shell_ratio_dem'], r['shell_ratio_err'], 4)} ({v}); the model's {_f(r['shell_ratio_model'], 4)}")
    base = free[(free["D"] == 3) & np.isclose(free["phi"], 4.0) & np.isclose(free["e"], 0.85)
                & np.isclose(free["nu_set"], 0.25) & (free["variant"] == "free")]
    if len(base):
        b = base.iloc[0]
        for _, r in free[(free["D"] == 3) & np.isclose(free["phi"], 4.0) & np.isclose(free["e"], 0.85)
                         & np.isclose(free["nu_set"], 0.25) & (free["variant"] != "free")].iterrows():
            parts = []
            for col, err, name in (("shell_ratio_dem", "shell_ratio_err", "shell ratio"),
                                   ("shell_T_case1", "shell_T_case1_err", "T_shell/T_r0 (case 1)")):
                z = (r[col] - b[col]) / math.hypot(r[err], b[err])
                parts.append(f"{name} {_f(r[col], 4)} against {_f(b[col], 4)}: {_f(z, 2)} SE")
            zs = [(r[c] - b[c]) / math.hypot(r[e], b[e])
                  for c, e in (("shell_ratio_dem", "shell_ratio_err"), ("shell_T_case1", "shell_T_case1_err"))]
            word = ("not testable" if not all(np.isfinite(zs)) else
                    "converged" if all(abs(z) <= k for z in zs) else f"NOT within {k:g} SE")
            shared = " (the held intruder shares the default's case 2: its shell ratio's combined SE is overstated)" \
                if r["variant"] == "held" else ""
            lines.append(f"convergence, {r['variant']}: {'; '.join(parts)} ({word}){shared}")
    for _, r in free.iterrows():
        if bool(r.get("condensed", False)):
            lines.append(f"limit of the scene, {_label(r)} ({r['variant']}): the case-2 core has condensed, ν = {_f(r['nu_core_case2'], 3)} "
                         f"at the centre (freezing: 0.69 in 2D, 0.494 in 3D) and T/T(r0) = {_f(r['T_core_case2'], 2)} "
                         f"(the model's T2(0)/T0 = {_f(r['T2_centre_model'], 2)}): the kinetic theory's fluid closure fails there")
    ring = free[np.isfinite(free["nu_r0_ratio_dem"])]
    if len(ring):
        lines.append("the ring at r0, case 1 against case 2 (a finite box shares its grains between a cold core and the "
                     f"bath): ν(r0)1/ν(r0)2 = {_f(ring['nu_r0_ratio_dem'].min(), 3)} to {_f(ring['nu_r0_ratio_dem'].max(), 3)}; "
                     f"the bath beyond r0 settles at T(r0)/T_set = {_f(free['T_r0_over_T_set'].min(), 2)} to "
                     f"{_f(free['T_r0_over_T_set'].max(), 2)} (1 at e = 1; below where the core dissipates)")
    return lines


def section(tables: dict, block: dict, quotes: dict) -> list[str]:
    """The section's Markdown lines (tables["dem_scene"]: figures/dem_scene.csv; block["dem_scene_se"]:
    the criteria's standard errors; quotes by id)."""
    table, k = tables["dem_scene"], float(block["dem_scene_se"])
    n_points = table.drop_duplicates(subset=["D", "phi", "e", "nu_set", "variant"])
    out = ["", "## The paper's scene in the DEM", "",
           "The paper's own Fig. 1 built in LAMMPS (data/dem/scene/; docs/dem-scene.md): a periodic box with no "
           "gravity, wall or drive, the grains beyond r0 = 2 r_I (4 r_I at φ = 1) in a bath, inside only collisions; "
           "case 1 with the intruder, case 2 without. "
           f"{len(n_points)} points (figures/dem_scene). DEM: the seeds' mean ± its standard error (SE); model: at "
           "each point's measured ν(r0) and T(r0), N = the box's grains, exact field unless named.", "",
           *table_header("#", "Claim (the paper's words)", "Criterion", "DEM", "Model", "Verdict")]
    for i, c in enumerate(rows(table, k), 1):
        out.append(table_row(i, cell([quoted(quotes[c["id"]])]), cell([c["criterion"]]), cell(c["dem"]),
                             cell(c["model"]), f"**{c['verdict']}**"))
    out += ["", "Checked before believed (the nulls, the convergence study at φ = 4, the scene's limits):", ""]
    out += [f"- {line}" for line in checks(table, k)]
    return out
