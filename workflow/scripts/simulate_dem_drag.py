"""Run LAMMPS on one drag run (the paper's scene, a constant force on the free intruder) and
reduce what it writes as it is read.

Kept: the frames' radial sums around the intruder (the dump is read one frame at a time, then
deleted), the intruder's and the bath's velocity series, the input script as LAMMPS names it
(``in.RUN``, the run's provenance), the first steps of a few atoms (the rerun check's reference)
and the run's facts (wall and measurement time, version, the packing reached). Written only once
LAMMPS has finished without error and the packing is the one asked for.
"""

import json
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from brazilnut.dem import gas_input
from brazilnut.dem.gas import GasBox
from common.dem import engine as lammps
from common.dem.drag import bins_of, read_series, reduce_frames

snakemake = globals()["snakemake"]
box = GasBox(**snakemake.params.box)
run = snakemake.wildcards.drag_run
out = snakemake.output
ranks = int(snakemake.threads)

with open(snakemake.log[0], "w") as log:
    log.write(f"DEM drag run {run}: {box}\n")
    log.write(f"{box.n_grains} grains, nu = {box.nu_box:.6g}, box {box.box_cm:.6g} cm, dt = {box.dt:.6g} s, "
              f"{box.melt_steps + box.run_steps} steps, series every {box.series_steps} steps, {ranks} MPI rank(s)\n")
    log.flush()
    with lammps.scratch_run("dem-drag", run, gas_input.render(box, run, block="dem_drag"), log, ranks) as (work, wall):
        started = time.perf_counter()
        bins = bins_of(box)
        t, sums, out_of_plane, reached = reduce_frames(lammps.iter_dump(work / f"dump.{run}", gas_input.DUMP_COLUMNS),
                                                       box, bins)
        if reached != box.n_grains:
            message = (f"DEM drag run {run}: nu asked {box.nu:g} ({box.n_grains} grains), reached "
                       f"{reached * box.grain_measure / box.free_measure:.6g} ({reached} grains)")
            log.write(message + "\n")
            sys.exit(message)
        if box.D == 2 and out_of_plane > 0:
            sys.exit(f"DEM drag run {run}: atoms left the plane (|z| or |vz| up to {out_of_plane:.3g})")
        steps, v_I, v_b, n_bath = read_series(work / f"series.{run}", box.D)
        measure_s = time.perf_counter() - started
        np.savez_compressed(out.sums, t=t, edges=bins.edges, D=box.D, **sums)
        np.savez_compressed(out.series, steps=steps, v_I=v_I, v_b=v_b, n_bath=n_bath)
        lammps.write_start(work / f"start.{run}", gas_input.START_COLUMNS, out.start)
        thermo = lammps.thermo_table((work / f"log.{run}").read_text())
        steps_total = box.melt_steps + box.run_steps
        facts = {"run": run, "wall_s": wall, "measure_s": measure_s, "lammps_version": lammps.version(),
                 "ranks": ranks, "n_grains": box.n_grains, "nu_box": box.nu_box, "frames": len(t),
                 "grain_steps": float(box.n_grains + 1) * steps_total,
                 "steps_per_s": thermo[-1]["S/CPU"] if thermo else float("nan")}
        shutil.copyfile(work / f"in.{run}", out.input)
        Path(out.facts).write_text(json.dumps(facts, indent=1) + "\n")
    log.write(f"done: engine {wall:.1f} s, measurement {measure_s:.1f} s\n")
