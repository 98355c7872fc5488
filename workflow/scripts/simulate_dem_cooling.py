"""Run LAMMPS on one box of the homogeneous cooling state and keep its T(t).

Kept: the input script as LAMMPS names it (``in.RUN``, the run's provenance), the cooling
run's samples of the grains' kinetic energy as T(t) (t from the switch to e, T the library's
temperature) and the run's facts (wall time, version, grain-steps). Written only once LAMMPS
has finished without error with every grain still in the box.
"""

import json
import shutil
import sys
from pathlib import Path

import pandas as pd

from brazilnut.dem.cooling import CoolingBox, render, temperature
from common.dem import engine as lammps
from common.dem.scene import write_table

snakemake = globals()["snakemake"]
box = CoolingBox(**snakemake.params.box)
run = snakemake.wildcards.cooling_run
out = snakemake.output
ranks = int(snakemake.threads)

with open(snakemake.log[0], "w") as log:
    log.write(f"DEM cooling run {run}: {box}\n{box.n_grains} grains, box {box.box_cm:.6g} cm, dt = {box.dt:.6g} s, "
              f"{box.melt_steps} + {box.run_steps} steps, {ranks} MPI rank(s)\n")
    log.flush()
    with lammps.scratch_run("dem-cooling", run, render(box, run), log, ranks) as (work, wall):
        thermo = lammps.thermo_table((work / f"log.{run}").read_text())
        cooling = [row for row in thermo if "c_ke" in row]
        if len(cooling) != box.samples + 1:
            sys.exit(f"DEM cooling run {run}: {len(cooling)} samples of T(t), expected {box.samples + 1}")
        melt = [row for row in thermo if "c_tgrains" in row]
        t0 = cooling[0]["Time"]
        series = pd.DataFrame({"t_s": [row["Time"] - t0 for row in cooling],
                               "T_erg": temperature([row["c_ke"] for row in cooling], box.n_grains, box.D)})
        write_table(series, out.series)
        facts = {"run": run, "wall_s": wall, "lammps_version": lammps.version(), "ranks": ranks,
                 "grain_steps": float(box.n_grains) * (box.melt_steps + box.run_steps),
                 "melt_atoms": int(melt[-1]["Atoms"]) if melt else -1}
        shutil.copyfile(work / f"in.{run}", out.input)
        Path(out.facts).write_text(json.dumps(facts, indent=1) + "\n")
    log.write(f"done: engine {wall:.1f} s\n")
