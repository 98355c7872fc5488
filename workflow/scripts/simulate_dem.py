"""Run LAMMPS on one vibrated bed: config slice -> input script -> engine -> frames.

Writes, only once LAMMPS has finished without error: the input script as LAMMPS names it
(``in.RUN``, the run's provenance), its frames (phase-locked snapshots of every mobile grain)
as a compressed array file, the first few hundred steps of the intruder and its neighbours
(the rerun check's reference), and the run's facts (wall time, version, size).
"""

import json
import shutil
from pathlib import Path

import numpy as np

from brazilnut.dem import Bed, lammps_input
from common.dem import engine as lammps

snakemake = globals()["snakemake"]
bed = Bed(**snakemake.params.bed)
run = snakemake.wildcards.run
out = snakemake.output
ranks = int(snakemake.threads)

with open(snakemake.log[0], "w") as log:
    log.write(f"DEM run {run}: {bed}\n")
    log.write(f"dt = {bed.dt:.6g} s ({bed.dt / bed.contact_time:.3g} t_c), {bed.periods} periods, "
              f"A = {bed.amplitude:.4g} cm, {ranks} MPI rank(s)\n")
    log.flush()
    with lammps.scratch_run("dem", run, lammps_input.render(bed, run), log, ranks) as (work, wall):
        steps, data = lammps.read_dump(work / f"dump.{run}", lammps_input.DUMP_COLUMNS[bed.D])
        start_steps, start = lammps.read_dump(work / f"start.{run}", lammps_input.START_COLUMNS[bed.D])
        thermo = lammps.thermo_table((work / f"log.{run}").read_text())
        grain_steps = float(np.sum(data[0, :, 1] == 1) + 1) * (lammps_input.settle_steps(bed) + bed.periods * bed.steps_per_period)
        facts = {"run": run, "wall_s": wall, "lammps_version": lammps.version(), "ranks": ranks,
                 "n_grains": int(np.sum(data[0, :, 1] == 1)), "frames": int(len(steps)),
                 "grain_steps": grain_steps, "steps_per_s": thermo[-1]["S/CPU"] if thermo else float("nan")}
        np.savez_compressed(out.frames, step=steps, dt=bed.dt, first_step=lammps_input.settle_steps(bed),
                            columns=np.array(lammps_input.DUMP_COLUMNS[bed.D]), data=data.astype(np.float32))
        header = ",".join(("step",) + lammps_input.START_COLUMNS[bed.D])
        rows = np.concatenate([np.repeat(start_steps, start.shape[1])[:, None], start.reshape(-1, start.shape[2])], axis=1)
        np.savetxt(out.start, rows, delimiter=",", header=header, comments="", fmt="%.17g")
        shutil.copyfile(work / f"in.{run}", out.input)
        Path(out.facts).write_text(json.dumps(facts, indent=1) + "\n")
    log.write(f"done in {wall:.1f} s\n")
