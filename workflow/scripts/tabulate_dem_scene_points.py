"""figures/dem_scene_points.md: each point of the paper's scene in the DEM, the DEM's numbers
beside the model's (exact field, corrected C unless named), from figures/dem_scene.csv."""

from pathlib import Path

import numpy as np

from common.markdown import document, fmt, measured
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.data)
KEY = ["D", "nu_set", "e", "phi", "variant"]
exact = table[(table["field"] == "exact") & (table["expansion"] == "corrected")].sort_values(["D", "nu_set", "variant", "e", "phi"])
lin = table[(table["field"] == "linearised") & (table["expansion"] == "corrected")].set_index(KEY)
printed = table[(table["field"] == "exact") & (table["expansion"] == "printed")].set_index(KEY)
header = ["D", "ν asked", "e", "φ", "variant", "seeds", "ν(r0)", "shell ratio", "model", "model, linearised",
          "model, N = n V(r0)", "model, N = 5000", "deficit", "αΔT", "αΔT, printed C", "T_intruder/T(r0)",
          "λ_F fitted [1/cm]", "λ_F model [1/cm]"]
rows = []
for _, r in exact.iterrows():
    key = tuple(r[k] for k in KEY)
    rows.append([int(r["D"]), fmt(r["nu_set"]), fmt(r["e"]), fmt(r["phi"]), r["variant"],
                 f"{int(r['seeds_case1'])}+{int(r['seeds_case2'])}", fmt(r["nu"]),
                 measured(r["shell_ratio_dem"], r["shell_ratio_err"]), fmt(r["shell_ratio_model"]),
                 fmt(lin.loc[key, "shell_ratio_model"]), fmt(r["shell_ratio_model_N_region"]),
                 fmt(r["shell_ratio_model_N5000"]),
                 measured(r["deficit_dem"], r["deficit_err"]) if np.isfinite(r["deficit_dem"]) else "—",
                 fmt(r["alpha_dT_model"]), fmt(printed.loc[key, "alpha_dT_model"]),
                 measured(r["T_intruder_over_T_r0"], r["T_intruder_over_T_r0_err"])
                 if np.isfinite(r["T_intruder_over_T_r0"]) else "—",
                 measured(r["lambda_F_fit"], r["lambda_F_fit_err"]) if np.isfinite(r["lambda_F_fit"]) else "—",
                 fmt(r["lambda_F_model"])])
about = [f"Written by rule `tabulate_dem_scene_points` from `{snakemake.input.data}`; do not edit "
         "(docs/dem-scene.md). DEM: the seeds' mean ± its standard error; seeds: case 1 + case 2.",
         "Shell ratio: ⟨T⟩shell,1 / ⟨T⟩shell,2 over r_I + r_F < r < r0, each case's shell in units of its own "
         "T(r0). Model: at the point's measured ν(r0) and T(r0), N = the box's grains (and N = n V(r0), N = 5000). "
         "Deficit: 1 − (ν_shell,1/ν_shell,2) / (the same at e = 1). αΔT: the model's density contrast at the centre."]
Path(snakemake.output[0]).write_text(document("The paper's scene in the DEM: the points", about, header, rows),
                                     encoding="utf-8")
