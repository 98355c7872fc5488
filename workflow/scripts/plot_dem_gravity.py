"""The intruder under gravity in the DEM against the models (common/confront/gravity.py): the
intruder's height distribution P(z) at one phi for each s with the gas's packing nu(z) (a); the
grains' mean force on it F_c(z)/(m_I g), measured and each model's (b); s* against phi, the DEM's
with its SE and each model's, each drive (c, d); the released intruder's z(t), Fig. 4 in the DEM,
each drive (e, f); u_s against phi at s = 1 (g) and at the light s (h), Fig. 5 in the DEM. Panels
(a, b, e, f) are 2D's; (c, d, g, h) put 3D's points beside 2D's. The DEM in black (errors: 2 SE),
the models in colour. A panel whose data are not committed yet says so."""


import math

import numpy as np
from matplotlib.lines import Line2D

from common.confront.gravity_scene import DESCRIPTION, HYDROSTATIC, MODELS
from common.legibility import place_legend
from common.plotting import log_axis, save_figure, start_figure
from common.tables import log_to, read_csv

log_to(snakemake)
K = 2.0  # error bars: two standard errors, the verdicts' criterion
# The panels are 2D's but for s* (c, d) and u_s (g, h), where 3D's points stand beside 2D's: a 3D
# point with the same drive, e, phi and s as a 2D one must not join its curves
D = 2
table, forces, curves = (frame[frame["D"] == D] if len(frame) else frame for frame in (
    read_csv(snakemake.input.table), read_csv(snakemake.input.forces), read_csv(snakemake.input.releases)))
sstar, every_point = read_csv(snakemake.input.sstar), read_csv(snakemake.input.table)  # (c, d); (g, h)
DIM_STYLE = {2: "-", 3: ":"}  # the models' s* lines in (c, d)
# (g, h): 2D's points by drive (bath filled, vibrated open), 3D's diamonds; the models' lines by both
POINT_MARKER = {(2, "bath"): "o", (2, "vibrated"): "s", (3, "bath"): "D", (3, "vibrated"): "D"}
LINE_STYLE = {(2, "bath"): "-", (2, "vibrated"): "--", (3, "bath"): ":", (3, "vibrated"): "-."}
COLOUR = {m: f"C{i}" for i, m in enumerate(MODELS)}
DRIVE_MARKER = {"bath": "o", "vibrated": "s"}


def note(ax, text):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=8, color="0.4", wrap=True)


def where(frame, **keys):
    mask = np.ones(len(frame), bool)
    for k, v in keys.items():
        mask &= np.isclose(frame[k].to_numpy(float), v) if isinstance(v, float) else (frame[k] == v).to_numpy()
    return frame[mask]


fig, axes = start_figure(snakemake, layout="fixed", figsize=(17.0, 9.4), nrows=2, ncols=4, squeeze=False,
                         margins={"left": 0.045, "right": 0.985, "top": 0.93, "bottom": 0.14, "wspace": 0.42,
                                  "hspace": 0.42})
(a, b, c, d_ax), (e_ax, f, g, h) = axes
judged = table[table["judged"]]

# (a) P(z) at the phi of the bath drive (e = 0.85 first) with the most judged s, and nu(z)
choice = None
for drive in ("bath", "vibrated"):
    for e in (0.85, 0.95, 1.0):
        sel = where(judged, drive=drive, e=e)
        sel = sel[sel["phi"] > 1] if (sel["phi"] > 1).any() else sel
        if len(sel):
            counts = sel.groupby("phi")["s"].nunique()
            choice = (drive, e, float(counts[counts == counts.max()].index.max()))
            break
    if choice:
        break
if choice:
    drive, e, phi = choice
    prof = where(forces, drive=drive, e=e, phi=phi)
    coarse = prof[np.isfinite(prof["P_coarse"].to_numpy(float))]  # the 2 d bins: the fine ones' noise averaged
    gas = prof[np.isfinite(prof["nu"].to_numpy(float))]
    d = 2 * float(table["r_F"].iloc[0])
    nu_ax = a.twinx()
    for i, (s, p) in enumerate(coarse.groupby("s")):
        P = p["P_coarse"].to_numpy(float) * d
        a.plot(p["z_cm"].to_numpy(float)[P > 0] / d, P[P > 0], color=f"C{i}", marker=".", label=f"s = {s:g}")
    first = gas[gas["run"] == gas["run"].iloc[0]]
    nu_ax.plot(first["z_cm"] / d, first["nu"], color="k", linestyle=":", linewidth=1.2, label="gas ν(z)")
    nu_ax.set_ylabel("gas ν(z), dotted", labelpad=2)
    nu_ax.set_ylim(0, None)
    a.set(xlabel="height z / d", ylabel="intruder's P(z) [1/d], 2 d bins", yscale="log",
          title=f"(a) {D}D {drive}, e = {e:g}, φ = {phi:g}: where the intruder sits")
    log_axis(a.yaxis)
    P = coarse["P_coarse"].to_numpy(float) * d
    if (P > 0).any():
        a.set_ylim(P[P > 0].min() / 2, P.max() * 3)
        a.set_xlim(0, float(coarse["z_cm"].to_numpy(float)[P > 0].max()) / d * 1.1)
    place_legend(a, fontsize=7.5)
else:
    note(a, "no judged point committed yet")
    a.set_title("(a) the intruder's P(z) and the gas's ν(z)")

# (b) F_c(z)/(m_I g): of the points at Fig. 5's e whose intruder is above the floor's reach most of
# the time, the one whose measured force is the least noisy (the median SE of its visited bins)
SEEN = 0.002  # bins the intruder visits at least 0.2 % of the time per d


def force_noise(point) -> float:
    prof = where(forces, drive=point["drive"], e=float(point["e"]), phi=float(point["phi"]), s=float(point["s"]))
    seen = prof["P_coarse"].to_numpy(float) * 2 * float(point["r_F"]) > SEEN
    err = prof["F_c_coarse_err"].to_numpy(float)[seen]
    err = err[np.isfinite(err)]
    return float(np.median(err)) if len(err) >= 3 else math.inf


best = judged[judged["phi"] > 1] if (judged["phi"] > 1).any() else judged
if len(best):
    fig5 = best[np.isclose(best["e"], 0.85)]
    best = fig5 if len(fig5) else best
    above = best[best["above_share"] > 0.5]
    best = above if len(above) else best
    best = best.assign(noise=[force_noise(r) for _, r in best.iterrows()])
    pt = best.sort_values(["noise", "above_share"], ascending=[True, False]).iloc[0]
    prof = where(forces, drive=pt["drive"], e=float(pt["e"]), phi=float(pt["phi"]), s=float(pt["s"]))
    d = 2 * float(pt["r_F"])
    coarse = prof[np.isfinite(prof["F_c_coarse"].to_numpy(float))]
    fine = prof[np.isfinite(prof["nu"].to_numpy(float))]
    zc = coarse["z_cm"].to_numpy(float) / d
    seen = coarse["P_coarse"].to_numpy(float) * d > SEEN
    b.errorbar(zc[seen], coarse["F_c_coarse"].to_numpy(float)[seen], yerr=K * coarse["F_c_coarse_err"].to_numpy(float)[seen],
               color="k", marker="o", markersize=3.5, linestyle="none", capsize=2, label="DEM, momentum balance")
    lam = seen & np.isfinite(coarse["F_c_lammps_coarse"].to_numpy(float))
    b.errorbar(zc[lam] + 0.2, coarse["F_c_lammps_coarse"].to_numpy(float)[lam],
               yerr=K * coarse["F_c_lammps_coarse_err"].to_numpy(float)[lam], color="0.45", marker="^", markersize=3.5,
               markerfacecolor="white", linestyle="none", capsize=2, label="DEM, LAMMPS's contact force")
    z = fine["z_cm"].to_numpy(float) / d
    span = zc[seen] if seen.any() else z
    inside = (z >= span.min() - 1) & (z <= span.max() + 1)
    for m in MODELS:
        b.plot(z[inside], fine[f"force_ratio_{m}"].to_numpy(float)[inside], color=COLOUR[m], linewidth=1.1)
    b.axhline(1.0, color="0.5", linewidth=0.8, linestyle=":")
    b.set(xlabel="height z / d", ylabel="F_c(z) / (m_I g)",
          title=f"(b) {int(pt['D'])}D {pt['drive']}, e = {pt['e']:g}, φ = {pt['phi']:g}, s = {pt['s']:g}: the force")
    # the y range: the DEM's and the hydrostatic models' (paper's and weight's, for a light intruder
    # many times its weight, leave it: their lines run off the top)
    values = np.concatenate([coarse["F_c_coarse"].to_numpy(float)[seen]] + [
        fine[f"force_ratio_{m}"].to_numpy(float)[inside] for m in HYDROSTATIC])
    values = values[np.isfinite(values)]
    if len(values):
        lo, hi = np.percentile(values, [2, 98])
        pad = 0.25 * (hi - lo + 0.1)
        b.set_ylim(min(lo, 0.9) - pad, max(hi, 1.1) + pad)  # its markers' legend is the figure's
else:
    note(b, "no judged point committed yet")
    b.set_title("(b) the grains' force F_c(z)/(m_I g)")

# (c, d) s* against phi, each drive: 2D filled markers and solid model lines, 3D open and dotted
for ax, drive in ((c, "bath"), (d_ax, "vibrated")):
    part = sstar[(sstar["drive"] == drive) & np.isclose(sstar["e"], 0.85)].sort_values("phi") if len(sstar) else sstar
    letter = "(c)" if drive == "bath" else "(d)"
    three = part[part["D"] == 3] if len(part) else part
    shown = np.isfinite(three["s_star_dem"].to_numpy(float)).any() if len(three) else False
    ax.set(xlabel="size ratio φ", ylabel="s* (density ratio where z_rel = 0)", yscale="log",
           title=f"{letter} {drive}, e = 0.85: s*(φ)" + ("; 3D open, dotted" if shown else ""))
    log_axis(ax.yaxis, powers=False)
    if not len(part):
        note(ax, "no e = 0.85 point committed yet")
        continue
    if len(three) and (three["judged_s"] == 0).all():  # 3D committed, none of it judged
        ax.text(0.2, 0.97, "3D: no judged point\n(condensed or floor-driven)", transform=ax.transAxes,
                fontsize=7.5, color="0.4", va="top")
    found = False
    for dim, sub in part.groupby("D"):
        dim = int(dim)
        ok = np.isfinite(sub["s_star_dem"].to_numpy(float))
        if ok.any():
            found = True
            ax.errorbar(sub["phi"][ok], sub["s_star_dem"][ok], yerr=K * sub["s_star_dem_err"][ok], color="k",
                        marker=DRIVE_MARKER[drive], markerfacecolor="k" if dim == 2 else "white", linestyle="none",
                        capsize=2, label=f"DEM, {dim}D")
        for m in MODELS:
            if m == "paper":
                continue
            ax.plot(sub["phi"], sub[f"s_star_{m}"].to_numpy(float), color=COLOUR[m], marker=".",
                    linestyle=DIM_STYLE[dim], linewidth=1.1)
    if not found:
        note(ax, "the DEM's z_rel has not changed sign\nat any φ committed yet")
    else:
        place_legend(ax, fontsize=7.5)

# (e, f) the released intruder's z(t), each drive, at the largest phi with releases
for ax, drive in ((e_ax, "bath"), (f, "vibrated")):
    letter = "(e)" if drive == "bath" else "(f)"
    part = curves[curves["drive"] == drive] if len(curves) else curves
    ax.set(xlabel="time since the release t [s]", ylabel="intruder's height z(t) / d")
    if not len(part):
        note(ax, "no release committed yet")
        ax.set_title(f"{letter} {drive} drive: z(t) after a release (Fig. 4)")
        continue
    phi = float(part["phi"].max())
    for i, (s, r) in enumerate(where(part, phi=phi).groupby("s")):
        t = r["t_s"].to_numpy(float)
        zm, zs = r["z_mean_d"].to_numpy(float), r["z_se_d"].to_numpy(float)
        ax.fill_between(t, zm - K * zs, zm + K * zs, color="0.75", linewidth=0)
        ax.plot(t, zm, color="k", linestyle="-" if i == 0 else "--", label=f"DEM, s = {s:g}")
        for m in MODELS:
            if f"z_{m}_d" in r and np.isfinite(r[f"z_{m}_d"]).any():
                ax.plot(t, r[f"z_{m}_d"], color=COLOUR[m], linestyle="-" if i == 0 else "--", linewidth=1.0)
    ax.set_title(f"{letter} {drive} drive, φ = {phi:g}: z(t) after a release (Fig. 4)")
    place_legend(ax, fontsize=7.5)

# (g, h) u_s against phi at s = 1 and at the light s (Fig. 5 in the DEM), 2D and 3D
released = every_point[np.isfinite(every_point["u_s"].to_numpy(float))] if len(every_point) else every_point
for ax, light in ((g, False), (h, True)):
    ax.set(xlabel="size ratio φ", ylabel="u_s [cm/s]",
           title="(h) the light s: u_s(φ) (Fig. 5)" if light else "(g) s = 1: u_s(φ) (Fig. 5)")
    part = released[(released["s"] < 1) if light else np.isclose(released["s"], 1.0)] if len(released) else released
    if not len(part):
        note(ax, "no release committed yet")
        continue
    for (dim, drive), r in part.groupby(["D", "drive"]):
        key, r = (int(dim), drive), r.sort_values("phi")
        ok = r["judged"].astype(bool)  # a floor-driven or condensed point: grey, and no model line through it
        ax.errorbar(r.loc[ok, "phi"], r.loc[ok, "u_s"], yerr=K * r.loc[ok, "u_s_err"], color="k",
                    marker=POINT_MARKER[key], markerfacecolor="k" if drive == "bath" else "white",
                    linestyle="none", capsize=2, label=f"DEM, {key[0]}D {drive}")
        if (~ok).any():
            ax.errorbar(r.loc[~ok, "phi"], r.loc[~ok, "u_s"], yerr=K * r.loc[~ok, "u_s_err"], color="0.6",
                        marker=POINT_MARKER[key], markerfacecolor="white", linestyle="none", capsize=2,
                        label=f"DEM, {key[0]}D {drive}, not judged")
        for m in MODELS:
            if m == "paper" and key[0] == 2:
                continue  # its 2D u_s is not a velocity (docs/errata.md, (drag))
            ax.plot(r.loc[ok, "phi"], r.loc[ok, f"u_s_{m}"], color=COLOUR[m], linestyle=LINE_STYLE[key],
                    marker="." if ok.sum() == 1 else None, linewidth=1.1)
    ax.axhline(0.0, color="0.5", linewidth=0.8, linestyle=":")
    place_legend(ax, fontsize=7.5)

handles = [Line2D([], [], color=COLOUR[m], linewidth=1.6, label=DESCRIPTION[m]) for m in MODELS]
handles += [Line2D([], [], color="k", marker="o", markersize=3.5, linestyle="none", label="DEM, its momentum balance (b)"),
            Line2D([], [], color="0.45", marker="^", markersize=3.5, markerfacecolor="white", linestyle="none",
                   label="DEM, LAMMPS's contact force (b)")]
handles += [Line2D([], [], color="0.3", linestyle=LINE_STYLE[key], label=f"models, {key[0]}D {key[1]} drive (g, h)")
            for key in LINE_STYLE if len(released) and ((released["D"] == key[0]) & (released["drive"] == key[1])
                                                         & released["judged"].astype(bool)).any()]  # lines drawn
fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False, bbox_to_anchor=(0.5, 0.0))
dims = f"{D}D, and 3D where the legends say" if len(every_point) and (every_point["D"] == 3).any() else f"{D}D"
fig.suptitle(f"The intruder under gravity in a fluidised DEM bed ({dims}) against the models (DEM: 2 SE)", fontsize=11)
save_figure(fig, snakemake)
