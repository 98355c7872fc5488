"""figures/dem_drag_points.md: each point of the drag in the DEM, the DEM's numbers beside every
model's, from figures/dem_drag.csv."""

from pathlib import Path

import numpy as np

from common.markdown import document, fmt, measured
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.data).sort_values(["D", "nu_set", "e", "phi", "r0_ratio"])
header = ["point", "D", "ν asked", "e", "φ", "r0/r_I", "forces", "ν box", "ν near", "T near [erg]", "U/v_th max", "Re max",
          "ζ [g/s]", "ζ, smallest F", "ζ, largest F", "linearity [SE]", "U at F = 0 [SE]", "ζ_lab [g/s]", "ζ_Einstein / ζ_lab",
          "T_I / T near", "c (bath)", "6πμr_I", "4πμr_I", "kinetic", "kinetic at ν box", "kinetic ∥ slip", "6πμr_I, inelastic μ",
          "least model", "m_I/ζ [ms]", "t0 φ^(D−1) [ms]"]


def num(x, digits=4):
    return fmt(x, digits) if np.isfinite(x) else "—"


def m(x, se):
    return measured(x, se) if np.isfinite(x) else "—"


rows = []
for _, r in table.iterrows():
    rows.append([r["point"], int(r["D"]), fmt(r["nu_set"]), fmt(r["e"]), fmt(r["phi"]), num(r["r0_ratio"]),
                 num(r["forces"]), fmt(r["nu_box"]), fmt(r["nu_near"]), fmt(r["T_near_erg"]), num(r["U_max_over_vth"], 3),
                 num(r["Re_max"], 3), m(r["zeta"], r["zeta_err"]), m(r["zeta_low"], r["zeta_low_err"]),
                 m(r["zeta_high"], r["zeta_high_err"]), num(r["linearity_sigma"], 3),
                 num(r["U_null"] / r["U_null_err"], 3), m(r["zeta_lab"], r["zeta_lab_err"]),
                 m(r["einstein_ratio"], r["einstein_ratio_err"]),
                 m(r["T_I_over_T_near"], r["T_I_over_T_near_err"]), m(r.get("c_bath", np.nan), r.get("c_bath_err", np.nan)),
                 fmt(r["zeta_paper"]), fmt(r["zeta_slip"]), fmt(r["zeta_kinetic"]), fmt(r["zeta_kinetic_box"]), fmt(r["zeta_parallel"]),
                 fmt(r["zeta_paper_inelastic"]), r["least_model"], num(1e3 * r["tau_dem_s"]),
                 num(1e3 * r["tau_paper_s"])])
about = [f"Written by rule `tabulate_dem_drag_points` from `{snakemake.input.data}`; do not edit (docs/dem-drag.md).",
         "DEM: ζ the weighted slope of F against U through zero over a point's runs with F ≠ 0, ± its standard error; "
         "ζ at the smallest and at the largest force (F/U of those runs) and their difference in combined SE "
         "(linearity); U at F = 0 in its SE (the null); ζ_lab: the slope against the intruder's own drift U + v_bath "
         "(the lab's, whose rest is the Langevin bath's); ζ_Einstein = T_I/D_I of the F = 0 run, the lab's by the "
         "fluctuation-dissipation theorem. ν near, T near: the "
         "shell from the intruder's contact to 2 r_I, where every model is evaluated (Appendix A's μ unless named). "
         "Least model: the first of 6πμr_I, 4πμr_I, kinetic, kinetic ∥ slip within the claims' criterion of ζ. "
         "r0/r_I —: the unbounded fluid, the limit of ζ(r0) = ζ∞ (1 + c r_I/r0) through the two smallest r0 (c: the "
         "bath's share). In 2D 6πμr_I and 4πμr_I are numbers of units g cm/s, not frictions (docs/errata.md)."]
Path(snakemake.output[0]).write_text(document("The drag on the intruder in the DEM: the points", about, header, rows),
                                     encoding="utf-8")
