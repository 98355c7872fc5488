"""What one run of the bed under gravity measured: a steady run's summary row and height
profiles (scan and variant runs are steady runs), a friction run's drift and friction, and
every run's engine row. A release run's releases are averaged when the sweep is collected
(they need its point's steady height). No engine here."""

import json
from pathlib import Path

import numpy as np
import pandas as pd

from brazilnut.dem.gravity import GravityBed
from common.dem.gravity import measure_friction, measure_steady, write_table

snakemake = globals()["snakemake"]
spec = snakemake.params.spec
bed = GravityBed(**spec["bed"])
run = snakemake.wildcards.gravity_run
facts = json.loads(Path(snakemake.input.facts).read_text())
trajectory = pd.read_csv(snakemake.input.trajectory)
D, drive, phi, s, e = spec["point"]
head = {"run": run, "kind": spec["kind"], "variant": spec["variant"], "stage": spec["stage"], **spec["bed"],
        "m_I_g": bed.m_I, "m_F_g": bed.m_F, "width_cm": bed.width, "ceiling_cm": bed.ceiling,
        "amplitude_cm": bed.amplitude, "hold_cm": bed.hold_height, "dt_s": bed.dt, "contact_time_s": bed.contact_time,
        "overlap_fraction": bed.overlap_fraction((bed.T_bath_erg / bed.m_F) ** 0.5)}
profile = pd.DataFrame()
if bed.mode == "steady":
    store = np.load(snakemake.input.reduced)
    sums = {k.removeprefix("sum_"): store[k] for k in store.files if k.startswith("sum_")}
    summary, profile = measure_steady(bed, sums, store["frames"], store["force_sums"], store["force_counts"],
                                      store["floor_means"], trajectory, snakemake.params.analysis["force_margin_d"])
    profile.insert(0, "run", run)
    row = {**head, **summary}
elif bed.mode == "friction":
    row = {**head, **measure_friction(bed, trajectory)}
else:
    row = {**head, "releases": bed.releases, "release_times_s": " ".join(f"{t:.9g}" for t in bed.release_times())}
row["input"] = f"data/dem/gravity/inputs/in.{run}"
write_table(pd.DataFrame([row]), snakemake.output.summary)
write_table(profile, snakemake.output.profile)
engine = {"run": run, "kind": spec["kind"], "stage": spec["stage"], "D": D, "drive": drive, "phi": phi, "s": s, "e": e,
          "seed": bed.seed, "n_grains": bed.n_grains, "simulated_s": bed.total_s, "steps": facts["steps"],
          "grain_steps": facts["grain_steps"], "wall_s": facts["wall_s"], "measure_s": facts["measure_s"],
          "ranks": facts["ranks"], "lammps_version": facts["lammps_version"], "input": row["input"]}
write_table(pd.DataFrame([engine]), snakemake.output.engine)
