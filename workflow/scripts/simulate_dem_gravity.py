"""Run LAMMPS on one bed under gravity, and reduce the gas's frames as they are read.

The dump (steady runs) is read one frame at a time and reduced to per-chunk sums over height
bins (common.dem.gravity.reduce_gas), then deleted; what is kept: those sums and LAMMPS's
contact-force histograms, the intruder's trajectory (the committed one), the input script as
LAMMPS names it (``in.RUN``, the run's provenance), the first steps of a few atoms (the rerun
check's reference) and the run's facts (wall and reduction time, LAMMPS's version). Written only
once LAMMPS has finished without error with every grain in the plane (D = 2).
"""

import json
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from brazilnut.dem import gravity_input
from brazilnut.dem.gravity import GravityBed
from common.dem import engine as lammps
from common.dem.gravity import read_chunk_means, read_histograms, reduce_gas, trajectory_table, write_trajectory

snakemake = globals()["snakemake"]
bed = GravityBed(**snakemake.params.bed)
run = snakemake.wildcards.gravity_run
out = snakemake.output
ranks = int(snakemake.threads)

with open(snakemake.log[0], "w") as log:
    log.write(f"DEM gravity run {run}: {bed}\n")
    log.write(f"{bed.n_grains} grains, dt = {bed.dt:.6g} s ({bed.dt / bed.contact_time:.3g} t_c), {bed.total_steps} steps, "
              f"{ranks} MPI rank(s)\n")
    log.flush()
    with lammps.scratch_run("dem-gravity", run, gravity_input.render(bed, run), log, ranks) as (work, wall):
        started = time.perf_counter()
        arrays = {}
        if bed.mode == "steady":
            sums, frames = reduce_gas(bed, work / f"dump.{run}", lammps.iter_dump)
            steps_f, force = read_histograms(work / f"fhist.{run}")
            steps_z, counts = read_histograms(work / f"zhist.{run}")
            if not (np.array_equal(steps_f, steps_z) and len(steps_f) == len(frames)):
                sys.exit(f"DEM gravity run {run}: {len(steps_f)} force and {len(steps_z)} height histograms "
                         f"for {len(frames)} chunks")
            arrays = {**{f"sum_{k}": v for k, v in sums.items()}, "frames": frames, "force_sums": force,
                      "force_counts": counts, "floor_means": read_chunk_means(work / f"floor.{run}")}
        np.savez_compressed(out.reduced, **arrays)
        trajectory = trajectory_table(bed, work / f"traj.{run}")
        write_trajectory(trajectory, out.trajectory)
        log_text = (work / f"log.{run}").read_text()
        thermo = lammps.thermo_table(log_text)
        if bed.D == 2:  # enforce2d must keep every atom in the plane
            plane = max((row["v_plane"] for row in thermo), default=float("nan"))
            if not plane == 0.0:
                sys.exit(f"DEM gravity run {run}: atoms left the plane (|z| or |vz| up to {plane:.3g})")
        steps, start = lammps.read_dump(work / f"start.{run}", gravity_input.START_COLUMNS[bed.D])
        measure_s = time.perf_counter() - started
        header = ",".join(("step",) + gravity_input.START_COLUMNS[bed.D])
        rows = np.concatenate([np.repeat(steps, start.shape[1])[:, None], start.reshape(-1, start.shape[2])], axis=1)
        np.savetxt(out.start, rows, delimiter=",", header=header, comments="", fmt="%.17g")
        facts = {"run": run, "wall_s": wall, "measure_s": measure_s, "lammps_version": lammps.version(),
                 "ranks": ranks, "steps": bed.total_steps, "grain_steps": float(bed.n_grains + 1) * bed.total_steps,
                 "frames": len(trajectory), "steps_per_s": thermo[-1]["S/CPU"] if thermo else float("nan")}
        shutil.copyfile(work / f"in.{run}", out.input)
        Path(out.facts).write_text(json.dumps(facts, indent=1) + "\n")
    log.write(f"done: engine {wall:.1f} s, reduction {measure_s:.1f} s\n")
