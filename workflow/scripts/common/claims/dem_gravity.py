"""The claims table's section "The intruder under gravity in the DEM": the paper's claims on the
intruder's rise, and the forces of (Eqmov), against the bed under gravity (data/dem/gravity/,
docs/dem-gravity.md), each model at each run's measured scene (figures/dem_gravity.csv and
figures/dem_gravity_sstar.csv, built by common/confront/gravity.py).

Every criterion is stated in standard errors (``k`` of them, the config's
dem_gravity.analysis.se_criterion); a DEM number is its point's seeds' mean ± its standard error
(SE). Judged: the points neither condensed nor floor-driven. A row over several points or series
takes their verdicts by verdicts.combine (its minimum decided share included). In 2D the paper's
u_s has no velocity's units (docs/errata.md, (drag)): there its signs, s* and the shape of u_s
against phi are judged, its magnitude only in 3D.

section() gives the section's Markdown lines for workflow/scripts/tabulate_claims.py; rows() takes
the two tables (tests/evidence/test_claims_gravity.py perturbs them to show that each verdict can
change).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..confront.gravity import sign_symbol
from ..confront.gravity_scene import DESCRIPTION, MODELS
from ..markdown import cell, fmt, phi_list, quoted, table_header
from . import glance
from .dem_scene import _weighted_slope  # weights 1/se^2, NaN below 3 points
from .verdicts import CONTRADICTED, NOT_RESOLVED, SUPPORTED, UNTESTABLE, combine, tally

HEADING = "## The intruder under gravity in the DEM"
HEIGHT_MODELS = ("archimedes", "nonequipartition", "enskog")  # the models with a steady height
DRIVES = ("bath", "vibrated")
FIG5_E = 0.85  # Fig. 5's restitution, the e of the sweep
# The seeds the sweep runs where a verdict is close, at the s nearest s* (config dem_gravity.close_seeds),
# by dimension: the 3D stage is one seed per point with block SE (its points have no `close` entry)
CLOSE_SEEDS = {2: 3, 3: 1}
WORD = {"rises": SUPPORTED, "sinks": CONTRADICTED, "not resolved": NOT_RESOLVED, "grows": SUPPORTED,
        "falls": CONTRADICTED, "fits": SUPPORTED, "misses": CONTRADICTED, "equal": SUPPORTED, "unequal": CONTRADICTED,
        "f_b": SUPPORTED, "not f_b": CONTRADICTED, "not testable": UNTESTABLE}


def _pm(x, se, digits=3):
    return f"{fmt(x, digits)} ± {fmt(se, 2)}" if np.isfinite(se) else fmt(x, digits)


def _label(r) -> str:
    return f"{int(r['D'])}D {r['drive']} e = {fmt(r['e'], 3)} φ = {fmt(r['phi'], 3)} s = {fmt(r['s'], 3)}"


def _judged(table: pd.DataFrame) -> pd.DataFrame:
    return table[table["judged"].astype(bool)] if len(table) else table


def _span(values, digits=3):
    v = np.asarray(list(values), float)
    v = v[np.isfinite(v)]
    return "—" if not len(v) else (fmt(v.min(), digits) if v.min() == v.max() else
                                   f"{fmt(v.min(), digits)} to {fmt(v.max(), digits)}")


def _tally(labelled, noun="points", named=4):
    """tally() naming the minority's labels only where they are few (at most `named` in every
    group): a row's cell stays short, its points table names every point."""
    by = {}
    for label, what in labelled:
        by.setdefault(what, []).append(label)
    groups = sorted(by.items(), key=lambda kv: -len(kv[1]))
    if any(len(labels) > named for _, labels in groups[1:]):
        return "; ".join(f"{what} at {len(labels)}" + (f" of {len(labelled)} {noun}" if i == 0 else "")
                         for i, (what, labels) in enumerate(groups)) + " (each named in the points table)"
    return tally(labelled, noun)


def _row(short, claim, criterion, dem, models, word, detail, numbers, points=None):
    return dict(short=short, claim=claim, criterion=criterion, dem=dem, models=models, word=word, detail=detail,
                numbers=numbers, points=points)


def _model_signs(r) -> str:
    return ", ".join(f"{m} {sign_symbol(r[f'sign_{m}'])}" for m in MODELS)


# ------------------------------------------------------------------ the rows
def rises(table, quote, drive, k):
    """A large same-material intruder rises (one drive): s = 1, phi > 1, e = 0.85."""
    pts = _judged(table)
    pts = pts[(pts["drive"] == drive) & np.isclose(pts["s"], 1.0) & (pts["phi"] > 1) & np.isclose(pts["e"], FIG5_E)]
    pts = pts.sort_values(["D", "phi"])
    per = []
    for _, r in pts.iterrows():
        what = {1: "rises", -1: "sinks", 0: "not resolved"}[int(r["sign_dem"])]
        per.append((_label(r), f"z_rel = {_pm(r['z_rel_d'], r['z_rel_err_d'])} d", _model_signs(r), what))
    word = combine(WORD[p[3]] for p in per) if per else UNTESTABLE
    detail = _tally([(p[0], p[3]) for p in per]) if per else f"no judged point at s = 1, φ > 1 in the {drive} drive yet"
    # each dimension apart (2D's unprefixed where it is the only one)
    dims = [(("" if pts["D"].nunique() == 1 else f"{int(D)}D "), part) for D, part in pts.groupby("D")]
    models = [f"{m}: " + "; ".join(prefix + (_span(part[f"z_rel_d_{m}"]) + " d" if m in HEIGHT_MODELS else
                                             "sign " + "".join(sign_symbol(x) for x in part[f"sign_{m}"]))
                                   for prefix, part in dims) for m in MODELS] if per else []
    over = "; ".join(prefix + phi_list(part["phi"]) for prefix, part in dims) if per else ""
    dem = "; ".join(f"{prefix}z_rel {_span(part['z_rel_d'], 3)} d at {len(part)} φ" for prefix, part in dims)
    numbers = (f"z_rel = {_span(pts['z_rel_d'], 2)} d over {over}" if per else detail)[:110]
    return _row(f"a large same-material intruder rises ({drive} drive)", quote,
                f"{drive} drive, e = {fmt(FIG5_E)}, s = 1 (the paper's intruder), each judged φ > 1: rises where "
                f"z_rel = ⟨z_I⟩ − ⟨z_F⟩ > {fmt(k)} SE, sinks where < −{fmt(k)} SE, else not resolved",
                [dem] if per else [detail], models, word, detail, numbers, per)


def rise_grows(table, quote, k):
    """The rise velocity grows with phi: the DEM's u_s against phi at s = 1 and at the light s, each drive."""
    pts = _judged(table)
    pts = pts[np.isfinite(pts["u_s"].to_numpy(float)) & np.isclose(pts["e"], FIG5_E)] if len(pts) else pts
    series, dem, per, shapes = [], [], [], {}
    # one series per dimension, drive and s (a 3D point never joins a 2D series); 2D's unprefixed
    keys = [(D, drive, light) for D in sorted({int(x) for x in pts["D"]}) for drive in DRIVES for light in (False, True)]
    for D, drive, light in keys:
        part = pts[(pts["D"] == D) & (pts["drive"] == drive) & ((pts["s"] < 1) if light else np.isclose(pts["s"], 1.0))]
        part = part.sort_values("phi")
        name = ("" if D == 2 else f"{D}D ") + f"{drive}, {'the light s' if light else 's = 1'}"
        slope, se = _weighted_slope(part["phi"], part["u_s"], part["u_s_err"])
        if not math.isfinite(slope):
            if len(part):
                dem.append(f"{name}: {len(part)} φ, fewer than 3")
            continue
        what = "grows" if slope > k * se else "falls" if slope < -k * se else "not resolved"
        series.append((name, what))
        dem.append(f"{name}: du_s/dφ = {_pm(slope, se)} cm/s over {phi_list(part['phi'])}")
        for m in MODELS:
            if m == "paper" and D == 2:
                continue
            us = part[f"u_s_{m}"].to_numpy(float)
            if np.all(np.isfinite(us)):
                shapes.setdefault(m, []).append((name, bool(np.all(np.diff(us) > 0))))
        per += [(f"{name} φ = {fmt(r['phi'], 3)} s = {fmt(r['s'], 3)}", f"u_s = {_pm(r['u_s'], r['u_s_err'])} cm/s",
                 ", ".join(f"{m} {fmt(r[f'u_s_{m}'], 3)}" for m in MODELS), what) for _, r in part.iterrows()]
    # one line per model: the series over which its u_s increases with phi
    models = [f"{m}: u_s increasing in {sum(up for _, up in got)} of {len(got)} series"
              + (f" ({', '.join(n for n, up in got if up)})" if any(up for _, up in got) else "")
              for m, got in shapes.items()]
    word = combine(WORD[w] for _, w in series) if series else UNTESTABLE
    detail = tally(series, "series") if series else "no drive has u_s at 3 φ yet (the releases, the sweep's stage 3, are not yet run)"
    return _row("the rise velocity grows with φ (DEM releases)", quote,
                f"per drive and series (s = 1; the light s), e = {fmt(FIG5_E)}: the weighted least-squares slope of the "
                f"DEM's u_s against φ above {fmt(k)} SE (grows), below −{fmt(k)} SE (falls), else not resolved; at least "
                "3 φ", dem or [detail], models, word, detail, (detail if not series else
                                                              "du_s/dφ: " + "; ".join(f"{n} {w}" for n, w in series))[:110],
                per or None)


def u_s_fits(table, quote, k, reference_phi=4.0):
    """u_s fits the measured values (each model): in 3D the magnitudes; in 2D, where the paper's u_s
    is not a velocity (docs/errata.md, (drag)), every model's shape u_s(phi)/u_s(phi_ref) against the
    DEM's (the magnitudes of the models with the measured friction are shown, not judged). A model
    whose u_s at phi_ref is 0 (its intruder stops inside the window) has no shape there: it misses
    where the DEM's u_s at phi_ref is beyond k SE of 0, and is not judged on that series otherwise.
    The row's cell has one line per model (its series' count and its largest miss); each series'
    points are in the points table."""
    pts = _judged(table)
    pts = pts[np.isfinite(pts["u_s"].to_numpy(float))] if len(pts) else pts
    verdicts, lines, per = {}, [], []
    for m in MODELS:
        words, worst = [], (-math.inf, "")
        for (D, drive, light), part in (pts.assign(light=pts["s"] < 1).groupby(["D", "drive", "light"])
                                        if len(pts) else []):
            part = part.sort_values("phi")
            name = f"{int(D)}D {drive}, {'the light s' if light else 's = 1'}"
            model = part[f"u_s_{m}"].to_numpy(float)
            u, se = part["u_s"].to_numpy(float), part["u_s_err"].to_numpy(float)
            if not np.all(np.isfinite(model)):
                continue
            if int(D) == 2:  # the shape against phi, relative to the reference phi
                ref = np.isclose(part["phi"], reference_phi)
                if not ref.any() or len(part) < 2:
                    continue
                i = int(np.flatnonzero(ref)[0])
                what = f"shape u_s/u_s(φ = {fmt(reference_phi)})"
                if model[i] == 0.0:  # the model's intruder stops inside the window at phi_ref
                    off_ref = abs(u[i]) / se[i]
                    if off_ref <= k:
                        continue
                    off = np.array([off_ref])
                    what = f"stops at φ = {fmt(reference_phi)}, where the DEM's u_s is {fmt(off_ref, 3)} SE from 0"
                else:
                    ratio, rse = u / u[i], np.abs(u / u[i]) * np.hypot(se / u, se[i] / u[i])
                    others = np.arange(len(u)) != i
                    off = np.abs(model / model[i] - ratio)[others] / rse[others]
                if m != "paper":
                    what += f"; model/DEM {_span(model / u, 3)}"
            else:
                off = np.abs(model - u) / se
                what = "magnitude"
            fits = bool(np.all(off <= k))
            words.append("fits" if fits else "misses")
            if np.nanmax(off) > worst[0]:
                worst = (float(np.nanmax(off)), name)
            per += [(f"{name} φ = {fmt(r['phi'], 3)}", f"u_s = {_pm(r['u_s'], r['u_s_err'])} cm/s",
                     f"{m}: {fmt(r[f'u_s_{m}'], 3)} ({what})", "fits" if fits else "misses") for _, r in part.iterrows()]
        verdicts[m] = combine(WORD[w] for w in words) if words else UNTESTABLE
        if words:
            lines.append(f"{m}: fits {words.count('fits')} of {len(words)} series; largest |model − DEM| = "
                         f"{fmt(worst[0], 3)} SE ({worst[1]})")
    paper = verdicts.get("paper", UNTESTABLE)
    detail = "; ".join(f"{m} {v}" for m, v in verdicts.items())
    if not len(pts):
        detail = "no release committed yet: " + detail
    return _row("u_s fits the DEM's measured u_s (each model)", quote,
                f"a test against the simulation, not against Duran et al.'s data: in 3D every φ's model u_s within "
                f"{fmt(k)} SE of the DEM's over the same window of heights; in 2D, where the paper's u_s is not a "
                f"velocity, each model's shape u_s(φ)/u_s(φ = {fmt(reference_phi)}) against the DEM's (the measured-friction "
                "models' magnitudes shown, not judged; a model stopping inside the window at that φ misses where the "
                "DEM's u_s there is resolved); the verdict is the paper's model's, each model's beside it",
                lines or ["no release committed yet"], [f"{m}: {v}" for m, v in verdicts.items()], paper,
                detail, detail[:110], per or None)


def no_threshold(table, quote, k):
    """No threshold phi_c: at s = 1 the sign of z_rel does not switch from below to above with phi."""
    pts = _judged(table)
    pts = pts[np.isclose(pts["s"], 1.0) & np.isclose(pts["e"], FIG5_E)] if len(pts) else pts
    series, dem = [], []
    for D, drive in ((D, drive) for D in sorted({int(x) for x in pts["D"]}) for drive in DRIVES):
        part = pts[(pts["D"] == D) & (pts["drive"] == drive)].sort_values("phi")  # 2D and 3D apart
        if part["phi"].nunique() < 2:
            continue
        name = drive if D == 2 else f"{D}D {drive}"
        signs = part["sign_dem"].to_numpy(int)
        up = np.flatnonzero(signs > 0)
        if not len(up):
            what, text = "not testable", f"no φ rises at s = 1 (signs {''.join(sign_symbol(s) for s in signs)})"
        elif (signs[: up[0]] <= 0).any() and (part["phi"].to_numpy(float)[: up[0]] > 1).any():
            what, text = "sinks", (f"a threshold: φ = {fmt(part['phi'].iloc[up[0]], 3)} rises, smaller φ > 1 do not")
        else:
            what, text = "rises", "every φ > 1 rises"
        dem.append(f"{name}: {phi_list(part['phi'])}, signs {''.join(sign_symbol(s) for s in signs)}: {text}")
        series.append((name, {"rises": SUPPORTED, "sinks": CONTRADICTED, "not testable": UNTESTABLE}[what]))
    word = combine(w for _, w in series) if series else UNTESTABLE
    detail = (tally(series, "series") if series else "fewer than 2 φ at s = 1 in every drive yet")
    return _row("there is no threshold φ_c (DEM, s = 1)", quote,
                f"e = {fmt(FIG5_E)}, s = 1, per drive: a threshold where some φ > 1 does not rise (z_rel ≤ {fmt(k)} SE) "
                "below the smallest φ that rises; supported where every φ > 1 rises; not testable where none rises (a "
                "rise that happens at no size has no threshold to judge)", dem or [detail],
                ["paper: rises at every φ (no threshold); the others: the sign by φ in the points table"], word, detail,
                ("; ".join(dem) or detail)[:110])


def buoyancy(table, k):
    """f_b = Delta rho V_I g: the measured F_c less Archimedes' against the paper's thermal term."""
    pts = _judged(table)
    pts = pts[(pts["e"] < 1) & (pts["above_share"] >= 0.1) & np.isfinite(pts["excess_err"].to_numpy(float))] \
        if len(pts) else pts
    per, needs = [], []
    for _, r in pts.sort_values(["D", "drive", "phi", "s"]).iterrows():
        thermal, x, se = float(r["thermal_printed"]), float(r["excess"]), float(r["excess_err"])
        if k * se > abs(thermal):
            what = "not resolved"
            need = float(r["measured_s_total"]) * (k * se / thermal) ** 2 if thermal else math.inf
            needs.append(need)
            text = f"{fmt(k)} SE = {fmt(k * se, 2)} exceeds the thermal term; resolved in ~{fmt(need, 3)} s measured"
        else:
            what = "f_b" if abs(x - thermal) <= k * se else "not f_b"
            text = f"{_pm(x - thermal, se)} from the thermal term"
        per.append((_label(r), f"F_c − Archimedes = {_pm(x, se)} m_I g (Enskog's: {fmt(r['excess_enskog'], 3)})",
                    f"αΔT/s = {fmt(thermal, 3)} (printed C), {fmt(r['thermal_corrected'], 3)} (corrected); {text}", what))
    word = combine(WORD[p[3]] for p in per) if per else UNTESTABLE
    detail = _tally([(p[0], p[3]) for p in per]) if per else "no judged point with e < 1 has its intruder above the floor"
    numbers = (f"{detail.split(';')[0]}; run length to resolve ≥ {fmt(min(needs), 3)} s" if needs else detail)[:110]
    return _row("the buoyancy is f_b = Δρ V_I g (the measured force)",
                "The intruder's buoyancy is f_b = Δρ V_I g = α ρ ΔT V_I g ((Eqmov)), beyond Archimedes' force",
                f"per judged point with e < 1 whose intruder spends ≥ 10 % of its time above the floor's reach + r_I + 1 d: "
                "the measured share of its weight the gas carries there (its momentum balance) less Archimedes' force on "
                f"the excluded volume (the archimedes model's, same heights) against the paper's αΔT/s: within {fmt(k)} SE "
                f"(f_b), beyond (not f_b); not resolved where {fmt(k)} SE exceed the thermal term, with the measured length "
                "that would resolve it (SE ∝ length^(−1/2))",
                [f"F_c − Archimedes {_span(pts['excess'])} m_I g at {len(per)} points"] if per else [detail],
                [f"αΔT/s {_span(pts['thermal_printed'])} (printed C)"] if per else [], word, detail, numbers, per or None)


def temperature(table, k):
    """The intruder's temperature equals the gas's: T_I/T_F = 1 within k SE (phi > 1; phi = 1 the baseline)."""
    pts = _judged(table)
    per = []
    for _, r in pts.sort_values(["D", "drive", "e", "phi", "s"]).iterrows():
        x, se = float(r["T_ratio"]), float(r["T_ratio_err"])
        what = "not testable" if not np.isfinite(se) else ("equal" if abs(x - 1) <= k * se else "unequal")
        per.append((_label(r), f"T_I/T_F = {_pm(x, se)}", f"nonequipartition: {fmt(r['T_ratio_nonequipartition'], 3)}",
                    what))
    large = [p for p, (_, r) in zip(per, pts.sort_values(["D", "drive", "e", "phi", "s"]).iterrows()) if r["phi"] > 1]
    word = combine(WORD[p[3]] for p in large) if large else UNTESTABLE
    detail = _tally([(p[0], p[3]) for p in large]) if large else "no judged point with φ > 1 yet"
    base = pts[np.isclose(pts["phi"], 1.0) & np.isclose(pts["s"], 1.0)]
    dem = [f"φ > 1: T_I/T_F {_span(pts.loc[pts['phi'] > 1, 'T_ratio'])} at {len(large)} points"] + [
        f"baseline φ = 1, s = 1, {'' if int(r['D']) == 2 else '3D '}{r['drive']} e = {fmt(r['e'], 3)}: "
        f"{_pm(r['T_ratio'], r['T_ratio_err'])}"
        for _, r in base.iterrows()]
    return _row("the intruder's temperature equals the gas's", "The intruder is at the gas's temperature (the paper's "
                "(Eqmov) has one T; the weight and archimedes models assume it)",
                f"per judged point with φ > 1: |T_I/T_F − 1| ≤ {fmt(k)} SE (T_I from the intruder's horizontal velocities, "
                "T_F the gas's at its heights); the φ = 1 grains are the drive's own baseline",
                dem, [f"nonequipartition's T_I/T: {_span(pts['T_ratio_nonequipartition'])} (the collisional balance of "
                      "each drive)"], word, detail, (f"φ > 1: {detail}")[:110], per or None)


def _close_point_seeds(table, g) -> int | None:
    """The seeds of the group's judged point nearest its DEM s* (in log s): the point whose verdict is
    close. None where the DEM has no s* (the signs alone decide there, none of them close)."""
    pts = _judged(table)
    pts = pts[(pts["D"] == g["D"]) & (pts["drive"] == g["drive"]) & np.isclose(pts["phi"], g["phi"])
              & np.isclose(pts["e"], g["e"])]
    if not len(pts) or not np.isfinite(g["s_star_dem"]):
        return None
    i = np.argmin(np.abs(np.log(pts["s"].to_numpy(float) / g["s_star_dem"])))
    return int(pts["seeds"].iloc[i])


def needs(sstar, drive, k, table=None):
    """Which model the drive needs: the least model per (D, phi, e) and the most any group needs.
    With the points' table: not resolved while a group's point nearest its DEM s* has fewer than
    CLOSE_SEEDS seeds (the sweep's close seeds not run there: not yet, or at another s than the one
    nearest the s* the DEM found), the one-seed verdict shown beside it."""
    part = sstar[(sstar["drive"] == drive) & (sstar["judged_s"] > 0)] if len(sstar) else sstar
    groups, per, thin = [], [], []
    for _, g in part.sort_values(["D", "e", "phi"]).iterrows():
        least, library = g["least"] if isinstance(g["least"], str) else "", g["least_library"] if isinstance(
            g["least_library"], str) else ""
        label = f"{int(g['D'])}D e = {fmt(g['e'], 3)} φ = {fmt(g['phi'], 3)}"
        sdem = _pm(g["s_star_dem"], g["s_star_dem_err"]) if np.isfinite(g["s_star_dem"]) else f"none ({g['bracket']})"
        per.append((label, f"s* = {sdem}; {int(g['judged_s'])} s judged",
                    ", ".join(f"{m} {fmt(g[f's_star_{m}'], 3)}" for m in MODELS if m != "paper"),
                    f"least: {least or 'none'} (of the library's four: {library or 'none'})"))
        groups.append((label, least, library, int(g["D"])))
        seeds = _close_point_seeds(table, g) if table is not None else None
        if seeds is not None and seeds < CLOSE_SEEDS[int(g["D"])]:
            thin.append(label)
    order = {m: i for i, m in enumerate(MODELS)}
    if not groups:
        word, detail, numbers = UNTESTABLE, f"no judged group in the {drive} drive yet", f"no judged group yet"
    else:
        described = [gr for gr in groups if gr[1]]
        word = SUPPORTED if len(described) == len(groups) else CONTRADICTED
        needs_of = []  # what each dimension's groups need, 2D's and 3D's apart: (prefix, most, library's)
        dims = sorted({gr[3] for gr in groups})
        for D in dims:
            mine = [gr for gr in groups if gr[3] == D]
            needs_of.append(("" if len(dims) == 1 else f"{D}D ",
                             max((gr[1] for gr in mine if gr[1]), key=order.get, default="") or "none",
                             max((gr[2] for gr in mine if gr[2]), key=order.get, default="") or "none"))
        most = "; ".join(f"{p}needs {m} (library's four: {lib})" for p, m, lib in needs_of)
        none = [gr[0] for gr in groups if not gr[1]]
        detail = ("the drive " + "; ".join(f"{p}needs {m} (of the library's four: {lib})" for p, m, lib in needs_of)
                  + (f"; none of the five at {', '.join(none)}" if none else ""))
        numbers = (f"{most}; least per group: "
                   + tally([(gr[0], gr[1] or 'none') for gr in groups], "groups").split(";")[0])[:110]
        if thin:
            word = NOT_RESOLVED
            detail = (f"one seed at the s nearest s* in {len(thin)} of {len(groups)} groups (the sweep's "
                      f"{CLOSE_SEEDS[2]} seeds not run at that s); on those: {detail}")
            numbers = (f"one seed at the s nearest s* in {len(thin)} of {len(groups)} groups; on one seed it "
                       f"{most}")[:110]
    return _row(f"some model describes the {drive} drive (which it needs)",
                f"Which model the {drive} drive needs: the least of paper, weight, archimedes, nonequipartition (and "
                "enskog, this project's) that describes it",
                f"per (D, φ, e) with a judged point: the least model (in that order) whose sign agrees with the DEM's at "
                f"every judged s (the DEM's z_rel not beyond {fmt(k)} SE the other way) and whose s* lies within {fmt(k)} SE "
                "of the DEM's where it has one; supported if every group has one, the drive needing the highest of them",
                [f"{len(groups)} groups"], [detail] if groups else [], word, detail, numbers, per or None)


def rows(table: pd.DataFrame, sstar: pd.DataFrame, quotes: dict, k: float) -> list[dict]:
    """The section's rows, in order."""
    return [rises(table, quoted(quotes["large_intruder_rises"]), "bath", k),
            rises(table, quoted(quotes["large_intruder_rises"]), "vibrated", k),
            rise_grows(table, quoted(quotes["rise_velocity_grows_with_phi"]), k),
            u_s_fits(table, quoted(quotes["duran_fit"]), k),
            no_threshold(table, quoted(quotes["model_has_no_threshold"]), k),
            buoyancy(table, k), temperature(table, k), needs(sstar, "bath", k, table), needs(sstar, "vibrated", k, table)]


def checks(table: pd.DataFrame, k: float) -> list[str]:
    """The nulls: the grain-sized intruder (phi = 1, s = 1) against each hydrostatic model's z_rel,
    and at e = 1 the measured force against Archimedes' alone (no thermal term there)."""
    lines = []
    pts = _judged(table)
    for _, r in pts[np.isclose(pts["phi"], 1.0) & np.isclose(pts["s"], 1.0)].iterrows():
        parts = []
        for m in ("archimedes", "nonequipartition", "enskog"):
            z = (r[f"z_rel_d_{m}"] - r["z_rel_d"]) / r["z_rel_err_d"]
            parts.append(f"{m} {fmt(r[f'z_rel_d_{m}'], 3)} d ({fmt(z, 2)} SE)")
        lines.append(f"the grain-sized intruder, {_label(r)}: the DEM's z_rel = {_pm(r['z_rel_d'], r['z_rel_err_d'])} d; "
                     + "; ".join(parts))
    for _, r in pts[(pts["e"] == 1.0) & (pts["above_share"] >= 0.1)].iterrows():
        lines.append(f"e = 1 (no thermal term), {_label(r)}: the measured share of the weight the gas carries above the "
                     f"floor's reach, {_pm(r['gas_share'], r['gas_share_err'])}, against Archimedes' "
                     f"{fmt(r['archimedes_above'], 3)} (excluded volume) and the Enskog force's {fmt(r['enskog_above'], 3)}")
    flagged = table[~table["judged"].astype(bool)] if len(table) else table
    if len(flagged):
        lines.append(f"not judged ({len(flagged)} points): " + "; ".join(f"{_label(r)} ({r['flags']})"
                                                                        for _, r in flagged.iterrows()))
    return lines


def section(tables: dict, block: dict, quotes: dict) -> list[str]:
    """The section's Markdown lines (tables["dem_gravity"], tables["dem_gravity_sstar"];
    block["dem_gravity_se"]: the criteria's SE); nothing where the run has no dem_gravity table."""
    if "dem_gravity" not in tables:
        return []
    table, sstar, k = tables["dem_gravity"], tables["dem_gravity_sstar"], float(block["dem_gravity_se"])
    judged = _judged(table)
    out = ["", HEADING, "",
           "A test against a simulation: the bed under gravity in LAMMPS (data/dem/gravity/; docs/dem-gravity.md), a "
           "fluidised bed of grains over a floor, driven by a bath on the grains or a vibrated floor, one intruder of "
           f"size ratio φ and density ratio s. {len(table)} points committed, {len(judged)} judged (neither condensed "
           "nor floor-driven); every number of each in [figures/dem_gravity_points.md](dem_gravity_points.md), s* and "
           "the least model in [figures/dem_gravity_sstar.md](dem_gravity_sstar.md). Models at each run's measured "
           "scene: " + "; ".join(DESCRIPTION[m] for m in MODELS) + f". DEM: the seeds' mean ± its standard error (SE).",
           "", *table_header("#", "Claim", "Criterion", "DEM", "Models", "Verdict")]
    for i, c in enumerate(rows(table, sstar, quotes, k), 1):
        a = glance.anchor(HEADING, i)
        doc = None
        dem = list(c["dem"])
        if c["points"]:
            doc = glance.points_document(f"The intruder under gravity in the DEM, row {i}: {c['short']}",
                                         [f"Criterion: {c['criterion']}.", "",
                                          "DEM: the seeds' mean ± its standard error; models at each run's measured "
                                          "scene (common/confront/gravity.py)."], c["points"])
            dem.append(glance.points_link(a))
        detail = c["detail"] if c["detail"] != c["word"] else ""
        out.append(glance.row(HEADING, i, [cell([c["claim"]]), cell([c["criterion"]]), cell(dem), cell(c["models"]),
                                           glance.verdict_cell(c["word"], detail)], c["short"], c["word"],
                              c["numbers"], points=doc))
    out += ["", "Checked before believed (the nulls):", ""] + [f"- {line}" for line in checks(table, k)]
    return out
