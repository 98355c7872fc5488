"""figures/claims.md: each claim of the paper, the numbers this run computes, a verdict.

Every number in the table is computed here from the run's figure CSVs (each row carries
its full scene) or from the library at scenes read from those CSVs and the config; none is
typed in. Each verdict follows from the numbers by the criterion printed next to it, whose
thresholds come from config/config.yaml (evidence.claims). A second table flags physically
impossible or questionable results of each variant.

The functions take plain tables and dicts (tests/evidence/test_claims.py calls them);
the Snakemake entry point at the bottom is a few lines.
"""


import math
from pathlib import Path

import numpy as np
import pandas as pd

from brazilnut import (EXPANSION_FORMS, FIELDS, SCENE_KEYS, Scene, expansion_C, height, rise_velocity,
                       settling_velocity, temperature_difference, temperature_ratio)
from brazilnut.motion import density_contrast
from brazilnut.temperature import decay_rates
from common.claims_weight import section as weight_section
from common.dem_validation import shape, shape_chi2, summary


SUPPORTED, CONTRADICTED, UNTESTABLE = "supported", "contradicted", "not testable here"


# ---------------------------------------------------------------- helpers
def fmt(x, digits=4):
    """A number for the table: 4 significant digits, nan/inf spelled out."""
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x != 0 and not 1e-3 <= abs(x) < 1e5:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}"


def cell(lines):
    """Lines as one Markdown table cell."""
    return "<br>".join(str(l).replace("|", "\\|") for l in lines)


def scene_of(rows: pd.DataFrame) -> Scene:
    """The scenes of rows (one D) as one array Scene."""
    D = rows["D"].unique()
    assert len(D) == 1, "one D per call"
    return Scene(D=int(D[0]), **{k: rows[k].to_numpy(float) for k in SCENE_KEYS if k != "D"})


def one_scene(row, **override) -> Scene:
    values = {k: (override[k] if k in override else row[k]) for k in SCENE_KEYS}
    return Scene(D=int(values.pop("D")), **{k: float(v) if np.ndim(v) == 0 else v for k, v in values.items()})


def curves(table, by):
    """(key, curve sorted by phi) for each group of table by the columns `by`."""
    for key, curve in table.groupby(list(by), sort=True):
        yield key, curve.sort_values("phi")


def claim(id, criterion, numbers, verdict, figure, corrected=None):
    """A row of the table. numbers/corrected: lines for the printed and corrected columns;
    corrected=None means the quantity does not involve C(nu)."""
    return {"id": id, "criterion": criterion, "printed": numbers,
            "corrected": corrected if corrected is not None else ["same: does not involve C(ν)"],
            "verdict": verdict, "figure": figure}


def join_verdicts(by_form):
    """'supported' if all forms agree, else 'printed: x; corrected: y'."""
    vals = list(by_form.values())
    if all(v == vals[0] for v in vals):
        return vals[0]
    return "; ".join(f"{k}: {v}" for k, v in by_form.items())


# ---------------------------------------------------------------- the claims
def claim_tau_above_one(fig2):
    lines, ok = [], True
    for (D, field), part in fig2[fig2["e"] < 1].groupby(["D", "field"]):
        i = part["tau"].idxmin()
        lam_I, lam_F = [], []
        for _, sub in part.groupby("D"):
            a, b = decay_rates(scene_of(sub), field)
            lam_I.append(np.asarray(a)), lam_F.append(np.asarray(b))
        premise = int(np.sum(np.concatenate(lam_F) > np.concatenate(lam_I)))
        ok &= bool((part["tau"] > 1).all())
        lines.append(f"D={D} {field}: min τ = {fmt(part.loc[i, 'tau'], 6)} (φ={fmt(part.loc[i, 'phi'])}, "
                     f"e={fmt(part.loc[i, 'e'])}); λ_F > λ_I on {premise}/{len(part)} rows")
    return claim("tau_above_one", "supported if τ > 1 on every row of fig2_tau.csv with e < 1 (D = 2, 3, both fields)",
                 lines, SUPPORTED if ok else CONTRADICTED, "fig2_tau")


def claim_tau_near_unity(fig2, tol, e_value=0.99):
    part = fig2[np.isclose(fig2["e"], e_value, rtol=0, atol=1e-12)]
    crit = (f"supported if |τ − 1| ≤ {fmt(tol)} at every plotted φ (fig2_tau: φ = {fmt(fig2['phi'].min())}–"
            f"{fmt(fig2['phi'].max())}) for e = {e_value}, D = 2, 3, both fields; otherwise contradicted beyond "
            f"the largest φ where it holds")
    if part.empty:
        return claim("tau_near_unity_at_e_099", crit, [f"fig2_tau.csv has no e = {e_value} rows"], UNTESTABLE, "fig2_tau")
    lines, ok, limits = [], True, []
    for (D, field), curve in curves(part, ["D", "field"]):
        dev = (curve["tau"] - 1).abs().to_numpy()
        good = dev <= tol
        holds_to = curve["phi"].to_numpy()[np.argmin(good)] if not good.all() else curve["phi"].max()
        first_bad = None if good.all() else float(curve["phi"].to_numpy()[np.argmin(good)])
        ok &= bool(good.all())
        if first_bad is not None:
            limits.append(first_bad)
        lines.append(f"D={D} {field}: τ − 1 from {fmt(dev.min())} to {fmt(dev.max())}"
                     + (f"; |τ − 1| > {fmt(tol)} from φ = {fmt(first_bad)}" if first_bad is not None else ""))
    verdict = SUPPORTED if ok else f"{CONTRADICTED} for φ ≥ {fmt(min(limits))} (holds below)"
    return claim("tau_near_unity_at_e_099", crit, lines, verdict, "fig2_tau")


def claim_tau_grows(fig2):
    lines, n_tau, n_dT, n = [], 0, 0, 0
    peaks = []
    for (D, e, field), curve in curves(fig2[fig2["e"] < 1], ["D", "e", "field"]):
        n += 1
        tau_up = bool(np.all(np.diff(curve["tau"].to_numpy()) > 0))
        dT = np.asarray(temperature_difference(scene_of(curve), field))
        dT_up = bool(np.all(np.diff(dT) > 0))
        n_tau += tau_up
        n_dT += dT_up
        if not dT_up:
            peaks.append((D, field, e, float(curve["phi"].to_numpy()[np.argmax(dT)])))
    lines.append(f"τ strictly increasing in φ on {n_tau}/{n} curves (D, e, field) of fig2_tau")
    lines.append(f"ΔT strictly increasing in φ on {n_dT}/{n} curves")
    for D in sorted({p[0] for p in peaks}):
        ps = [p for p in peaks if p[0] == D]
        lo, hi = min(p[3] for p in ps), max(p[3] for p in ps)
        lines.append(f"D={D}: ΔT peaks at φ = {fmt(lo)}–{fmt(hi)} (over e and fields), then falls")
    if n_tau == n and n_dT == n:
        verdict = SUPPORTED
    elif n_tau == n:
        verdict = f"τ: {SUPPORTED}; ΔT (the quoted quantity): {CONTRADICTED} beyond its peak"
    else:
        verdict = CONTRADICTED
    return claim("tau_grows_with_phi",
                 "supported if τ and ΔT = T1(0) − T2(0) (the quantity the sentence names) strictly increase with φ "
                 "on every fig2_tau curve with e < 1",
                 lines, verdict, "fig2_tau")


def _u_s_peak(row, field, form, phi_max, num=600):
    s = one_scene(row, phi=np.linspace(1.0, phi_max, num))
    u = np.asarray(settling_velocity(s, field, form))
    return float(np.linspace(1.0, phi_max, num)[np.argmax(u)])


def claim_rise_velocity_grows(fig5, fig4, phi_wide):
    crit = (f"supported if u_s strictly increases with φ over fig5_settling's φ range in every variant; "
            f"the peak of u_s on 1 ≤ φ ≤ {fmt(phi_wide)} is reported at the Fig. 5 and Fig. 3/4 scenes")
    cols, verdicts = {}, {}
    for form in EXPANSION_FORMS:
        lines, ok = [], True
        for field, curve in curves(fig5[fig5["expansion"] == form], ["field"]):
            field = field[0] if isinstance(field, tuple) else field
            up = bool(np.all(np.diff(curve["u_s"].to_numpy()) > 0))
            ok &= up
            row5 = curve.iloc[0]
            row4 = fig4.iloc[0]
            lines.append(f"Fig. 5 {field}: increasing on φ = {fmt(curve['phi'].min())}–{fmt(curve['phi'].max())}: "
                         f"{'yes' if up else 'no'}; peak at φ = {fmt(_u_s_peak(row5, field, form, phi_wide))} (Fig. 5), "
                         f"{fmt(_u_s_peak(row4, field, form, phi_wide))} (Fig. 3/4 scene)")
        cols[form] = lines
        verdicts[form] = SUPPORTED + " on the plotted range; u_s falls beyond its peak" if ok else CONTRADICTED
    return claim("rise_velocity_grows_with_phi", crit, cols["printed"], join_verdicts(verdicts),
                 "fig5_settling, fig3_velocity", corrected=cols["corrected"])


def claim_cooke(fig4, cooke, tol_decades):
    crit = (f"with points: supported if the median |log10(z_model / z_measured)| ≤ {fmt(tol_decades)} "
            f"(order of magnitude) at the points' times (their φ, or when unstated the plotted φ nearest the "
            f"median of Fig. 4's; Fig. 4's first field)")
    cols, verdicts = {}, {}
    for form in EXPANSION_FORMS:
        part = fig4[fig4["expansion"] == form]
        lines = []
        for phi, curve in part.groupby("phi"):
            curve = curve.sort_values("t")
            z60 = np.interp(60.0, curve["t"], curve["z"])
            lines.append(f"φ={fmt(phi)}: z(60 s) = {fmt(z60)} cm")
        if len(cooke):
            devs = []
            for _, p in cooke.iterrows():
                phis = part["phi"].unique()
                phi = p["phi"] if not pd.isna(p["phi"]) else phis[np.argmin(np.abs(phis - np.median(phis)))]
                field = part["field"].iloc[0]
                z = float(height(one_scene(part.iloc[0], phi=float(phi)), float(p["t_s"]), field, form))
                devs.append(abs(math.log10(z / p["z_cm"])) if z > 0 and p["z_cm"] > 0 else math.inf)
            med = float(np.median(devs))
            lines.append(f"{len(cooke)} points: median |log10 ratio| = {fmt(med)}")
            verdicts[form] = SUPPORTED if med <= tol_decades else CONTRADICTED
        else:
            verdicts[form] = (f"{UNTESTABLE}: data/cooke1996_points.csv has no rows (Cooke et al.'s heights are "
                              "not available; data/README.md)")
        cols[form] = lines
    return claim("cooke_order_of_magnitude", crit, cols["printed"], join_verdicts(verdicts), "fig4_height",
                 corrected=cols["corrected"])


def claim_duran_fit(fig5, duran, chi2_max, rel_max, phi_min=4.0):
    crit = (f"with points at φ > {fmt(phi_min)}: supported if χ²/n ≤ {fmt(chi2_max)} (no fitted parameter) when "
            f"every point has an error bar, else if the rms of u_model/u − 1 ≤ {fmt(rel_max)}")
    pts = duran[duran["phi"] > phi_min] if len(duran) else duran
    cols, verdicts = {}, {}
    for form in EXPANSION_FORMS:
        lines, vs = [], []
        for field, curve in fig5[fig5["expansion"] == form].groupby("field"):
            if len(pts):
                u = np.asarray(settling_velocity(one_scene(curve.iloc[0], phi=pts["phi"].to_numpy(float)), field, form))
                if pts["u_err_cm_s"].notna().all() and (pts["u_err_cm_s"] > 0).all():
                    chi2 = float(np.mean(((u - pts["u_s_cm_s"]) / pts["u_err_cm_s"]) ** 2))
                    lines.append(f"{field}: χ²/n = {fmt(chi2)} over {len(pts)} points")
                    vs.append(chi2 <= chi2_max)
                else:
                    rms = float(np.sqrt(np.mean((u / pts["u_s_cm_s"] - 1) ** 2)))
                    lines.append(f"{field}: rms(u_model/u − 1) = {fmt(rms)} over {len(pts)} points")
                    vs.append(rms <= rel_max)
            else:
                at = curve.iloc[(curve["phi"] - phi_min).abs().argsort()[:1]]
                lines.append(f"{field}: u_s(φ = {fmt(at['phi'].iloc[0])}) = {fmt(at['u_s'].iloc[0])} cm/s, "
                             f"u_s(φ = {fmt(curve['phi'].max())}) = {fmt(curve['u_s'].iloc[-1])} cm/s")
        cols[form] = lines
        if len(pts):
            verdicts[form] = SUPPORTED if all(vs) else CONTRADICTED
        else:
            verdicts[form] = (f"{UNTESTABLE}: data/duran1994_points.csv has no rows at φ > {fmt(phi_min)} "
                              "(Duran et al.'s values are not available; data/README.md)")
    return claim("duran_fit", crit, cols["printed"], join_verdicts(verdicts), "fig5_settling",
                 corrected=cols["corrected"])


def claim_phi_2_one_minute(fig4, grain_diameters, phi=2.0, t=60.0, hour=3600.0):
    crit = (f"“very close to zero” is taken as z(60 s) < {fmt(grain_diameters)} grain diameter(s) 2 r_F at the "
            f"Fig. 4 scene; z(1 h) is shown for the inference “therefore this threshold should not exist”")
    cols, verdicts = {}, {}
    for form in EXPANSION_FORMS:
        part = fig4[(fig4["expansion"] == form) & np.isclose(fig4["phi"], phi)]
        if part.empty:
            cols[form], verdicts[form] = [f"fig4_height.csv has no φ = {fmt(phi)} rows"], UNTESTABLE
            continue
        lines, vs = [], []
        for field, curve in part.groupby("field"):
            curve = curve.sort_values("t")
            z = float(np.interp(t, curve["t"], curve["z"]))
            row = curve.iloc[0]
            d = 2 * float(row["r_F"])
            slope = float(rise_velocity(one_scene(row), t, field, form))
            z_hour = float(height(one_scene(row), hour, field, form))
            lines.append(f"{field}: z(60 s) = {fmt(z)} cm = {fmt(z / d)} grain diameters; slope u(60 s) = "
                         f"{fmt(slope)} cm/s; z(1 h) = {fmt(z_hour)} cm = {fmt(z_hour / d)} grain diameters")
            vs.append(z < grain_diameters * d)
        cols[form] = lines
        verdicts[form] = SUPPORTED + " (z(60 s) small); the inference is tested by the next two rows" if all(vs) else CONTRADICTED
    return claim("phi_2_after_one_minute", crit, cols["printed"], join_verdicts(verdicts), "fig4_height",
                 corrected=cols["corrected"])


def claim_no_threshold(fig5):
    cols, verdicts = {}, {}
    for form in EXPANSION_FORMS:
        part = fig5[(fig5["expansion"] == form) & (fig5["e"] < 1)]
        lines = []
        for field, curve in curves(part, ["field"]):
            field = field[0] if isinstance(field, tuple) else field
            lines.append(f"{field}: min u_s = {fmt(curve['u_s'].min())} cm/s at φ = {fmt(curve.loc[curve['u_s'].idxmin(), 'phi'])}")
        cols[form] = lines
        verdicts[form] = SUPPORTED if (part["u_s"] > 0).all() else CONTRADICTED
    return claim("model_has_no_threshold", "supported if u_s > 0 at every φ of fig5_settling (a smooth closed form: "
                 "no φ where motion stops)", cols["printed"], join_verdicts(verdicts), "fig5_settling",
                 corrected=cols["corrected"])


def claim_threshold_observational(obs, phi_c, t_c, tol):
    crit = (f"supported if, at t_obs = {fmt(t_c)} s and for at least one assumed detection height, the apparent "
            f"threshold is found, not bounded (> 1), and within ±{fmt(100 * tol)} % of φ_c = {fmt(phi_c)}; "
            f"contradicted otherwise (the model then predicts a visible rise of φ < φ_c within the hour, "
            f"or none above it)")
    at = obs[np.isclose(obs["observation_s"], t_c, rtol=1e-12)]
    cols, verdicts = {}, {}
    for form in EXPANSION_FORMS:
        part = at[at["expansion"] == form]
        if part.empty:
            cols[form], verdicts[form] = [f"observation_threshold.csv has no t_obs = {fmt(t_c)} s rows"], UNTESTABLE
            continue
        lines, ok = [], False
        for _, r in part.iterrows():
            if r["bounded"]:
                state = "≤ 1 (bounded: φ = 1 already rises past it)"
            elif not r["found"]:
                state = f"> {fmt(r['phi_search_max'])} (no φ searched rises past it)"
            else:
                state = fmt(r["phi_apparent"])
                ok |= abs(r["phi_apparent"] / phi_c - 1) <= tol
            lines.append(f"{r['field']}, detection {r['detection']} ({fmt(r['detection_cm'])} cm): φ_app = {state}")
        cols[form] = lines
        verdicts[form] = SUPPORTED if ok else CONTRADICTED
    return claim("threshold_is_observational", crit, cols["printed"], join_verdicts(verdicts),
                 "observation_threshold", corrected=cols["corrected"])


def claim_equipartition(fig2, e_values, limit_tol):
    crit = (f"supported if τ(e = 1) = 1 exactly and τ − 1 falls monotonically along e = "
            f"{', '.join(fmt(e, 7) for e in e_values)} to ≤ {fmt(limit_tol)} at the last e < 1, at the largest φ of "
            f"fig2_tau, D = 2, 3, both fields")
    lines, ok = [], True
    e = np.array(sorted(e_values), dtype=float)
    for (D, field), part in fig2.groupby(["D", "field"]):
        row = part.loc[part["phi"].idxmax()]
        tau = np.asarray(temperature_ratio(one_scene(row, e=e), field), dtype=float)
        below = tau[e < 1] - 1
        good = bool(np.all(np.diff(below) < 0) and below[-1] <= limit_tol and np.all(tau[e == 1] == 1))
        ok &= good
        lines.append(f"D={D} {field}, φ={fmt(row['phi'])}: τ − 1 = " + ", ".join(fmt(x, 3) for x in below)
                     + (f"; τ(1) = {fmt(tau[e == 1][0], 17)}" if np.any(e == 1) else ""))
    return claim("equipartition_restored", crit, lines, SUPPORTED if ok else CONTRADICTED, "fig2_tau")


def claim_dilute_limit(nu_small, tol):
    cols, verdicts = {}, {}
    for form in EXPANSION_FORMS:
        lines, ok = [], True
        for D in (2, 3):
            C = float(expansion_C(D, nu_small, form))
            ok &= abs(C - 1) <= tol
            lines.append(f"D={D}: C(ν = {fmt(nu_small)}) = {fmt(C, 6)}")
        cols[form] = lines
        verdicts[form] = SUPPORTED if ok else CONTRADICTED
    return claim("dilute_limit_of_c", f"supported if |C(ν) − 1| ≤ {fmt(tol)} at ν = {fmt(nu_small)}, D = 2 and 3",
                 cols["printed"], join_verdicts(verdicts), "(number only)", corrected=cols["corrected"])


def claim_linearisation(model_error, scenes, tol):
    crit = (f"adequate (supported) if |u_s(linearised) / u_s(exact) − 1| ≤ {fmt(100 * tol)} % at every φ of the "
            f"paper's Fig. 3/4 and Fig. 5 scenes; model_error shows the whole (φ, e) plane")
    lines, ok = [], True
    for D, part in model_error.groupby("D"):
        for col, what in (("rel_diff", "τ"), ("u_s_rel_diff", "u_s")):
            frac = float(np.mean(part[col].abs() <= tol))
            lines.append(f"model_error D={D}: max |Δ{what}/{what}| = {fmt(part[col].abs().max())}; "
                         f"≤ {fmt(100 * tol)} % on {fmt(100 * frac, 3)} % of the (φ, e) grid")
    for name, rows in scenes.items():
        for D, part in rows.groupby("D"):
            s = scene_of(part)
            rel = np.abs(np.asarray(temperature_difference(s, "linearised")) /
                         np.asarray(temperature_difference(s, "exact")) - 1)
            ok &= bool(np.all(rel <= tol))
            k = int(np.argmax(rel))
            lines.append(f"{name} (D={D}): max |Δu_s/u_s| = {fmt(rel[k])} at φ = {fmt(part['phi'].to_numpy()[k])}")
    return claim("linearisation", crit, lines, SUPPORTED if ok else CONTRADICTED, "model_error")


# ---------------------------------------------------------------- physical consistency
def flag_alpha_dT(scenes, small):
    """alpha DeltaT >= 1: effective density rho (1 - alpha DeltaT) <= 0 (Sec. IV)."""
    out = []
    for form in EXPANSION_FORMS:
        for field in FIELDS:
            lines, worst = [], 0.0
            for name, rows in scenes.items():
                for D, part in rows.groupby("D"):
                    part = part.sort_values("phi")
                    s = scene_of(part)
                    a = np.asarray(density_contrast(s, field, form), dtype=float)
                    a = np.broadcast_to(a, (len(part),))
                    worst = max(worst, float(a.max()))
                    phis = part["phi"].to_numpy()
                    neg = phis[a >= 1]
                    big = phis[a > small]
                    txt = f"{name}: max αΔT = {fmt(a.max())}"
                    if len(neg):
                        txt += f"; αΔT ≥ 1 for φ in [{fmt(neg.min())}, {fmt(neg.max())}] ({len(neg)}/{len(phis)} rows)"
                    if len(big):
                        txt += f"; > {fmt(small)} for φ ≥ {fmt(big.min())}"
                    lines.append(txt)
            status = ("IMPOSSIBLE: negative effective density" if worst >= 1 else
                      f"questionable: αΔT > {fmt(small)}, beyond the first order of Eq. (vol)" if worst > small else "ok")
            out.append({"flag": "αΔT ≥ 1 gives ρ̃ = ρ(1 − αΔT) ≤ 0", "variant": f"{form} C, {field}",
                        "numbers": lines, "status": status})
    return out


def flag_grain_sized_intruder(fig2, fig5, hour=3600.0):
    lines = []
    for (D, field), part in fig2[(fig2["phi"] == 1) & (fig2["e"] < 1)].groupby(["D", "field"]):
        lines.append(f"fig2 D={D} {field}: τ(φ=1) = {fmt(part['tau'].min(), 6)}–{fmt(part['tau'].max(), 6)} over e")
    for (field, form), part in fig5[fig5["phi"] == 1].groupby(["field", "expansion"]):
        row = part.iloc[0]
        z = float(height(one_scene(row), hour, field, form))
        lines.append(f"fig5 {field} {form}: u_s(φ=1) = {fmt(row['u_s'])} cm/s, z(1 h) = {fmt(z)} cm "
                     f"= {fmt(z / (2 * row['r_F']))} grain diameters")
    rises = bool((fig5.loc[fig5["phi"] == 1, "u_s"] > 0).any())
    return [{"flag": "an intruder identical to the bed grains (φ = 1) is hotter (τ > 1) and rises (u_s > 0); "
                     "Eq. (gammaI) has n/V where Eq. (gammaF) has n², so ξ_I = ξ_F / N at φ = 1",
             "variant": "all", "numbers": lines, "status": "IMPOSSIBLE: segregation of identical grains" if rises else "ok"}]


def flag_geometry(sensitivity, scenes):
    """The region of Fig. 1 must fit in the bed (Omega_D r0^D / D <= V = N / n); the shell
    r_I < r <= r0 holds nu phi^D (r0_ratio^D - 1) grains."""
    lines, bad = [], 0
    n_rows = int(len(sensitivity))
    bad = int((~sensitivity["region_fits"].astype(bool)).sum()) if n_rows else 0
    lines.append(f"sensitivity: region of Fig. 1 larger than the bed on {bad}/{n_rows} rows")
    shell_lines, few = [], False
    for name, rows in scenes.items():
        for D, part in rows.groupby("D"):
            s = scene_of(part)
            bad_here = int(np.sum(np.asarray(s.region_volume) > np.asarray(s.V)))
            bad += bad_here
            grains = np.asarray(s.shell_grains)
            few |= bool(np.any(grains < 1))
            lines.append(f"{name} (D={D}): region larger than the bed on {bad_here}/{len(part)} rows")
            below = part["phi"].to_numpy()[grains < 1]
            shell_lines.append(f"{name} (D={D}): {fmt(grains.min())}–{fmt(grains.max())} grains in the shell"
                               + (f"; fewer than one for φ ≤ {fmt(below.max())}" if len(below) else ""))
    out = [{"flag": "region of Fig. 1 (radius r0 = r0_ratio r_I) larger than the bed V = N/n", "variant": "all",
            "numbers": lines, "status": "IMPOSSIBLE geometry" if bad else "ok"},
           {"flag": "a continuum temperature field in a shell r_I < r ≤ r0 holding ν φ^D (r0_ratio^D − 1) < 1 grains",
            "variant": "all", "numbers": shell_lines, "status": "questionable" if few else "ok"}]
    return out


def sensitivity_summary(sens, phis):
    lines = []
    for varied, part in sens[(sens["expansion"] == sens["expansion"].iloc[0])].groupby("varied", sort=False):
        for phi in phis:
            near = part.loc[(part["phi"] - phi).abs() == (part["phi"] - phi).abs().min()]
            vals = near.groupby(varied)["u_s"].first()
            lines.append(f"{varied} ∈ {{{', '.join(fmt(v) for v in vals.index)}}} at φ = {fmt(near['phi'].iloc[0])}: "
                         f"u_s from {fmt(vals.min())} to {fmt(vals.max())} cm/s (factor {fmt(vals.max() / vals.min(), 3)})")
    return lines


# ---------------------------------------------------------------- against the DEM
# The model at each DEM run's measured scene (figures/dem_validation.csv, built by
# common/dem_validation.py) against what the runs measured. Means over a variant's seeds,
# errors from the seeds' spread; every criterion allows k combined standard errors
# (k = dem_validation.se_criterion). The verdicts use the exact field; the linearised
# field's numbers are shown beside them.
UNRESOLVED = "not resolved by the DEM's errors"
NO_SWEEP = f"{UNTESTABLE}: no variant was measured at more than one φ"
DEM_FIELD = "exact"


def dem_claim(id, criterion, dem, model, verdict):
    """A row of the section: the DEM's numbers, the model's, the verdict."""
    return {"id": id, "criterion": criterion, "dem": dem, "model": model, "verdict": verdict}


def dem_means(validation):
    from common.dem_validation import summary
    return summary(validation)


def _variants(means, min_phis=1):
    """Variants with at least two seeds at each phi (a standard error) and at least min_phis phi."""
    per = means.groupby("geometry").agg(seeds=("n_seeds", "min"), phis=("phi", "nunique"))
    return [g for g in dict.fromkeys(means["geometry"]) if per.loc[g, "seeds"] >= 2 and per.loc[g, "phis"] >= min_phis]


def _sweeps(means):
    """The variants measured at more than one phi (the others are convergence checks at one phi)."""
    return _variants(means, min_phis=2)


def _variant(means, geometry, field=DEM_FIELD, expansion="corrected"):
    m = means[(means["geometry"] == geometry) & (means["field"] == field) & (means["expansion"] == expansion)]
    return m.sort_values("phi")


def _pm(x, se):
    return f"{fmt(x, 3)} ± {fmt(se, 2)}" if np.isfinite(se) else fmt(x, 3)


def _phis(phis):
    phis = list(phis)
    return "none" if not phis else "φ = " + ", ".join(fmt(p, 3) for p in phis)


def _joined(verdicts):
    """'key: verdict; ...', or NO_SWEEP where there is nothing to judge."""
    return "; ".join(f"{key}: {v}" for key, v in verdicts.items()) if verdicts else NO_SWEEP


def _where_verdict(parts, what):
    """'supported' if every variant holds at every phi tested, 'contradicted' if none at any,
    else the variants and phi where it holds."""
    if not parts:
        return NO_SWEEP
    held = [(g, phis) for g, phis, n in parts if len(phis)]
    if all(len(phis) == n for _, phis, n in parts):
        return SUPPORTED
    if not held:
        return CONTRADICTED
    return f"partly: {what} in " + "; ".join(f"{g} at {_phis(phis)}" for g, phis in held) + "; not elsewhere"


def _combined(*errors):
    from common.dem_validation import combined_se
    return combined_se(*errors)


def _rows(m, column):
    return m[column].to_numpy(float), m[f"{column}_sem"].to_numpy(float)


def _pairs(points):
    """'2d φ = 4, 3d φ = 1.5' for (variant, phi) points."""
    return ", ".join(f"{g} φ = {fmt(p, 3)}" for g, p in points) or "none"


def claim_dem_shell_hotter(means, k):
    dem, model, hot, cold, null_fails, agree, resolved = [], [], [], [], [], [], []
    for g in _variants(means):
        m = _variant(means, g)
        phi = m["phi"].to_numpy(float)
        (d, se), (mod, _), (diff, diff_se) = (_rows(m, c) for c in ("shell_ratio_dem", "shell_ratio_model",
                                                                    "shell_ratio_diff"))
        lin = _variant(means, g, field="linearised")["shell_ratio_model"].to_numpy(float)
        big = phi > 1
        hot.append((g, phi[big & (d - 1 > k * se)], int(big.sum())))
        cold += [(g, p) for p in phi[big & (d - 1 < -k * se)]]
        null_fails += [(g, p) for p in phi[~big & (np.abs(d - 1) > k * se)]]
        agree.append((g, phi[np.abs(diff) <= k * diff_se], len(phi)))
        resolved += [(g, p) for p in phi[big & (mod - 1 > k * se)]]
        dem.append(f"{g}: " + "; ".join(f"φ = {fmt(p, 3)}: {_pm(x, e)}" for p, x, e in zip(phi, d, se)))
        line = (f"{g}: exact " + ", ".join(fmt(x, 4) for x in mod) + "; linearised " + ", ".join(fmt(x, 4) for x in lin)
                + "; DEM − model (paired) " + ", ".join(_pm(x, e) for x, e in zip(diff, diff_se)))
        if big.any():
            excess = (d[big] - 1) / (mod[big] - 1)
            line += f"; DEM excess / model excess {fmt(excess.min(), 3)} to {fmt(excess.max(), 3)}"
        model.append(line)
    if not hot:
        return dem_claim("shell_is_hotter", "", [], [], NO_SWEEP)
    verdict = (f"hotter: {_where_verdict(hot, 'hotter')}" + (f"; colder at {_pairs(cold)}" if cold else "")
               + (f"; the φ = 1 null fails at {_pairs(null_fails)}" if null_fails else "; the φ = 1 null holds")
               + f"; by the model's amount: {_where_verdict(agree, 'within the model')} (the DEM's errors tell the "
               f"model's excess from none only at {_pairs(resolved)})")
    return dem_claim("shell_is_hotter",
                     f"every variant with seeds (φ > 1): hotter if T_shell/T_far − 1 > {fmt(k)} SE, colder if below −{fmt(k)} "
                     f"SE; at φ = 1, a bed grain, |T_shell/T_far − 1| ≤ {fmt(k)} SE (the null). By the model's amount: the "
                     f"paired difference T_shell/T_far − ⟨T1/T2⟩_shell, run by run, within {fmt(k)} of its SE over seeds "
                     "(model: exact field)", dem, model, verdict)


def claim_dem_less_dense(means, k):
    dem, model, control, forms = [], [], [], {form: [] for form in EXPANSION_FORMS}
    for g in _variants(means):
        m = _variant(means, g)
        phi = m["phi"].to_numpy(float)
        d, se = _rows(m, "deficit_dem")
        dem.append(f"{g}: " + "; ".join(f"φ = {fmt(p, 3)}: {_pm(x, e)}" for p, x, e in zip(phi, d, se)))
        big = phi > 1
        if (~big).any() and big.any():  # the excess over the no-contrast shell of a bed grain
            excess, excess_se = d[big] - d[~big][0], np.hypot(se[big], se[~big][0])
            control.append((g, phi[big][excess > k * excess_se], int(big.sum())))
            dem.append(f"{g}: deficit − deficit(φ = 1) = " + ", ".join(_pm(x, e) for x, e in zip(excess, excess_se)))
        for form in EXPANSION_FORMS:
            mf = _variant(means, g, expansion=form)
            a = mf["alpha_dT_model"].to_numpy(float)
            diff, diff_se = _rows(mf, "deficit_diff")
            forms[form].append((g, phi[big & (np.abs(diff) <= k * diff_se)], int(big.sum())))
            model.append(f"{g}, {form} C: αΔT = " + ", ".join(fmt(x, 3) for x in a)
                         + f" (DEM / model {fmt((d / a).min(), 3)} to {fmt((d / a).max(), 3)})")
    if not forms["corrected"]:
        return dem_claim("shell_is_less_dense", "", [], [], NO_SWEEP)
    by = "; ".join(f"{form} C: {_where_verdict(forms[form], 'within αΔT')}" for form in EXPANSION_FORMS)
    verdict = (f"less dense than the φ = 1 shell: {_where_verdict(control, 'less dense') if control else NO_SWEEP}; "
               f"by αΔT (φ > 1): {by}")
    return dem_claim("shell_is_less_dense",
                     "every shell is less dense than the far fluid, the φ = 1 shell of a bed grain most (excluded volume), "
                     "so the test is against that control: less dense if 1 − ν_shell/ν_far exceeds its φ = 1 value by "
                     f"{fmt(k)} combined SE (variants with φ = 1). By the model's amount (φ > 1): the paired difference "
                     f"(1 − ν_shell/ν_far) − αΔT, run by run, within {fmt(k)} of its SE over seeds", dem, model, verdict)


def _weighted_slope(x, y, se):
    """Least-squares slope of y(x) with weights 1/se^2 and its standard error."""
    w = 1.0 / np.asarray(se, dtype=float) ** 2
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    xm = np.sum(w * x) / np.sum(w)
    sxx = np.sum(w * (x - xm) ** 2)
    slope = np.sum(w * (x - xm) * y) / sxx
    return float(slope), float(1.0 / np.sqrt(sxx))


def claim_dem_rise_grows(means, k):
    dem, model, dem_v, model_v = [], [], {}, {}
    for g in _sweeps(means):
        m = _variant(means, g)
        phi, u, se = (m[c].to_numpy(float) for c in ("phi", "rise_velocity_cm_s", "rise_velocity_cm_s_sem"))
        slope, slope_se = _weighted_slope(phi, u, se)
        dem.append(f"{g}: rise velocity " + "; ".join(f"φ = {fmt(p, 3)}: {_pm(x, e)}" for p, x, e in zip(phi, u, se))
                   + f" cm/s; weighted slope du/dφ = {_pm(slope, slope_se)} cm/s")
        dem_v[g] = SUPPORTED if slope > k * slope_se else CONTRADICTED if slope < -k * slope_se else UNRESOLVED
        ups = []
        for form in EXPANSION_FORMS:
            us = _variant(means, g, expansion=form)["u_s_model"].to_numpy(float)
            up = bool(np.all(np.diff(us) > 0))
            ups.append(up)
            model.append(f"{g}, {form} C: u_s = " + ", ".join(fmt(x, 3) for x in us)
                         + f" ({'increasing' if up else 'not increasing'})")
        model_v[g] = SUPPORTED if all(ups) else CONTRADICTED
    verdict = ("DEM: " + "; ".join(f"{g} {v}" for g, v in dem_v.items())
               + ". Model at the DEM's scenes: " + "; ".join(f"{g} {v}" for g, v in model_v.items())) if dem_v else NO_SWEEP
    return dem_claim("rise_velocity_grows_with_phi",
                     f"DEM: the weighted least-squares slope of the seeds' mean rise velocity against φ exceeds {fmt(k)} "
                     f"of its standard errors (below −{fmt(k)}: contradicted; between: not resolved); model: u_s "
                     "strictly increasing over the variant's φ (both forms of C)", dem, model, verdict)


def _runs(validation, geometry, field=DEM_FIELD, expansion="corrected"):
    v = validation
    return v[(v["geometry"] == geometry) & (v["field"] == field) & (v["expansion"] == expansion)]


def claim_dem_fit(means, validation, chi2_max, reference_phi):
    dem, model, verdicts = [], [], {}
    for g in _sweeps(means):
        m = _variant(means, g)
        phi = m["phi"].to_numpy(float)
        u, se = _rows(m, "rise_velocity_cm_s")
        D = int(m["D"].iloc[0])
        if D == 3:
            us, use = _rows(m, "u_s_model")
            diff, diff_se = _rows(m, "u_diff")
            chi2 = float(np.mean((diff / diff_se) ** 2))
            dem.append(f"{g}: u = " + ", ".join(_pm(x, e) for x, e in zip(u, se)) + f" cm/s at {_phis(phi)}")
            model.append(f"{g} (printed C = corrected in D = 3): u_s = " + ", ".join(_pm(x, e) for x, e in zip(us, use))
                         + f" cm/s; χ²/n = {fmt(chi2, 3)} (paired differences); u_s/u = {fmt((us / u).min(), 3)} to "
                         f"{fmt((us / u).max(), 3)}")
            verdicts[g] = SUPPORTED if chi2 <= chi2_max else CONTRADICTED
            continue
        if not np.isclose(phi, reference_phi).any():
            continue
        r_dem, e_dem = shape(u, se, phi, reference_phi)
        dem.append(f"{g}: u(φ)/u(φ = {fmt(reference_phi)}) = " + ", ".join(_pm(x, e) for x, e in zip(r_dem, e_dem))
                   + f" at {_phis(phi)} (errors without the shared one of the reference)")
        for form in EXPANSION_FORMS:
            runs = _runs(validation, g, expansion=form).rename(columns={"rise_velocity_cm_s": "u", "u_s_model": "m"})
            chi2, _ = shape_chi2(runs, reference_phi)
            us = _variant(means, g, expansion=form)["u_s_model"].to_numpy(float)
            r_mod = us / us[np.isclose(phi, reference_phi)][0]
            model.append(f"{g}, {form} C: u_s(φ)/u_s({fmt(reference_phi)}) = " + ", ".join(fmt(x, 3) for x in r_mod)
                         + f"; χ²/n = {fmt(chi2, 3)} (full covariance); magnitude u_s/u = {fmt((us / u).min(), 3)} to "
                         f"{fmt((us / u).max(), 3)} in CGS numbers")
            verdicts[f"{g} {form} C"] = SUPPORTED if chi2 <= chi2_max else CONTRADICTED
    return dem_claim("duran_fit",
                     f"a test against the simulation, not against Duran et al.'s data, and at φ ≤ 4 (D = 2), ≤ 2 (D = 3): "
                     f"below the claim's φ > 4, which the DEM beds do not reach. D = 3: χ²/n of the paired differences "
                     f"u − u_s (errors from the seeds) ≤ {fmt(chi2_max)} (magnitudes); D = 2: χ²/n of the shape "
                     f"u(φ)/u(φ = {fmt(reference_phi)}) against the model's ≤ {fmt(chi2_max)}, with the full covariance of "
                     "the ratios (2D u_s has units 1/(s cm): its magnitude depends on the unit system)",
                     dem, model, _joined(verdicts))


def claim_dem_threshold(means, k):
    dem, model, verdicts = [], [], {}
    for g in _sweeps(means):
        m = _variant(means, g)
        phi = m["phi"].to_numpy(float)
        (h, se), d = _rows(m, "rise_height_cm"), m["detection_cm"].to_numpy(float)
        rises, stays = h - k * se > d, h + k * se < d
        state = np.where(rises, "rises", np.where(stays, "stays", "unresolved"))
        first = int(np.argmax(rises)) if rises.any() else None
        below = np.flatnonzero(stays[:first]) if first is not None else np.array([], dtype=int)
        dem.append(f"{g}: climb / d = " + "; ".join(f"φ = {fmt(p, 3)}: {_pm(x / dd, e / dd)} ({st})"
                                                    for p, x, e, dd, st in zip(phi, h, se, d, state)))
        if first is not None and len(below):
            unresolved = phi[first + 1:][~rises[first + 1:]]
            dem_text = (f"DEM threshold in ({fmt(phi[below[-1]], 3)}, {fmt(phi[first], 3)}]"
                        + (f" (above it, {_phis(unresolved)} not significantly past d)" if len(unresolved) else ""))
        else:
            dem_text = "DEM shows no threshold (" + ("no φ climbs significantly past d" if first is None else
                                                     "no φ below the first that climbs stays significantly below d") + ")"
        if int(m["D"].iloc[0]) == 2:
            model.append(f"{g}: not compared: in D = 2 the model's z(t) of Eq. (z) is not a length (u_s has units "
                         "1/(s cm)), so whether it passes one grain diameter depends on the unit system")
            verdicts[g] = f"{dem_text}; model not comparable in D = 2"
            continue
        mf = _variant(means, g)
        z, app = mf["z_obs_model"].to_numpy(float), mf["phi_app_model"].to_numpy(float)
        predicted = np.where(z >= d, "rises", "stays")
        model.append(f"{g} (printed C = corrected in D = 3): z(t_obs)/d = " + ", ".join(fmt(x, 3) for x in z / d)
                     + f" at {_phis(phi)}; apparent threshold φ_app = {fmt(np.nanmin(app), 3)}–{fmt(np.nanmax(app), 3)} "
                     "(its seed means at the scenes of each φ)")
        resolved = state != "unresolved"
        same, other = phi[resolved & (state == predicted)], phi[resolved & (state != predicted)]
        verdicts[g] = (f"{dem_text}; the model predicts who climbs d " + (
            "at no φ the DEM resolves" if not resolved.any() else
            (f"correctly at {_phis(same)}" if len(same) else "correctly nowhere")
            + (f", wrongly at {_phis(other)}" if len(other) else "")))
    return dem_claim("threshold_is_observational",
                     f"DEM: a φ rises within its run if its mean climb exceeds one grain diameter d by {fmt(k)} SE, stays "
                     f"if it falls short by {fmt(k)} SE, else is unresolved; it shows a threshold if a φ stays below the "
                     "smallest φ that rises. Model (D = 3): the observation_threshold argument at each run's scene, "
                     "measured time and d: φ rises if z(t_obs) ≥ d; compared with the DEM at every φ the DEM resolves",
                     dem, model, _joined(verdicts))


def dem_magnitude_lines(means, paper_T0):
    """By how much the model misses the DEM's rise velocity, and what moves that number."""
    lines = []
    for g in dict.fromkeys(means["geometry"]):
        for form in EXPANSION_FORMS:
            m = _variant(means, g, expansion=form)
            D = int(m["D"].iloc[0])
            if D == 3 and form == "printed":
                continue
            ratio = (m["u_s_model"] / m["rise_velocity_cm_s"]).to_numpy(float)
            pos = ratio[ratio > 0]
            decades = f"{fmt(np.log10(pos).min(), 2)} to {fmt(np.log10(pos).max(), 2)} decades" if len(pos) else "n/a"
            lines.append(f"{g} (D = {D}), {form} C: u_s / u_DEM = {fmt(ratio.min(), 3)} to {fmt(ratio.max(), 3)} "
                         f"over {_phis(m['phi'])} ({decades})" + (" in CGS numbers" if D == 2 else ""))
    e2 = means[(means["D"] == 2) & (means["field"] == DEM_FIELD)]
    if len(e2):
        pr = e2[e2["expansion"] == "printed"].set_index(["geometry", "phi"])["u_s_model"]
        co = e2[e2["expansion"] == "corrected"].set_index(["geometry", "phi"])["u_s_model"]
        f = (pr / co).to_numpy(float)
        lines.append(f"C(ν): the printed 2D C makes u_s {fmt(f.min(), 3)} to {fmt(f.max(), 3)} times the corrected "
                     "(it is 8 f(ν) times too large)")
    lin = means[(means["field"] == "linearised") & (means["expansion"] == "corrected")].set_index(["geometry", "phi"])
    ex = means[(means["field"] == DEM_FIELD) & (means["expansion"] == "corrected")].set_index(["geometry", "phi"])
    f = (lin["u_s_model"] / ex["u_s_model"]).to_numpy(float)
    lines.append(f"the linearisation: linearised / exact u_s = {fmt(f.min(), 3)} to {fmt(f.max(), 3)}")
    T = means.loc[means["field"] == DEM_FIELD, "T_far_erg"].to_numpy(float)
    lines.append(f"T0: u_s ∝ T0^(−1/2) and αΔT does not depend on T0; at the paper's T0 = {fmt(paper_T0)} erg "
                 f"instead of the measured T_far = {fmt(T.min(), 3)} to {fmt(T.max(), 3)} erg every u_s above would be "
                 f"{fmt(np.sqrt(paper_T0 / T.max()), 3)} to {fmt(np.sqrt(paper_T0 / T.min()), 3)} times smaller")
    lines.append("the 2D drag: in D = 2 u_s has units 1/(s length), so the 2D ratios above change by 10⁴ between cm "
                 "and m; only the 2D shape is a unit-free test")
    return lines


def build_dem(validation, block, paper_T0):
    """The section's rows and the lines on magnitudes, from the validation table and dem_validation's block."""
    means = summary(validation)
    k = float(block["se_criterion"])
    rows = [claim_dem_shell_hotter(means, k), claim_dem_less_dense(means, k), claim_dem_rise_grows(means, k),
            claim_dem_fit(means, validation, float(block["fit_chi2_max"]), float(block["shape_reference_phi"])),
            claim_dem_threshold(means, k)]
    return rows, dem_magnitude_lines(means, paper_T0)


def render_dem(rows, magnitude, quotes, validation):
    runs = validation.drop_duplicates("run")
    out = ["", "## Against the DEM", "",
           "A test against a simulation, not against Duran et al.'s or Cooke et al.'s data: the LAMMPS runs of "
           f"data/dem/ ({len(runs)} runs of {runs['geometry'].nunique()} variants; README, \"The DEM stage\"), each "
           "confronted with the model at its own measured scene (T0 = T_far, ν = ν_far, N = its grains, r0 = 2 r_I; "
           "figures/dem_validation). DEM numbers: the seeds' mean ± its standard error (SE); the model's: at each "
           "seed's scene, averaged alike. The DEM's numbers belong to its soft contact (README, \"The DEM stage\", "
           "convergence); the variants at 10× stiffness are listed beside the others.", "",
           "| # | Claim (the paper's words) | Criterion | DEM | Model | Verdict |", "|---|---|---|---|---|---|"]
    for i, c in enumerate(rows, 1):
        q = quotes[c["id"]]
        words = f"“{q['quote']}” ({q['section']})"
        out.append(f"| {i} | {cell([words])} | {cell([c['criterion']])} | {cell(c['dem'])} | {cell(c['model'])} | "
                   f"**{c['verdict']}** |")
    out += ["", "How far the model is off, and what moves the number:", ""] + [f"- {l}" for l in magnitude]
    return out


# ---------------------------------------------------------------- the document
def render(claims, flags, quotes, meta, dem_section=()):
    """The Markdown document; dem_section: the lines of render_dem, placed before the inputs."""
    out = ["# Claims of Trujillo & Herrmann (2003) against this replication", "",
           "Generated by the rule `tabulate_claims` (workflow/rules/evidence.smk) from this run's figure CSVs "
           "and the library; no number below is typed in. Thresholds of the criteria: config/config.yaml, "
           "`evidence.claims`. Verdicts: supported, contradicted, or not testable here (with the reason).", "",
           f"Quotes: {meta['quotes']}", "",
           f"Experimental points: {meta['points']}", "",
           "Variants: C(ν) printed (Appendix B as printed) or corrected (from the equation of state); "
           "temperature field linearised (Eq. (eqw), the paper's) or exact (U = T^{3/2}).", "",
           "| # | Claim (the paper's words) | Criterion | Computed, printed C(ν) | Computed, corrected C(ν) | Verdict | Figure |",
           "|---|---|---|---|---|---|---|"]
    for i, c in enumerate(claims, 1):
        q = quotes[c["id"]]
        words = f"“{q['quote']}” ({q['section']})"
        out.append(f"| {i} | {cell([words])} | {cell([c['criterion']])} | {cell(c['printed'])} | "
                   f"{cell(c['corrected'])} | **{c['verdict']}** | {c['figure']} |")
    out += ["", "## Physically impossible or questionable results", "",
            "| Flag | Variant | Numbers | Status |", "|---|---|---|---|"]
    for f in flags:
        out.append(f"| {cell([f['flag']])} | {f['variant']} | {cell(f['numbers'])} | **{f['status']}** |")
    out += ["", "Not a number but a caveat on every 2D velocity and height above: in D = 2 the printed "
            "t0 = Ω_D ρ / (6π D μ r_F^{1−D}) has CGS units s cm⁻², not s (src/brazilnut/motion.py); "
            "the numbers are the paper's formulas evaluated in CGS, as the paper does.", "",
            "## How much the paper's unmotivated choices r0 = 2 r_I and N = 5000 matter (figures/sensitivity)", ""]
    out += [f"- {l}" for l in meta["sensitivity"]]
    out += list(dem_section)
    out += ["", "## Inputs", ""] + [f"- `{p}`" for p in meta["inputs"]]
    return "\n".join(out) + "\n"


def build(inputs, block, quotes_doc, quotes_state, duran, cooke):
    """All rows and flags from the run's tables (inputs: name -> DataFrame) and the config block."""
    fig2, fig4, fig5 = inputs["fig2_tau"], inputs["fig4_height"], inputs["fig5_settling"]
    obs, sens, err = inputs["observation_threshold"], inputs["sensitivity"], inputs["model_error"]
    fig4_scenes = fig4.drop_duplicates(subset=list(SCENE_KEYS))
    paper_scenes = {"Fig. 3/4 scene": fig4_scenes, "Fig. 5 scene": fig5.drop_duplicates(subset=list(SCENE_KEYS))}
    thr = block["threshold"]
    claims = [
        claim_tau_above_one(fig2),
        claim_tau_near_unity(fig2, block["near_unity"]),
        claim_tau_grows(fig2),
        claim_equipartition(fig2, block["elastic_limit_e"], block["elastic_limit_tolerance"]),
        claim_dilute_limit(block["dilute_nu"], block["dilute_tolerance"]),
        claim_linearisation(err, paper_scenes, block["linearisation_tolerance"]),
        claim_rise_velocity_grows(fig5, fig4, block["phi_peak_search_max"]),
        claim_cooke(fig4, cooke, block["order_of_magnitude_decades"]),
        claim_duran_fit(fig5, duran, block["fit_chi2_max"], block["fit_rel_rms_max"]),
        claim_phi_2_one_minute(fig4, block["close_to_zero_grain_diameters"]),
        claim_no_threshold(fig5),
        claim_threshold_observational(obs, thr["phi_c"], thr["observation_s"], block["threshold_tolerance"]),
    ]
    flags = (flag_alpha_dT({**paper_scenes, "sensitivity": sens.drop_duplicates(subset=list(SCENE_KEYS))},
                           block["alpha_dT_small"])
             + flag_grain_sized_intruder(fig2, fig5) + flag_geometry(sens, paper_scenes))
    quotes = {f["id"]: f for f in quotes_doc["facts"]}
    return claims, flags, quotes


def main(snakemake):
    import sys

    from common import experimental_data as ed
    from common.tables import read_csv

    sys.stderr = open(snakemake.log[0], "w")
    inp = snakemake.input
    tables = {name: read_csv(getattr(inp, name)) for name in
              ("fig2_tau", "fig4_height", "fig5_settling", "observation_threshold", "sensitivity", "model_error")}
    quotes_doc = ed.load_facts(inp.claims_quotes)
    for facts in (inp.duran_facts, inp.cooke_facts):
        ed.load_facts(facts)
    duran, cooke = ed.load_points(inp.duran), ed.load_points(inp.cooke)
    block = snakemake.params.block
    claims, flags, quotes = build(tables, block, quotes_doc, None, duran, cooke)
    dem_section = []
    if "dem_validation" in inp.keys():
        validation = read_csv(inp.dem_validation)
        rows, magnitude = build_dem(validation, block["dem_validation"], float(tables["fig4_height"]["T0"].iloc[0]))
        dem_section = render_dem(rows, magnitude, quotes, validation)
    dem_section += weight_section(read_csv(inp.weight), tables["observation_threshold"], block, quotes, fmt, cell)
    meta = {
        "quotes": ("every quote is checked verbatim against the paper's LaTeX source by "
                   "`tests/evidence/test_data_loader.py::test_shipped_facts_are_quoted_verbatim_from_the_paper` "
                   "(skipped where that source is not at hand; set BRAZILNUT_PAPER_TEX)"),
        "points": (f"{len(duran)} rows in `{inp.duran}`, {len(cooke)} rows in `{inp.cooke}`"
                   + ("" if len(duran) or len(cooke) else " (none available; data/README.md)")),
        "sensitivity": sensitivity_summary(tables["sensitivity"], block["sensitivity_phi"]),
        # the library's sources are inputs too, at a machine-dependent absolute path: named once
        "inputs": ["the brazilnut library (src/brazilnut/*.py)"] + [str(p) for p in inp if p and not Path(p).is_absolute()],
    }
    Path(snakemake.output[0]).write_text(render(claims, flags, quotes, meta, dem_section), encoding="utf-8")


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
