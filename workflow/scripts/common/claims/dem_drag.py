"""The claims table's section "The drag in the DEM": Eq. (drag) against the drag a constant force
on the free intruder measures in the paper's own scene (figures/dem_drag.csv,
common/confront/drag.py; docs/dem-drag.md).

Every criterion is stated in standard errors (``k`` of them, the config's
dem_drag.analysis.se_criterion); a DEM number is a point's measurement ± its standard error.
:func:`weight_rows` gives the row of the section "With the intruder's weight" on what the
measured drag does to u_s.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from brazilnut import Scene, settling_velocity

from ..markdown import cell, fmt, quoted, table_header
from . import glance
from .verdicts import CONTRADICTED, NOT_RESOLVED, SUPPORTED, UNTESTABLE, combine, tally

HEADING = "## The drag in the DEM"
MODELS = {"zeta_paper": "6πμr_I", "zeta_slip": "4πμr_I", "zeta_kinetic": "kinetic", "zeta_parallel": "kinetic ∥ slip"}
WORD = {"linear": SUPPORTED, "not linear": CONTRADICTED, "6πμr_I": SUPPORTED, "above 6πμr_I": CONTRADICTED,
        "below 6πμr_I": CONTRADICTED, "t0 φ^{D−1}": SUPPORTED, "longer than t0 φ^{D−1}": CONTRADICTED,
        "shorter than t0 φ^{D−1}": CONTRADICTED, "its shape": SUPPORTED, "not its shape": CONTRADICTED,
        "not resolved": NOT_RESOLVED}


def _pm(x, se, digits=3):
    return f"{fmt(x, digits)} ± {fmt(se, 2)}" if np.isfinite(se) else fmt(x, digits)


def _range(values, digits=3):
    v = np.asarray(list(values), float)
    v = v[np.isfinite(v)]
    if not len(v):
        return "—"
    lo, hi = fmt(v.min(), digits), fmt(v.max(), digits)
    return lo if lo == hi else f"{lo}–{hi}"


def _label(row) -> str:
    r0 = "∞" if not np.isfinite(row["r0_ratio"]) else fmt(row["r0_ratio"])
    return f"{int(row['D'])}D ν = {row['nu_set']:g} e = {row['e']:g} φ = {row['phi']:g} r0 = {r0} r_I"


def _within(x, se, k):
    """'within', 'above' or 'below' for x against 0 in k se; 'not testable' without an error."""
    if not (np.isfinite(x) and np.isfinite(se) and se > 0):
        return "not testable"
    return "within" if abs(x) <= k * se else ("above" if x > 0 else "below")


def _claim(id, short, criterion, points, dem, model, deciding, word=None, detail=None):
    """A row: its points [(label, DEM, model, what holds there)] give the verdict (WORD of each,
    combined) and its qualification (their tally) unless word is given."""
    if word is None:
        word = combine(WORD[p[3]] for p in points) if points else UNTESTABLE
        detail = tally([(p[0], p[3]) for p in points]) if points else "no point yet"
    return dict(id=id, short=short, criterion=criterion, points=points, dem=dem, model=model, word=word,
                detail=detail, deciding=deciding)


def _series(table, D, nu, e, r0=2.0):
    return table[(table["D"] == D) & np.isclose(table["nu_set"], nu) & np.isclose(table["e"], e)
                 & np.isclose(table["r0_ratio"], r0)].sort_values("phi")


def rows(table: pd.DataFrame, k: float) -> list[dict]:
    table = table[np.isfinite(table["zeta"])]  # a point whose forced runs have not run yet has no zeta
    runs = table[table["source"] == "runs"].sort_values(["D", "nu_set", "e", "phi", "r0_ratio"])
    limits = table[table["source"] == "fit"].sort_values(["D", "nu_set", "e", "phi"])
    three = runs[runs["D"] == 3]
    out = []

    # 1. linear in u: zeta at the smallest and at the largest force, in their combined SE
    pts = []
    for _, r in runs[np.isfinite(runs["linearity_sigma"])].iterrows():
        v = _within(r["linearity_sigma"], 1.0, k)
        pts.append((_label(r), f"{_pm(r['zeta_low'], r['zeta_low_err'])} / {_pm(r['zeta_high'], r['zeta_high_err'])} g/s "
                    f"({fmt(r['linearity_sigma'], 2)} SE); U/v_th up to {fmt(r['U_max_over_vth'], 2)}, Re up to "
                    f"{fmt(r['Re_max'], 2)}", "F = ζ U", "linear" if v == "within" else "not linear"))
    sig = runs["linearity_sigma"].abs()
    out.append(_claim("drag_is_linear", "the drag is linear in u (the DEM's scene)",
                      f"at every point with two forces or more, F/U at the largest force within {k:g} combined SE of F/U "
                      "at the smallest (U up to about a tenth of the grains' thermal speed, Re below 1)", pts,
                      [f"|ζ(F_max) − ζ(F_min)| = {_range(sig, 2)} SE at {len(pts)} points"], ["F = ζ U"],
                      f"linearity {_range(sig, 2)} SE; U/v_th ≤ {fmt(runs['U_max_over_vth'].max(), 2)}, "
                      f"Re ≤ {fmt(runs['Re_max'].max(), 2)}"))

    # 2. Stokes's 6 pi mu r_I with Appendix A's mu (3D): the unbounded fluid's drag (r0 -> inf), the
    # scene's (r0 = 2 r_I, the bath included) listed beside it; 2D by its shape in phi (row 3)
    pts = []
    for frame, what in ((limits[limits["D"] == 3], "the unbounded fluid"), (three, "the scene")):
        for _, r in frame.iterrows():
            v = _within(r["zeta"] - r["zeta_paper"], r["zeta_err"], k)
            word = {"within": "6πμr_I", "above": "above 6πμr_I", "below": "below 6πμr_I"}.get(v, "not resolved")
            models = ", ".join(f"{MODELS[c]} {fmt(r[c], 3)}" for c in MODELS)
            pts.append((f"{_label(r)} ({what})", f"ζ = {_pm(r['zeta'], r['zeta_err'])} g/s, ζ/6πμr_I = "
                        f"{fmt(r['zeta'] / r['zeta_paper'], 3)}; least model {r['least_model']}", models,
                        word if what == "the unbounded fluid" else f"{word} (the scene; not the verdict)"))
    decided = [p for p in pts if not p[3].endswith("; not the verdict)")]
    ratio_lim = limits[limits["D"] == 3]
    out.append(_claim("drag_is_stokes", "the drag is 6πμr_I with Appendix A's μ (3D, the unbounded fluid)",
                      f"the unbounded fluid's ζ (the limit r0 → ∞ of the scene's, row 5's fit) within {k:g} SE of "
                      "6πμr_I at the shell's measured ν and T; the scene's own ζ (bath at r0 = 2 r_I) listed", pts,
                      [f"ζ∞/6πμr_I = {_range(ratio_lim['zeta'] / ratio_lim['zeta_paper'])} "
                       f"(φ = {', '.join(fmt(p) for p in ratio_lim['phi'])})",
                       f"ζ(r0 = 2 r_I)/6πμr_I = {_range(three['zeta'] / three['zeta_paper'])}"],
                      [f"kinetic / 6πμr_I {_range(three['zeta_kinetic'] / three['zeta_paper'])}, kinetic ∥ slip / "
                       f"6πμr_I {_range(three['zeta_parallel'] / three['zeta_paper'])}"],
                      f"ζ∞/6πμr_I = {_range(ratio_lim['zeta'] / ratio_lim['zeta_paper'], 2)}; "
                      f"ζ(2r_I)/6πμr_I = {_range(three['zeta'] / three['zeta_paper'], 2)}",
                      word=combine(WORD[p[3]] for p in decided) if decided else UNTESTABLE,
                      detail=(tally([(p[0], p[3]) for p in decided]) if decided else "no r0 limit yet")
                      + f"; least models at the scene's points: {_least(three)}"))

    # 3. the shape in phi (2D: 6 pi mu r_I is not a friction there; 3D too): zeta(phi) / zeta(4)
    pts, shapes = [], []
    for D, nu, e in ((2, 0.34, 1.0), (2, 0.34, 0.83), (3, 0.25, 1.0)):
        s = _series(runs, D, nu, e)
        ref = s[np.isclose(s["phi"], 4.0)]
        if len(s) < 2 or not len(ref):
            continue
        r4 = ref.iloc[0]
        for _, r in s[~np.isclose(s["phi"], 4.0)].iterrows():
            dem = r["zeta"] / r4["zeta"]
            err = dem * math.hypot(r["zeta_err"] / r["zeta"], r4["zeta_err"] / r4["zeta"])
            paper = r["zeta_paper"] / r4["zeta_paper"]
            v = _within(dem - paper, err, k)
            others = ", ".join(f"{MODELS[c]} {fmt(r[c] / r4[c], 3)}" for c in MODELS)
            pts.append((_label(r), f"ζ(φ)/ζ(4) = {_pm(dem, err)}", others,
                        "its shape" if v == "within" else ("not its shape" if v in ("above", "below") else "not resolved")))
        shapes.append(f"{D}D e = {e:g}")
    out.append(_claim("drag_is_stokes", "the drag has 6πμr_I's shape in φ (2D, where it is no friction; 3D)",
                      f"ζ(φ)/ζ(φ = 4) of the DEM within {k:g} SE of 6πμr_I's, (φ μ(φ))/(4 μ(4)) at each point's own shell "
                      "(r0 = 2 r_I; in 2D 6πμr_I has units g cm/s: only its shape can be judged)", pts,
                      [f"series: {', '.join(shapes) or 'none yet'}"], ["each model normalised at φ = 4 the same way"],
                      "; ".join(f"{p[0].split(' r0')[0]}: {p[1].split(' = ')[1]} vs {p[2].split(', ')[0]}"
                                for p in pts[:2]) or "no series yet"))

    # 4. the drag grows as r_I: the exponent of zeta in phi, fitted as each model's
    dem, model, series, shorts = [], [], [], []
    for D, nu, e in ((3, 0.25, 1.0), (2, 0.34, 1.0), (2, 0.34, 0.83)):
        s = _series(runs, D, nu, e)
        if "exponent_zeta" not in s or not np.isfinite(s["exponent_zeta"]).any():
            continue
        r = s.iloc[0]
        beta, err = r["exponent_zeta"], r["exponent_zeta_err"]
        label = f"{D}D ν = {nu:g} e = {e:g} (φ = {', '.join(fmt(p) for p in s['phi'])})"
        dem.append(f"{label}: β = {_pm(beta, err)}")
        model.append(f"{label}: " + ", ".join(f"{MODELS[c]} {fmt(r[f'exponent_{c}'], 3)}" for c in MODELS))
        v = _within(beta - r["exponent_zeta_paper"], err, k)
        shorts.append((D, _pm(beta, err), fmt(r["exponent_zeta_paper"], 2), fmt(r["exponent_zeta_kinetic"], 3)))
        series.append((label, {"within": "supported", "above": "contradicted", "below": "contradicted"}.get(
            v, "not resolved")))
    out.append(_claim("drag_grows_as_r_i", "the drag grows as r_I (the exponent of ζ in φ)",
                      f"ζ ∝ φ^β fitted by weighted least squares to log ζ against log φ (r0 = 2 r_I); 6πμr_I's β, fitted "
                      f"to its own values at the same points with the same weights (about 1: μ varies a little with the "
                      f"shell's ν), within {k:g} SE of the DEM's", None, dem, model,
                      "; ".join([f"3D β = {b} (6πμr_I {bp}, kinetic {bk})" for D, b, bp, bk in shorts if D == 3]
                                + ["2D " + ", ".join(b for D, b, _, _ in shorts if D == 2) + " (6πμr_I "
                                   + ", ".join(bp for D, _, bp, _ in shorts if D == 2) + ")"]
                                * any(D == 2 for D, *_ in shorts)) or "fewer than three φ yet",
                      word=combine({"supported": SUPPORTED, "contradicted": CONTRADICTED,
                                    "not resolved": NOT_RESOLVED}[w] for _, w in series) if series else UNTESTABLE,
                      detail=tally(series, "series") if series else "fewer than three φ yet"))

    # 5. t0: the rise's time scale m_I / zeta (3D) against the paper's t0 phi^{D-1}
    pts = []
    for frame, what in ((limits[limits["D"] == 3], "the unbounded fluid"), (three, "the scene")):
        for _, r in frame.iterrows():
            # judged on zeta, whose error is Gaussian (m_I / zeta's is not: its k-SE interval is
            # m_I / (zeta +- k SE)), so that this row and row 2 read the same numbers alike
            lo = r["m_I_g"] / (r["zeta"] + k * r["zeta_err"])
            low_zeta = r["zeta"] - k * r["zeta_err"]  # at or below 0 the interval has no upper end
            hi_text = f"{fmt(1e3 * r['m_I_g'] / low_zeta, 3)}" if low_zeta > 0 else "∞"
            v = _within(r["m_I_g"] / r["tau_paper_s"] - r["zeta"], r["zeta_err"], k)
            word = {"within": "t0 φ^{D−1}", "above": "longer than t0 φ^{D−1}",
                    "below": "shorter than t0 φ^{D−1}"}.get(v, "not resolved")
            vacf = f"; the F = 0 run's velocity correlation time {fmt(1e3 * r['tau_v_s'], 3)} ms" \
                if np.isfinite(r.get("tau_v_s", math.nan)) and what == "the scene" else ""
            pts.append((f"{_label(r)} ({what})", f"m_I/ζ = {fmt(1e3 * r['tau_dem_s'], 3)} ms ({fmt(1e3 * lo, 3)} to "
                        f"{hi_text} within {k:g} SE of ζ){vacf}",
                        f"t0 φ^(D−1) = {fmt(1e3 * r['tau_paper_s'], 3)} ms",
                        word if what == "the unbounded fluid" else f"{word} (the scene; not the verdict)"))
    decided = [p for p in pts if not p[3].endswith("; not the verdict)")]
    out.append(_claim("t0_time_scale", "t0 φ^{D−1} is the rise's time scale (3D: m_I/ζ measured)",
                      f"3D: the paper's t0 φ^(D−1) = m_I/6πμr_I at the shell's ν and T inside m_I/ζ's interval of {k:g} SE "
                      f"of ζ, m_I/(ζ ± {k:g} SE), for the unbounded fluid (r0 → ∞); the scene's (r0 = 2 r_I) and the F = 0 "
                      "velocity's own correlation time listed",
                      pts, [f"m_I/ζ∞ = {_range(1e3 * ratio_lim['tau_dem_s'])} ms, m_I/ζ(2r_I) = "
                            f"{_range(1e3 * three['tau_dem_s'])} ms"],
                      [f"t0 φ^(D−1) = {_range(1e3 * three['tau_paper_s'])} ms"],
                      f"(m_I/ζ∞)/(t0φ²) = {_range(ratio_lim['tau_dem_s'] / ratio_lim['tau_paper_s'], 2)}; at r0 = 2r_I "
                      f"{_range(three['tau_dem_s'] / three['tau_paper_s'], 2)}",
                      word=combine(WORD[p[3]] for p in decided) if decided else UNTESTABLE,
                      detail=tally([(p[0], p[3]) for p in decided]) if decided else "no r0 limit yet"))
    return out


def _least(frame) -> str:
    counts = frame["least_model"].value_counts()
    return ", ".join(f"{name} at {n}" for name, n in counts.items()) or "none"


def checks(table: pd.DataFrame, k: float) -> list[str]:
    """The nulls and the checks, one line each: what must hold before the rest is believed."""
    runs = table[table["source"] == "runs"].sort_values(["D", "nu_set", "e", "phi", "r0_ratio"])
    lines = []
    null = runs[np.isfinite(runs["U_null"])]
    z = null["U_null"] / null["U_null_err"]
    bad = null[z.abs() > k]
    lines.append(f"null F = 0: U = 0 within {k:g} SE at {len(null) - len(bad)} of {len(null)} points (U/SE "
                 f"{_range(z, 2)})" + (f"; not at {', '.join(_label(r) for _, r in bad.iterrows())}" if len(bad) else ""))
    elastic = runs[np.isclose(runs["e"], 1.0) & np.isfinite(runs["einstein_ratio"])]
    zE = (elastic["einstein_ratio"] - 1) / elastic["einstein_ratio_err"]
    badE = elastic[zE.abs() > k]
    lines.append(f"null e = 1, the Einstein relation: ζ_Einstein/ζ_lab = 1 (the lab frame's drag, F against U + v_bath) within {k:g} SE at {len(elastic) - len(badE)} of "
                 f"{len(elastic)} points (ratio {_range(elastic['einstein_ratio'], 3)}, its SE "
                 f"{_range(elastic['einstein_ratio_err'], 2)})"
                 + (f"; not at {', '.join(_label(r) for _, r in badE.iterrows())}" if len(badE) else ""))
    zT = (elastic["T_I_over_T_near"] - 1) / elastic["T_I_over_T_near_err"]
    lines.append(f"null e = 1, equipartition: T_I/T near = {_range(elastic['T_I_over_T_near'], 3)} "
                 f"({int((zT.abs() <= k).sum())} of {len(elastic)} within {k:g} SE of 1)")
    inel = runs[runs["e"] < 1.0]
    if len(inel):
        lines.append(f"e < 1 (a driven inelastic gas, where the Einstein relation need not hold): ζ_Einstein/ζ_lab = "
                     + ", ".join(f"{_pm(r['einstein_ratio'], r['einstein_ratio_err'])} ({_label(r)})"
                                 for _, r in inel.iterrows()))
    mom = runs[np.isfinite(runs["v_bath_expected"])]
    zb = (mom["v_bath"] - mom["v_bath_expected"]) / mom["v_bath_err"]
    lines.append(f"the force's momentum leaves through the bath: its drift ⟨v_bath⟩ = F damp/M_bath within {k:g} SE at "
                 f"{int((zb.abs() <= k).sum())} of {len(mom)} points (largest force; {_range(zb, 2)} SE)")
    null3 = runs[(runs["D"] == 3) & np.isfinite(runs["v_bath_null"])]
    if len(null3):
        lines.append("the bath of every F = 0 run (seed 1, whose bath draws LAMMPS's random stream of seed 4) drifts along "
                     f"+x by ⟨v_bath⟩ = {_range(null3['v_bath_null'], 2)} cm/s in 3D "
                     f"({_range(null3['v_bath_null'] / null3['v_bath_null_err'], 2)} SE): that stream's net force, "
                     "reproduced outside the sweep and gone with another bath seed (docs/dem-drag.md); U, taken "
                     "relative to the bath, does not carry it, nor does the Einstein estimate (about the run's mean)")
    lines.append(f"across the force: U_⊥ = 0, the largest |U_⊥|/SE of a point's runs {fmt(runs['U_perp_sigma_max'].max(), 2)} "
                 f"(within {k:g} SE at {int((runs['U_perp_sigma_max'] <= k).sum())} of {len(runs)} points, every run)")
    lines.append(f"settled: U of the measurement's two halves differ by at most {fmt(runs['drift_sigma_max'].max(), 2)} "
                 "combined SE in any run")
    for _, r in table[table["source"] == "fit"].iterrows():
        check = (f"; at r0 = {fmt(r['check_r0'])} r_I it predicts {_pm(r['check_predicted'], r['check_predicted_err'])}, "
                 f"measured {_pm(r['check_measured'], r['check_measured_err'])} ({fmt(r['check_sigma'], 2)} SE)"
                 if np.isfinite(r.get("check_sigma", math.nan)) else "")
        lines.append(f"the bath's share, {_label(r).split(' r0')[0]}: ζ(r0) = ζ∞ (1 + c r_I/r0) through r0 = {r['fit_r0']} "
                     f"r_I: ζ∞ = {_pm(r['zeta'], r['zeta_err'])} g/s, c = {_pm(r['c_bath'], r['c_bath_err'])}{check}")
    return lines


def section(tables: dict, block: dict, quotes: dict) -> list[str]:
    """The section's Markdown lines (tables["dem_drag"]: figures/dem_drag.csv; block["dem_drag_se"]:
    the criteria's standard errors); nothing where the run has no dem_drag table."""
    if "dem_drag" not in tables:
        return []
    table, k = tables["dem_drag"], float(block["dem_drag_se"])
    n = int((table["source"] == "runs").sum())
    out = ["", HEADING, "",
           "Eq. (drag) measured in the paper's own scene (data/dem/drag/; docs/dem-drag.md): the scene's box with a "
           "constant force F on the free intruder, ζ = F/U from its drift U relative to the bath (the weighted slope over "
           f"a point's forces), and at F = 0 the Einstein estimate T_I/D_I. {n} points (figures/dem_drag; every number "
           "of each in [figures/dem_drag_points.md](dem_drag_points.md)). DEM: a point's measurement ± its standard "
           "error (SE); models: at the shell next to the intruder (contact to 2 r_I), its measured ν and T, Appendix A's "
           "μ. The scene's bath beyond r0 adds to the drag: the unbounded fluid's is the limit r0 → ∞ (checks below).",
           "", *table_header("#", "Claim (the paper's words)", "Criterion", "DEM", "Model", "Verdict")]
    for i, c in enumerate(rows(table, k), 1):
        a = glance.anchor(HEADING, i)
        dem = c["dem"] + ([glance.points_link(a)] if c["points"] else [])
        doc = None
        if c["points"]:
            doc = glance.points_document(f"The drag in the DEM, row {i}: {c['short']}",
                                         [f"Criterion: {c['criterion']}.", "",
                                          "DEM: the point's measurement ± its standard error; model: at the point's "
                                          "measured shell."], c["points"])
        out.append(glance.row(HEADING, i, [cell([quoted(quotes[c["id"]])]), cell([c["criterion"]]), cell(dem),
                                           cell(c["model"]), glance.verdict_cell(c["word"], c["detail"])],
                              c["short"], c["word"], c["deciding"], points=doc))
    out += ["", "Checked before believed (the nulls, the momentum balance, the bath's share):", ""]
    out += [f"- {line}" for line in checks(table, k)]
    return out


# ---- the section "With the intruder's weight": u_s with the measured drag --------------------------
#: The weight section's scenes (figures/weight.csv's scene_name) whose u_s the measured drag is put
#: into, in 3D (the DEM's drag is 3D's), with the nu of their DEM points.
WEIGHT_SCENES = (("fig5_2d", "Fig. 5's scene in 3D", 0.25), ("fig3_3d", "Fig. 3's scene in 3D", 0.34))


def measured_settling(weight: pd.DataFrame, drag: pd.DataFrame, scene_name: str, nu: float, form: str) -> pd.DataFrame:
    """u_s at a scene of figures/weight.csv, in 3D (linearised field, C(nu) ``form``), with 6 pi mu r_I
    replaced by the DEM's zeta: u_s x zeta_paper / zeta, the ratio of the DEM point at the scene's nu,
    e = 1 (the elastic gas), r0 = 2 r_I (the scene's drag) and r0 -> inf where it was run. The ratio is
    dimensionless: for hard grains it does not depend on r_F, rho or T0. One row per (phi, r0, weight)."""
    rows = weight[(weight["scene_name"] == scene_name) & (weight["curve"] == "settling")]
    if not len(rows):
        return pd.DataFrame()
    row = rows.iloc[0]
    keys = {k: float(row[k]) for k in ("e", "nu", "N", "r0_ratio", "r_F", "rho", "T0", "g")}
    pts = drag[(drag["D"] == 3) & np.isclose(drag["nu_set"], nu) & np.isclose(drag["e"], 1.0)
               & (~np.isfinite(drag["r0_ratio"]) | np.isclose(drag["r0_ratio"], 2.0)) & np.isfinite(drag["zeta"])]
    out = []
    for _, r in pts.sort_values(["r0_ratio", "phi"]).iterrows():
        scene = Scene(D=3, phi=float(r["phi"]), **keys)
        ratio = r["zeta_paper"] / r["zeta"]
        for w in ("omitted", "included"):
            u = float(settling_velocity(scene, "linearised", form, w))
            out.append(dict(phi=float(r["phi"]), r0=float(r["r0_ratio"]), weight=w, u_paper=u, ratio=ratio,
                            u_dem=u * ratio, u_dem_err=abs(u) * ratio * r["zeta_err"] / r["zeta"]))
    return pd.DataFrame(out)


def claim_measured_drag(tables: dict, fmt_):
    """The weight section's row on the measured drag, in its rows' form (claim id, criterion, the cells
    of each form of C, None, (verdict, detail), deciding numbers, short claim) and its points table's
    lines, one per (form of C, scene, r0): the cells hold Fig. 5's scene at r0 = 2 r_I, which decides
    the verdict; None where the run has no dem_drag table. The paper's claim that u_s grows with phi, with the DEM's drag in place of
    6 pi mu r_I at Fig. 5's scene in 3D (and Fig. 3's, where the DEM has its nu)."""
    if "dem_drag" not in tables or "weight" not in tables:
        return None
    drag, weight = tables["dem_drag"], tables["weight"]
    cols, grows_all, points = {}, [], []
    for form in ("printed", "corrected"):
        lines = []
        for scene_name, label, nu in WEIGHT_SCENES:
            t = measured_settling(weight, drag, scene_name, nu, form)
            if not len(t):
                continue
            for r0, part in t.groupby("r0", sort=False):
                parts, grows = [], []
                for w_name, w in part.groupby("weight", sort=False):
                    w = w.sort_values("phi")
                    parts.append(f"{_range(w['u_dem'], 3)} cm/s (weight {w_name})")
                    if len(w) >= 2:
                        grows.append(f"weight {w_name}: "
                                     + ("grows" if np.all(np.diff(w["u_dem"].to_numpy()) > 0) else "does not grow"))
                    if scene_name == "fig5_2d" and np.isclose(r0, 2.0) and len(w) >= 2:
                        grows_all.append((form, w_name, bool(np.all(np.diff(w["u_dem"].to_numpy()) > 0))))
                where = (f"{label}, r0 = {'∞' if not np.isfinite(r0) else fmt_(r0)} r_I, φ = "
                         f"{', '.join(fmt_(p) for p in sorted(set(part['phi'])))}")
                line = f"{where}: u_s = {'; '.join(parts)}, × {_range(part['ratio'], 2)} of 6πμr_I's"
                points.append((f"{form} C, {where}", f"u_s = {'; '.join(parts)}",
                               f"× {_range(part['ratio'], 2)} of 6πμr_I's", "; ".join(grows) or "one φ"))
                if scene_name == "fig5_2d" and np.isclose(r0, 2.0):  # the row's cells: the deciding scene
                    lines.append(line)
        cols[form] = lines or ["no DEM point at the scenes' ν yet"]
    words = [SUPPORTED if g else CONTRADICTED for *_, g in grows_all]
    word = combine(words) if words else UNTESTABLE
    detail = "; ".join(f"{form} C, weight {w}: {'grows' if g else 'does not grow'}" for form, w, g in grows_all)
    fig5 = measured_settling(weight, drag, "fig5_2d", 0.25, "corrected")
    two = fig5[np.isclose(fig5["r0"], 2.0) & (fig5["weight"] == "omitted")] if len(fig5) else fig5
    deciding = (f"Fig. 5 in 3D, r0 = 2r_I: u_s × {_range(two['ratio'], 2)} of 6πμr_I's at φ = "
                f"{', '.join(fmt_(p) for p in two['phi'])}") if len(two) else "no DEM point yet"
    crit = ("u_s (Eq. (us), linearised field) at Fig. 5's scene in 3D with the DEM's ζ in place of 6πμr_I: u_s × 6πμr_I/ζ, "
            "the DEM's ratio at the scene's ν and e = 1, r0 = 2 r_I (the scene's drag; r0 → ∞ where run, and Fig. 3's "
            "scene where the DEM has its ν), growing with φ over the DEM's φ, with the weight and without")
    return ("rise_velocity_grows_with_phi", crit, cols, None, (word, detail or "no DEM point yet"),
            deciding[:glance.NUMBERS_MAX], "with the DEM's measured drag: u_s grows with φ", points)
