"""The claims table's section "With the intruder's weight" (figures/claims.md; docs/weight.md).

The paper's claims about the intruder's motion once (Eqmov) carries the intruder's weight and
the Archimedes force of the granular fluid (library keyword weight="included"; docs/errata.md,
(Eqmov)): u_s = (alpha Delta T - (1 - nu)) g tau_r, sinking below phi_w. Every number
comes from figures/weight.csv (u_s curves with their phi_w, each row with its full scene), from
figures/observation_threshold.csv (Duran et al.'s scene, the detection heights) or from the
library at the scenes of those rows; the criteria's thresholds come from evidence.claims.

:func:`section` returns the section's Markdown lines; the claims table's script places them.
The claim functions take the number formatting (``fmt``) as an argument; the section uses
common/markdown.py's, as every section does.
"""

import numpy as np
from scipy.optimize import brentq

from brazilnut import SCENE_KEYS, Scene, settling_velocity
from brazilnut.motion import density_contrast
from brazilnut.threshold import apparent_threshold

from ..markdown import cell, fmt, phi_list, table_header
from . import glance
from .dem_drag import claim_measured_drag
from .verdicts import CONTRADICTED, DEPENDS, SUPPORTED, combine

HEADING = "## With the intruder's weight"
SHORT = {  # each row's claim in a few words
    "large_intruder_rises": "with the weight: a large intruder rises",
    "rise_velocity_grows_with_phi": "with the weight: the rise velocity grows with φ",
    "threshold_is_observational": "with the weight: φ_c = 3.3 is an artefact of a one-hour observation",
    "model_has_no_threshold": "with the weight: the model has no threshold",
}
DEFICIT_SHORT = "with the weight and a measured or ladder deficit: a large intruder rises"


def _scene(row, phi):
    """The scene of a CSV row with phi replaced (a number or an array)."""
    return Scene(D=int(row["D"]), **{k: float(row[k]) for k in SCENE_KEYS[1:] if k != "phi"}, phi=phi)


def _curves(table):
    """(scene_name, expansion, field, curve sorted by phi) of the weight-included u_s curves."""
    part = table[(table["curve"] == "settling") & (table["weight"] == "included")]
    for (name, form, field), curve in part.groupby(["scene_name", "expansion", "field"], sort=False):
        yield name, form, field, curve.sort_values("phi")


def _variant(name, curve, field, several_fields):
    return f"{name} (D = {int(curve['D'].iloc[0])})" + (f", {field}" if several_fields else "")


def _rising_range(curve, field, form, phi_wide, num=2000):
    """(first, last) phi of 1 <= phi <= phi_wide between which the library's u_s with the weight
    is > 0 (each end a root of u_s by brentq between scan points, or the end of the interval), or
    None; and the phi of the largest u_s on the scan."""
    phi = np.linspace(1.0, phi_wide, num)
    u = np.asarray(settling_velocity(_scene(curve.iloc[0], phi), field, form, "included"))
    up = np.flatnonzero(u > 0)
    if not len(up):
        return None, float(phi[np.argmax(u)])

    def u_s(p):
        return float(settling_velocity(_scene(curve.iloc[0], p), field, form, "included"))

    first, last = up[0], up[-1]
    lo = brentq(u_s, phi[first - 1], phi[first], xtol=1e-12) if first > 0 else phi[0]
    hi = brentq(u_s, phi[last], phi[last + 1], xtol=1e-12) if last < num - 1 else phi[-1]
    return (float(lo), float(hi)), float(phi[np.argmax(u)])


def _by_verdict(verdicts):
    """'v1: a, b; v2: c' from {variant: verdict}, variants grouped under their verdict."""
    groups = {}
    for variant, verdict in verdicts.items():
        groups.setdefault(verdict, []).append(variant)
    return "; ".join(f"{v}: {', '.join(names)}" for v, names in groups.items())


def verdict_word(verdicts):
    """The row's verdict word from {variant: verdict text} (each text starts with SUPPORTED or
    CONTRADICTED) and what qualifies it: the one verdict they share, else DEPENDS."""
    words = [SUPPORTED if v.startswith(SUPPORTED) else CONTRADICTED for v in verdicts.values()]
    word = combine(words)
    detail = _by_verdict(verdicts)
    if word != DEPENDS and len(set(verdicts.values())) == 1:
        detail = detail[len(word):].lstrip(" :")
    return word, detail


def claim_large_intruder_rises(table, phi_wide, fmt):
    cols, verdicts = {"printed": [], "corrected": []}, {}
    several = table["field"].nunique() > 1
    for name, form, field, curve in _curves(table):
        phi, u = curve["phi"].to_numpy(float), curve["u_s"].to_numpy(float)
        phi_w = curve["phi_w"].iloc[0]
        rising, _ = _rising_range(curve, field, form, phi_wide)
        where = (f"rises for φ ≥ φ_w = {fmt(phi_w)}" if np.isfinite(phi_w) else
                 "rises at every plotted φ" if (u > 0).all() else "sinks at every plotted φ")
        wide = (f"on 1 ≤ φ ≤ {fmt(phi_wide)} it rises for φ in [{fmt(rising[0])}, {fmt(rising[1])}]"
                + (f", sinks beyond" if rising[1] < phi_wide else "") if rising else
                f"sinks at every φ ≤ {fmt(phi_wide)}")
        impossible = phi[(u > 0) & (np.asarray(density_contrast(_scene(curve.iloc[0], phi), field, form)) >= 1)]
        cols[form].append(f"{_variant(name, curve, field, several)}: u_s = {fmt(u.min())} to {fmt(u.max())} cm/s on "
                          f"φ = {fmt(phi.min())}–{fmt(phi.max())}; {where}; {wide}"
                          + (f"; of the plotted rising φ, αΔT ≥ 1 (a negative effective density) on φ = "
                             f"{fmt(impossible.min())}–{fmt(impossible.max())}" if len(impossible) else ""))
        verdicts[f"{name} {form} C"] = (f"{SUPPORTED} for φ ≥ φ_w" if u[-1] > 0 and np.isfinite(phi_w) else
                                        SUPPORTED if u[-1] > 0 else f"{CONTRADICTED} (it sinks)")
    crit = ("with the weight, per scene (D) and form of C: supported if u_s > 0 at the largest plotted φ (a large "
            "intruder rises), contradicted if it sinks there; where u_s changes sign, at φ_w")
    return _result("large_intruder_rises", crit, cols, verdicts, _deciding(table, verdicts))


def claim_rise_velocity_grows(table, phi_wide, fmt):
    cols, verdicts = {"printed": [], "corrected": []}, {}
    several = table["field"].nunique() > 1
    for name, form, field, curve in _curves(table):
        phi, u = curve["phi"].to_numpy(float), curve["u_s"].to_numpy(float)
        up = u > 0
        _, peak = _rising_range(curve, field, form, phi_wide)
        label = _variant(name, curve, field, several)
        if not up.any():
            faster = bool(np.all(np.diff(u) < 0))
            cols[form].append(f"{label}: sinks at every plotted φ, at {fmt(-u[0])} (φ = {fmt(phi[0])}) to "
                              f"{fmt(-u[-1])} cm/s (φ = {fmt(phi[-1])})" + ("; the sinking speed grows with φ" if faster else ""))
            verdicts[f"{name} {form} C"] = f"{CONTRADICTED} (it sinks" + (", faster with φ)" if faster else ")")
            continue
        rising_phi, rising_u = phi[up], u[up]
        k = int(np.argmax(rising_u))
        increasing_to_peak = bool(np.all(np.diff(rising_u[: k + 1]) > 0))
        cols[form].append(f"{label}: rises on φ = {fmt(rising_phi.min())}–{fmt(rising_phi.max())}, u_s up to "
                          f"{fmt(rising_u[k])} cm/s at φ = {fmt(rising_phi[k])}; peak of u_s on 1 ≤ φ ≤ {fmt(phi_wide)} "
                          f"at φ = {fmt(peak)}")
        if not increasing_to_peak:
            verdicts[f"{name} {form} C"] = CONTRADICTED
        elif k == len(rising_u) - 1:
            verdicts[f"{name} {form} C"] = f"{SUPPORTED} where it rises"
        else:
            verdicts[f"{name} {form} C"] = f"{SUPPORTED} where it rises, up to the peak; u_s falls beyond"
    crit = ("with the weight: supported if u_s strictly increases with φ on the plotted φ where the intruder rises "
            "(u_s > 0), up to its peak; contradicted where it rises at no plotted φ (the sinking speed −u_s is shown)")
    return _result("rise_velocity_grows_with_phi", crit, cols, verdicts, _deciding(table, verdicts))


def _result(id, crit, cols, verdicts, deciding):
    """A row: (claim id, criterion, lines per form of C, the verdicts grouped, (verdict word, what
    qualifies it), the deciding numbers)."""
    return id, crit, cols, _by_verdict(verdicts), verdict_word(verdicts), deciding


def _deciding(table, verdicts):
    """How many (scene, form of C) variants rise, and their phi_w."""
    w = sorted({float(c["phi_w"].iloc[0]) for _, _, _, c in _curves(table) if np.isfinite(c["phi_w"].iloc[0])})
    up = sum(v.startswith(SUPPORTED) for v in verdicts.values())
    return (f"{SUPPORTED} in {up} of {len(verdicts)} variants" + (f"; φ_w = {', '.join(fmt(x) for x in w)}" if w else ""))


def _duran_curves(table, obs):
    """The weight-included curves at the scene of observation_threshold (Duran et al.'s, Fig. 5)."""
    keys = [k for k in SCENE_KEYS if k != "phi"]
    duran = obs[keys].drop_duplicates().to_numpy(float)
    for name, form, field, curve in _curves(table):
        # rtol 1e-12: the same config numbers, each CSV written and read back at 17 digits
        same = np.isclose(duran, curve[keys].iloc[0].to_numpy(float), rtol=1e-12, atol=0).all(axis=1)
        if same.any() and field in set(obs["field"]):
            yield name, form, field, curve


def claim_threshold(table, obs, phi_c, t_c, tol, fmt):
    cols, verdicts, deciding = {"printed": [], "corrected": []}, {}, []
    heights = obs[["detection", "detection_cm"]].drop_duplicates().itertuples(index=False)
    heights = list(heights)
    phi_max = float(obs["phi_search_max"].iloc[0])
    at = obs[np.isclose(obs["observation_s"], t_c, rtol=1e-12)]
    for name, form, field, curve in _duran_curves(table, obs):
        phi_w = float(curve["phi_w"].iloc[0])
        without = at[(at["expansion"] == form) & (at["field"] == field)]
        lines = [f"{name}, {field}: without the weight φ_app({fmt(t_c)} s) = "
                 + ", ".join(fmt(x) for x in without["phi_apparent"]) + " (observation_threshold)"]
        if not np.isfinite(phi_w):
            lines.append(f"with the weight no φ ≤ {fmt(curve['phi'].max())} rises (no φ_w)")
            cols[form] += lines
            verdicts[f"{form} C"] = f"{CONTRADICTED}: nothing rises, so there is no threshold to explain"
            continue
        apps = [float(apparent_threshold(_scene(curve.iloc[0], 1.0), t_c, h.detection_cm, field, form,
                                         phi_max=phi_max, weight="included").phi) for h in heights]
        moved = [app / phi_w - 1 for app in apps]
        lines.append(f"with the weight φ_w = {fmt(phi_w)}: φ_w/φ_c − 1 = {fmt(phi_w / phi_c - 1)}; φ_app({fmt(t_c)} s) = "
                     + ", ".join(f"{fmt(a)} ({h.detection})" for a, h in zip(apps, heights))
                     + f", φ_app/φ_w − 1 = {fmt(min(moved))} to {fmt(max(moved))}")
        cols[form] += lines
        deciding.append(f"{form} C: φ_w = {fmt(phi_w)}, the hour moves it ≤ {fmt(100 * max(map(abs, moved)), 2)} %")
        at_c = abs(phi_w / phi_c - 1) <= tol
        needed = any(abs(m) > tol for m in moved)
        explains = any(abs(a / phi_c - 1) <= tol for a in apps)
        own = (f"the threshold is the model's own, φ_w, {'within' if at_c else 'outside'} ±{fmt(100 * tol)} % of "
               f"φ_c")
        if needed and explains:
            verdicts[f"{form} C"] = f"{SUPPORTED}: {own}, and observing for {fmt(t_c)} s moves it to φ_c"
        else:
            verdicts[f"{form} C"] = (f"{CONTRADICTED}: {own}; the one-hour argument is "
                                     + ("needed but does not reach φ_c" if needed else
                                        f"not needed (observing for {fmt(t_c)} s moves it by ≤ "
                                        f"{fmt(100 * max(map(abs, moved)))} %)"))
    crit = (f"with the weight the model has a threshold of its own, φ_w, at Duran et al.'s scene (Fig. 5). Is φ_w "
            f"within ±{fmt(100 * tol)} % of φ_c = {fmt(phi_c)}? Is the one-hour argument still needed: does the "
            f"apparent threshold at t_obs = {fmt(t_c)} s, with the weight, differ from φ_w by more than "
            f"±{fmt(100 * tol)} % (observation_threshold's detection heights)? Supported only if it is needed and "
            f"brings the apparent threshold within ±{fmt(100 * tol)} % of φ_c")
    deciding = "; ".join(deciding) + f" (φ_c = {fmt(phi_c)})" if deciding else "no φ_w at Duran et al.'s scene"
    return _result("threshold_is_observational", crit, cols, verdicts, deciding)


def claim_no_threshold(table, fmt):
    cols, verdicts = {"printed": [], "corrected": []}, {}
    several = table["field"].nunique() > 1
    for name, form, field, curve in _curves(table):
        u, phi_w = curve["u_s"].to_numpy(float), curve["phi_w"].iloc[0]
        state = (f"u_s changes sign at φ_w = {fmt(phi_w)}" if np.isfinite(phi_w) else
                 "u_s > 0 at every plotted φ" if (u > 0).all() else "u_s < 0 at every plotted φ")
        cols[form].append(f"{_variant(name, curve, field, several)}: {state}")
        verdicts[f"{name} {form} C"] = (SUPPORTED if (u > 0).all() else
                                        f"{CONTRADICTED} (a threshold φ_w)" if np.isfinite(phi_w) else
                                        f"{CONTRADICTED} (nothing rises)")
    crit = "with the weight: supported if u_s > 0 at every plotted φ (every intruder rises: no threshold)"
    return _result("model_has_no_threshold", crit, cols, verdicts, _deciding(table, verdicts))


def _best_deficits(ladder_table, k):
    """Per point of figures/model_ladder.csv (ring boundary): the best level (the least within k SE
    on the shell ratio, else the one nearest the DEM), its deficit and the DEM's measured one."""
    from ..confront.ladder import POINT, point_verdicts

    ring = ladder_table[(ladder_table["boundary"] == "ring") & (ladder_table["status"] == "ok")]
    for _, v in point_verdicts(ladder_table, k).iterrows():
        zs = {c[2:]: abs(v[c]) for c in v.index if c.startswith("z_") and np.isfinite(v[c])}
        if not zs:
            continue
        best = v["least_shell"] or min(zs, key=zs.get)
        row = ring[(ring["level"] == best) & np.all([ring[c] == v[c] for c in POINT], axis=0)].iloc[0]
        yield v, best, float(row["deficit_model"]), float(row["deficit_dem"])


def _span(values, fmt):
    v = [x for x in values if np.isfinite(x)]
    return "—" if not v else fmt(v[0]) if len(v) == 1 else f"{fmt(min(v))} to {fmt(max(v))}"


def claim_deficit_sinks(weight, ladder_table, k, fmt):
    """u_s with the weight at the scenes of Figs. 5 and 3, alpha Delta T replaced by the best level's
    own density deficit and by the DEM's measured one, at the DEM's points of the same nu and e
    (of the same D where the DEM has it)."""
    from brazilnut.motion import relaxation_time

    scenes = weight[(weight["curve"] == "settling") & (weight["weight"] == "included")].drop_duplicates("scene_name")
    found = list(_best_deficits(ladder_table, k))
    lines, signs = [], {"level": [], "DEM": []}
    for _, s in scenes.iterrows():
        same = [f for f in found if f[0]["variant"] == "free" and np.isclose(f[0]["e"], s["e"], rtol=1e-12)
                and np.isclose(f[0]["nu_set"], s["nu"], rtol=1e-12)]
        if any(int(f[0]["D"]) == int(s["D"]) for f in same):
            same = [f for f in same if int(f[0]["D"]) == int(s["D"])]
        if not same:
            continue
        u = {"level": [], "DEM": []}
        for v, best, a_level, a_dem in same:
            tau = float(relaxation_time(_scene(s, float(v["phi"]))))
            for name, a in (("level", a_level), ("DEM", a_dem)):
                u[name].append((a - (1.0 - float(s["nu"]))) * float(s["g"]) * tau)
                if np.isfinite(a):
                    signs[name].append(u[name][-1] < 0)
        D_dem = int(same[0][0]["D"])
        lines.append(f"{s['scene_name']} (the DEM's {D_dem}D points, {phi_list(f[0]['phi'] for f in same)}; best levels "
                     f"{', '.join(sorted({f[1] for f in same}))}): deficit {_span([f[2] for f in same], fmt)}, DEM's "
                     f"{_span([f[3] for f in same], fmt)}, against 1 − ν = {fmt(1 - float(s['nu']))}; u_s = "
                     f"{_span(u['level'], fmt)} cm/s, with the DEM's {_span(u['DEM'], fmt)} cm/s")
    words = {name: (None if not s else CONTRADICTED if all(s) else SUPPORTED if not any(s)
                    else "depends on the variant") for name, s in signs.items()}
    have = {w for w in words.values() if w is not None}
    verdict = ("not testable here" if not have else have.pop() if len(have) == 1 else "depends on the variant")
    crit = ("with the weight, u_s = (a − (1 − ν)) g τ_r at the scenes of Figs. 5 and 3 (their ν, g, τ_r), a = the "
            f"best level's own deficit (the least level within {k:g} SE on the shell ratio, else the nearest; fixed-"
            "density levels: C⟨T1 − T2⟩shell/T0, corrected C) and a = the DEM's measured deficit, at the DEM's "
            "points of the same ν and e (of the same D where the DEM has it); does either change the verdict "
            "that a same-material intruder sinks? Contradicted: it sinks at every point (figures/model_ladder_points.md)")
    cols = {"printed": ["not used: the deficits replace αΔT"], "corrected": lines}
    deficits = [f[2] for f in found] + [f[3] for f in found]
    deciding = (f"deficits {_span(deficits, fmt)} against 1 − ν ≥ {fmt(1 - float(scenes['nu'].max()))}"
                if found else "no DEM point at these scenes' ν and e")
    detail = "it sinks at every point" if verdict == CONTRADICTED else ""
    return "large_intruder_rises", crit, cols, None, (verdict, detail), deciding, DEFICIT_SHORT


def section(tables, block, quotes):
    """The section's Markdown lines. tables["weight"]: figures/weight.csv; tables["observation_threshold"]:
    figures/observation_threshold.csv; block: evidence.claims with threshold {phi_c, observation_s};
    quotes: {claim id: fact}."""
    table, obs = tables["weight"], tables["observation_threshold"]
    thr, phi_wide, tol = block["threshold"], float(block["phi_peak_search_max"]), float(block["threshold_tolerance"])
    rows = [claim_large_intruder_rises(table, phi_wide, fmt), claim_rise_velocity_grows(table, phi_wide, fmt),
            claim_threshold(table, obs, float(thr["phi_c"]), float(thr["observation_s"]), tol, fmt),
            claim_no_threshold(table, fmt)]
    if "model_ladder" in tables:  # the ladder of models against the DEM (docs/model-ladder.md)
        rows.append(claim_deficit_sinks(table, tables["model_ladder"], float(block["dem_scene_se"]), fmt))
    drag = claim_measured_drag(tables, fmt)  # the drag measured in the DEM's scene (docs/dem-drag.md)
    if drag is not None:
        rows.append(drag)
    if "weight" not in tables:
        return []
    out = ["", HEADING, "",
           "The paper's claims on the intruder's motion again, with the intruder's weight −ρ V_I g and the "
           "Archimedes force +ν ρ V_I g of the granular fluid added to (Eqmov) (docs/errata.md, (Eqmov); "
           "docs/weight.md): u_s = (αΔT − (1 − ν)) g τ_r, negative (sinking) below φ_w, where αΔT = 1 − ν. "
           "Numbers: figures/weight.csv (the scenes of Figs. 3 and 5, the linearised field) and the library at "
           "its scenes.", "",
           *table_header("#", "Claim (the paper's words)", "Criterion", "Computed, printed C(ν)", "Computed, corrected C(ν)",
                         "Verdict", "Figure")]
    for i, (id, crit, cols, _, (word, detail), deciding, *rest) in enumerate(rows, 1):
        words = f"“{quotes[id]['quote']}” ({quotes[id]['section']})"
        claim, points, doc = (rest[0] if rest else SHORT[id]), (rest[1] if len(rest) > 1 else None), None
        if points:  # a row over many scenes: its cells hold the deciding scene, its points table every scene
            a = glance.anchor(HEADING, i)
            cols = {form: lines + [glance.points_link(a, "every scene")] for form, lines in cols.items()}
            doc = glance.points_document(f"With the intruder's weight, row {i}: {claim}",
                                         [f"Criterion: {crit}."], points)
        out.append(glance.row(HEADING, i, [cell([words]), cell([crit]), cell(cols["printed"]), cell(cols["corrected"]),
                                           glance.verdict_cell(word, detail), "weight"], claim,
                              word, deciding, points=doc))
    return out
