"""What one drag run measured: its series and frames' radial sums -> a summary row, U in windows
and (at F = 0) the velocity autocorrelation. No engine here."""

import json
from pathlib import Path

import numpy as np
import pandas as pd

from brazilnut.dem.gas import GasBox
from brazilnut.dem.radial import RadialBins
from common.dem.drag import DATA, measure, write_table

snakemake = globals()["snakemake"]
box = GasBox(**snakemake.params.box)
run = snakemake.wildcards.drag_run
facts = json.loads(Path(snakemake.input.facts).read_text())
store = np.load(snakemake.input.sums)
frames = {key: store[key] for key in ("w", "wm", "wmv", "wmv2", "P", "M", "m_int", "v_int")}
s = np.load(snakemake.input.series)
series = (s["steps"], s["v_I"], s["v_b"], s["n_bath"])
summary, relaxation, correlation = measure(box, series, store["t"], frames, RadialBins(edges=store["edges"], D=box.D),
                                           snakemake.params.analysis)

row = {"run": run, **snakemake.params.box, "nu_set": box.nu, "nu_box": box.nu_box, "n_grains": box.n_grains,
       "box_cm": box.box_cm, "r_I_cm": box.r_I, "r0_cm": box.r0, "m_I_g": box.m_I, "m_F_g": box.m_F, "dt_s": box.dt,
       "thermal_speed": box.thermal_speed, **summary, "grain_steps": facts["grain_steps"], "wall_s": facts["wall_s"],
       "measure_s": facts["measure_s"], "ranks": facts["ranks"], "lammps_version": facts["lammps_version"],
       "input": f"{DATA}/inputs/in.{run}"}
row.pop("nu")
write_table(pd.DataFrame([row]), snakemake.output.summary)
relaxation.insert(0, "run", run)
write_table(relaxation, snakemake.output.relaxation)
correlation = correlation if correlation is not None else pd.DataFrame({"lag_s": [], "C_cm2_s2": []})
correlation.insert(0, "run", run)
write_table(correlation, snakemake.output.correlation)
