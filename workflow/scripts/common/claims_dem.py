"""The claims table's section "Against the DEM": the paper's claims confronted with the LAMMPS
beds of data/dem/, each run against the model at its own measured scene
(figures/dem_validation.csv, built by common/dem_validation.py).

section() gives the section's Markdown lines for workflow/scripts/tabulate_claims.py; build()
and the claim_dem_* functions take the validation table (tests/dem/test_validation.py
perturbs it to show that each verdict can change).
"""

import numpy as np

from brazilnut import EXPANSION_FORMS
from common.claims_paper import CONTRADICTED, SUPPORTED, UNTESTABLE
from common.markdown import cell, fmt, phi_list, pm, quoted, table_header, table_row
from common.dem_validation import shape, shape_chi2, summary


# Means over a variant's seeds, errors from the seeds' spread; every criterion allows k
# combined standard errors (k = dem_validation.se_criterion). The verdicts use the exact
# field; the linearised field's numbers are shown beside them.
UNRESOLVED = "not resolved by the DEM's errors"
NO_SWEEP = f"{UNTESTABLE}: no variant was measured at more than one φ"
DEM_FIELD = "exact"


def dem_claim(id, criterion, dem, model, verdict):
    """A row of the section: the DEM's numbers, the model's, the verdict."""
    return {"id": id, "criterion": criterion, "dem": dem, "model": model, "verdict": verdict}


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
    return f"partly: {what} in " + "; ".join(f"{g} at {phi_list(phis)}" for g, phis in held) + "; not elsewhere"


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
        dem.append(f"{g}: " + "; ".join(f"φ = {fmt(p, 3)}: {pm(x, e)}" for p, x, e in zip(phi, d, se)))
        line = (f"{g}: exact " + ", ".join(fmt(x, 4) for x in mod) + "; linearised " + ", ".join(fmt(x, 4) for x in lin)
                + "; DEM − model (paired) " + ", ".join(pm(x, e) for x, e in zip(diff, diff_se)))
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
        dem.append(f"{g}: " + "; ".join(f"φ = {fmt(p, 3)}: {pm(x, e)}" for p, x, e in zip(phi, d, se)))
        big = phi > 1
        if (~big).any() and big.any():  # the excess over the no-contrast shell of a bed grain
            excess, excess_se = d[big] - d[~big][0], np.hypot(se[big], se[~big][0])
            control.append((g, phi[big][excess > k * excess_se], int(big.sum())))
            dem.append(f"{g}: deficit − deficit(φ = 1) = " + ", ".join(pm(x, e) for x, e in zip(excess, excess_se)))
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
        dem.append(f"{g}: rise velocity " + "; ".join(f"φ = {fmt(p, 3)}: {pm(x, e)}" for p, x, e in zip(phi, u, se))
                   + f" cm/s; weighted slope du/dφ = {pm(slope, slope_se)} cm/s")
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
            dem.append(f"{g}: u = " + ", ".join(pm(x, e) for x, e in zip(u, se)) + f" cm/s at {phi_list(phi)}")
            model.append(f"{g} (printed C = corrected in D = 3): u_s = " + ", ".join(pm(x, e) for x, e in zip(us, use))
                         + f" cm/s; χ²/n = {fmt(chi2, 3)} (paired differences); u_s/u = {fmt((us / u).min(), 3)} to "
                         f"{fmt((us / u).max(), 3)}")
            verdicts[g] = SUPPORTED if chi2 <= chi2_max else CONTRADICTED
            continue
        if not np.isclose(phi, reference_phi).any():
            continue
        r_dem, e_dem = shape(u, se, phi, reference_phi)
        dem.append(f"{g}: u(φ)/u(φ = {fmt(reference_phi)}) = " + ", ".join(pm(x, e) for x, e in zip(r_dem, e_dem))
                   + f" at {phi_list(phi)} (errors without the shared one of the reference)")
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
        dem.append(f"{g}: climb / d = " + "; ".join(f"φ = {fmt(p, 3)}: {pm(x / dd, e / dd)} ({st})"
                                                    for p, x, e, dd, st in zip(phi, h, se, d, state)))
        if first is not None and len(below):
            unresolved = phi[first + 1:][~rises[first + 1:]]
            dem_text = (f"DEM threshold in ({fmt(phi[below[-1]], 3)}, {fmt(phi[first], 3)}]"
                        + (f" (above it, {phi_list(unresolved)} not significantly past d)" if len(unresolved) else ""))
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
                     + f" at {phi_list(phi)}; apparent threshold φ_app = {fmt(np.nanmin(app), 3)}–{fmt(np.nanmax(app), 3)} "
                     "(its seed means at the scenes of each φ)")
        resolved = state != "unresolved"
        same, other = phi[resolved & (state == predicted)], phi[resolved & (state != predicted)]
        verdicts[g] = (f"{dem_text}; the model predicts who climbs d " + (
            "at no φ the DEM resolves" if not resolved.any() else
            (f"correctly at {phi_list(same)}" if len(same) else "correctly nowhere")
            + (f", wrongly at {phi_list(other)}" if len(other) else "")))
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
                         f"over {phi_list(m['phi'])} ({decades})" + (" in CGS numbers" if D == 2 else ""))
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


# ---------------------------------------------------------------- the section
def build(validation, block, paper_T0):
    """The section's rows and the lines on magnitudes, from the validation table and dem_validation's block."""
    means = summary(validation)
    k = float(block["se_criterion"])
    rows = [claim_dem_shell_hotter(means, k), claim_dem_less_dense(means, k), claim_dem_rise_grows(means, k),
            claim_dem_fit(means, validation, float(block["fit_chi2_max"]), float(block["shape_reference_phi"])),
            claim_dem_threshold(means, k)]
    return rows, dem_magnitude_lines(means, paper_T0)


def render(rows, magnitude, quotes, validation):
    """The section's Markdown lines: its heading, what it compares, the table, the magnitudes."""
    runs = validation.drop_duplicates("run")
    out = ["", "## Against the DEM", "",
           "A test against a simulation, not against Duran et al.'s or Cooke et al.'s data: the LAMMPS runs of "
           f"data/dem/ ({len(runs)} runs of {runs['geometry'].nunique()} variants; docs/dem.md), each "
           "confronted with the model at its own measured scene (T0 = T_far, ν = ν_far, N = its grains, r0 = 2 r_I; "
           "figures/dem_validation). DEM numbers: the seeds' mean ± its standard error (SE); the model's: at each "
           "seed's scene, averaged alike. The DEM's numbers belong to its soft contact (docs/dem.md, "
           "convergence); the variants at 10× stiffness are listed beside the others.", ""]
    out += table_header("#", "Claim (the paper's words)", "Criterion", "DEM", "Model", "Verdict")
    for i, c in enumerate(rows, 1):
        out.append(table_row(i, cell([quoted(quotes[c["id"]])]), cell([c["criterion"]]), cell(c["dem"]), cell(c["model"]),
                       f"**{c['verdict']}**"))
    return out + ["", "How far the model is off, and what moves the number:", ""] + [f"- {l}" for l in magnitude]


def section(tables, block, quotes):
    """The section "Against the DEM" of figures/claims.md, as Markdown lines: from the table
    dem_validation, the config block dem_validation: (in block) and the paper's T0 (Fig. 3/4)."""
    validation = tables["dem_validation"]
    rows, magnitude = build(validation, block["dem_validation"], float(tables["fig4_height"]["T0"].iloc[0]))
    return render(rows, magnitude, quotes, validation)
