"""The drag on the intruder in the DEM against Eq. (drag) and the kinetic models: zeta / zeta_paper
against phi in 3D (a), linearity: each run's F / U against its U (b), the bath's share: zeta against
r_I / r0 and its limit (c), the Einstein estimate against F / U (d), the 2D shapes normalised at
phi = 4 (e) and the packing and restitution in 3D (f). DEM: points with their standard errors
times the claims' criterion; models at each point's measured nu_near and T_near."""

import numpy as np
from matplotlib.ticker import FixedLocator, FuncFormatter, MaxNLocator, NullFormatter, NullLocator

from common.legibility import place_legend
from common.plotting import save, start_figure
from common.tables import log_to, read_csv

log_to(snakemake)
SE = float(snakemake.params.se)
table = read_csv(snakemake.input.data)
runs = read_csv(snakemake.input.runs)
MODELS = (("zeta_paper", "6πμr_I (paper, stick)", "k", "-"), ("zeta_slip", "4πμr_I (slip)", "C2", "--"),
          ("zeta_kinetic", "Enskog tracer (kinetic)", "C3", "-."), ("zeta_parallel", "kinetic ∥ slip", "C4", ":"))


def select(frame, **keys):
    mask = np.ones(len(frame), bool)
    for k, v in keys.items():
        mask &= np.isclose(frame[k], v) if isinstance(v, float) else (frame[k] == v)
    return frame[mask]


def plain_log(axis, ticks):
    """A log axis labelled with plain numbers at ``ticks`` (no minor labels)."""
    axis.set_major_locator(FixedLocator(ticks))
    axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_locator(NullLocator())
    axis.set_minor_formatter(NullFormatter())


def note(ax, text):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=8, color="0.4")


fig, axes = start_figure(snakemake, layout="fixed", figsize=(15.0, 8.8), nrows=2, ncols=3, squeeze=False,
                         margins={"left": 0.055, "right": 0.99, "top": 0.885, "bottom": 0.07, "wspace": 0.25,
                                  "hspace": 0.36})
(a, b, c), (d, e, f) = axes

# (a) 3D, nu = 0.25, e = 1: zeta / zeta_paper against phi, the bath at r0 = 2 r_I and the limit r0 -> inf
pts = select(table, D=3, nu_set=0.25, e=1.0, r0_ratio=2.0).sort_values("phi")
if len(pts):
    a.errorbar(pts["phi"], pts["zeta"] / pts["zeta_paper"], yerr=SE * pts["zeta_err"] / pts["zeta_paper"], marker="o",
               linestyle="none", color="C0", capsize=3, label="DEM, r0 = 2 r_I (F / U)")
    a.errorbar(pts["phi"] * 1.03, pts["zeta_einstein"] / pts["zeta_paper"],
               yerr=SE * pts["zeta_einstein_err"] / pts["zeta_paper"], marker="^", linestyle="none", color="C0",
               markerfacecolor="white", capsize=2, alpha=0.7, label="DEM, r0 = 2 r_I (Einstein, T_I / D_I)")
    lim = select(table, D=3, nu_set=0.25, e=1.0, source="fit")
    if len(lim):
        a.errorbar(lim["phi"] * 0.97, lim["zeta"] / lim["zeta_paper"], yerr=SE * lim["zeta_err"] / lim["zeta_paper"],
                   marker="s", linestyle="none", color="C1", capsize=3, label="DEM, r0 → ∞ (fit in r_I / r0)")
    for col, label, colour, style in MODELS:
        a.plot(pts["phi"], pts[col] / pts["zeta_paper"], color=colour, linestyle=style, marker=".", label=label)
    a.set_yscale("log")
    plain_log(a.yaxis, [0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0])
else:
    note(a, "no 3D point yet")
a.set(xlabel="size ratio φ", ylabel="ζ / 6πμr_I", title="(a) 3D, ν = 0.25, e = 1: the drag against Eq. (drag)")
a.set_ylim(0.12, 8.0)
place_legend(a, fontsize=6.5, ncols=2)

# (b) linearity: each run's F / U in units of its point's slope, against U / sqrt(T_near / m_F)
pushed = runs[runs["force_dyn"] != 0]
keys = ["D", "phi", "e", "nu_set", "r0_ratio"]
merged = pushed.merge(table[table["source"] == "runs"][keys + ["zeta", "T_near_erg"]].rename(
    columns={"zeta": "zeta_point", "T_near_erg": "T_point"}), on=keys, how="inner")
if len(merged):
    x = merged["U"] / np.sqrt(merged["T_point"] / merged["m_F_g"])
    y = merged["zeta"] / merged["zeta_point"]
    for D, marker, colour in ((3, "o", "C0"), (2, "s", "C3")):
        m = merged["D"] == D
        b.errorbar(x[m], y[m], yerr=SE * merged["zeta_err"][m] / merged["zeta_point"][m], marker=marker, linestyle="none",
                   color=colour, markersize=3.5, capsize=2, alpha=0.8, label=f"{D}D runs")
    b.axhline(1.0, color="0.3", linewidth=0.8)
else:
    note(b, "no run with a force yet")
b.set(xlabel="U / (T_near / m_F)^½", ylabel="F / U of a run ÷ the point's slope", title="(b) linear in U?")
place_legend(b, fontsize=7)

# (c) the bath's share: zeta against r_I / r0 at each phi run at several r0, the fit and its limit
for i, (phi, colour) in enumerate(((4.0, "C0"), (2.0, "C2"))):
    pts = select(table, D=3, nu_set=0.25, e=1.0, phi=phi).sort_values("r0_ratio")
    fin = pts[np.isfinite(pts["r0_ratio"])]
    if len(fin) < 2:
        continue
    x = 1.0 / fin["r0_ratio"]
    c.errorbar(x, fin["zeta"], yerr=SE * fin["zeta_err"], marker="o", linestyle="none", color=colour, capsize=3,
               label=f"DEM, φ = {phi:g}")
    lim = pts[~np.isfinite(pts["r0_ratio"])]
    if len(lim):
        z, cb = float(lim["zeta"].iloc[0]), float(lim["c_bath"].iloc[0])
        xs = np.linspace(0.0, 0.55, 50)
        c.plot(xs, z * (1 + cb * xs), color=colour, linewidth=1.0, label=f"ζ∞ (1 + c r_I/r0), c = {cb:.2f}")
        c.errorbar([0.0], [z], yerr=[SE * float(lim["zeta_err"].iloc[0])], marker="s", color=colour, capsize=3)
        for col, label, mc, style in MODELS[:1] + MODELS[3:]:
            c.axhline(float(lim[col].iloc[0]), color=colour, linestyle=style, linewidth=0.8, alpha=0.7)
if not c.has_data():
    note(c, "no point at several r0 yet")
c.set(xlabel="r_I / r0", ylabel="ζ [g/s]", xlim=(-0.02, 0.56),
      title="(c) the bath's share (lines: 6πμr_I —, kinetic ∥ slip ⋯)")
place_legend(c, fontsize=6.5)

# (d) the Einstein estimate T_I / D_I (F = 0) against F / U
pts = table[(table["source"] == "runs") & np.isfinite(table["einstein_ratio"])]
for (D, e_), colour in zip(((3, 1.0), (3, 0.85), (2, 1.0), (2, 0.83)), ("C0", "C1", "C3", "C5")):
    m = select(pts, D=D, e=e_)
    if len(m):
        d.errorbar(m["phi"] + 0.06 * (D - 2.5) + (1 - e_), m["einstein_ratio"], yerr=SE * m["einstein_ratio_err"],
                   marker="o" if e_ == 1.0 else "D", linestyle="none", color=colour, capsize=2,
                   label=f"{D}D, e = {e_:g}")
d.axhline(1.0, color="0.3", linewidth=0.8)
d.set_ylim(0.0, 3.0)  # the 2D e = 0.83 points' bars reach beyond: their values are in figures/dem_drag_points.md
d.set(xlabel="size ratio φ", ylabel="ζ_Einstein / ζ_lab", title="(d) the Einstein relation ζ_lab = T_I / D_I")
place_legend(d, fontsize=7)

# (e) 2D: the shape in phi, zeta(phi) / zeta(phi = 4), DEM and models normalised the same way
for e_, colour in ((1.0, "C3"), (0.83, "C5")):
    pts = select(table, D=2, nu_set=0.34, e=e_, r0_ratio=2.0).sort_values("phi")
    ref = pts[np.isclose(pts["phi"], 4.0)]
    if len(pts) < 2 or not len(ref):
        continue
    r = ref.iloc[0]
    e.errorbar(pts["phi"], pts["zeta"] / r["zeta"], yerr=SE * pts["zeta_err"] / r["zeta"], marker="o", linestyle="none",
               color=colour, capsize=3, label=f"DEM 2D, e = {e_:g}")
    if e_ == 1.0:
        for col, label, mc, style in MODELS:
            e.plot(pts["phi"], pts[col] / r[col], color=mc, linestyle=style, label=label)
if e.has_data():
    e.set_xscale("log")
    e.set_yscale("log")
    plain_log(e.xaxis, [2.0, 4.0, 8.0])
    plain_log(e.yaxis, [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0])
else:
    note(e, "no 2D series yet")
e.set(xlabel="size ratio φ", ylabel="ζ(φ) / ζ(φ = 4)", title="(e) 2D, ν = 0.34: the shape in φ")
place_legend(e, fontsize=6.5)

# (f) 3D at phi = 4 (and 2): zeta / zeta_paper against nu, e = 1 and e = 0.85
for phi, marker in ((4.0, "o"), (2.0, "s")):
    for e_, colour in ((1.0, "C0"), (0.85, "C1")):
        pts = select(table, D=3, phi=phi, e=e_, r0_ratio=2.0).sort_values("nu_set")
        if not len(pts):
            continue
        f.errorbar(pts["nu_near"], pts["zeta"] / pts["zeta_paper"], yerr=SE * pts["zeta_err"] / pts["zeta_paper"],
                   marker=marker, linestyle="-" if len(pts) > 1 else "none", color=colour, capsize=3,
                   markerfacecolor="white" if phi == 2.0 else colour, label=f"DEM φ = {phi:g}, e = {e_:g}")
        if e_ == 1.0 and phi == 4.0 and len(pts) > 1:
            for col, label, mc, style in MODELS[1:]:
                f.plot(pts["nu_near"], pts[col] / pts["zeta_paper"], color=mc, linestyle=style, linewidth=0.9)
if not f.has_data():
    note(f, "no point off ν = 0.25, e = 1 yet")
f.axhline(1.0, color="k", linewidth=0.8)
f.xaxis.set_major_locator(MaxNLocator(5))
f.set(xlabel="ν next to the intruder", ylabel="ζ / 6πμr_I", title="(f) 3D: the packing and the restitution")
place_legend(f, fontsize=6.5)

fig.suptitle("The drag on the intruder in the DEM: the paper's scene with a constant force F on the free intruder "
             "(ζ = F / U, U its drift relative to the bath) and without one (the Einstein estimate T_I / D_I)\n"
             f"DEM (LAMMPS, smooth grains): ± {SE:g} standard errors; models at each point's measured ν and T next to "
             "the intruder (the shell from contact to 2 r_I), Appendix A's viscosity", fontsize=10)
save(fig, table, snakemake)
