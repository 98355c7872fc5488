"""Run LAMMPS on one box of the paper's scene, and reduce its frames as they are read.

The dump (millions of rows for a large box) is read one frame at a time and reduced to
sums over fine radial bins (brazilnut.dem.gas_analysis.frame_sums), then deleted; what is
kept: the per-frame sums, the input script as LAMMPS names it (``in.RUN``, the run's
provenance), the first steps of a few atoms (the rerun check's reference) and the run's
facts (wall and measurement time, version, the packing reached). Written only once LAMMPS
has finished without error and the packing is the one asked for.
"""

import json
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from brazilnut.dem import gas_input
from brazilnut.dem.gas import GasBox
from brazilnut.dem.radial import RadialBins, frame_sums
from common.dem import engine as lammps

snakemake = globals()["snakemake"]
box = GasBox(**snakemake.params.box)
run = snakemake.wildcards.scene_run
out = snakemake.output
ranks = int(snakemake.threads)
D = box.D

with open(snakemake.log[0], "w") as log:
    log.write(f"DEM scene run {run}: {box}\n")
    log.write(f"{box.n_grains} grains, nu = {box.nu_box:.6g}, box {box.box_cm:.6g} cm, dt = {box.dt:.6g} s "
              f"({box.dt / box.contact_time:.3g} t_c), {box.melt_steps + box.run_steps} steps, {ranks} MPI rank(s)\n")
    log.flush()
    with lammps.scratch_run("dem-scene", run, gas_input.render(box, run), log, ranks) as (work, wall):
        started = time.perf_counter()
        bins = RadialBins.spanning(box.r_I if box.has_intruder else 0.0, box.r0 + box.margin * box.d, box.r_F, D)
        t, sums, out_of_plane = [], [], 0.0
        cols = gas_input.DUMP_COLUMNS
        for step, frame in lammps.iter_dump(work / f"dump.{run}", cols):
            kind, radius = frame[:, cols.index("type")], frame[:, cols.index("radius")]
            pos = frame[:, [cols.index(c) for c in ("x", "y", "z")[:D]]]
            vel = frame[:, [cols.index(c) for c in ("vx", "vy", "vz")[:D]]]
            if D == 2:  # enforce2d must keep every atom in the plane
                out_of_plane = max(out_of_plane, float(np.abs(frame[:, [cols.index("z"), cols.index("vz")]]).max()))
            grain = kind == 1
            if not t:
                reached = int(grain.sum())
                if reached != box.n_grains:
                    message = (f"DEM scene run {run}: nu asked {box.nu:g} ({box.n_grains} grains), reached "
                               f"{reached * box.grain_measure / box.free_measure:.6g} ({reached} grains)")
                    log.write(message + "\n")
                    sys.exit(message)
            mass = 4.0 / 3.0 * np.pi * box.rho * radius**3
            found = np.flatnonzero(kind == 2)
            intruder = int(found[0]) if len(found) else None
            centre = pos[intruder] if intruder is not None else np.full(D, box.box_cm / 2.0)
            mobile = np.ones(len(kind), bool) if box.intruder != "held" else grain
            sums.append(frame_sums(pos, vel, mass, radius, grain, centre, box.box_cm, bins, intruder, mobile))
            t.append(step * box.dt)
        measure_s = time.perf_counter() - started
        if D == 2 and out_of_plane > 0:
            sys.exit(f"DEM scene run {run}: atoms left the plane (|z| or |vz| up to {out_of_plane:.3g})")
        np.savez_compressed(out.sums, t=np.array(t), edges=bins.edges, D=D,
                            **{key: np.array([frame[key] for frame in sums]) for key in sums[0]})
        lammps.write_start(work / f"start.{run}", gas_input.START_COLUMNS, out.start)
        thermo = lammps.thermo_table((work / f"log.{run}").read_text())
        steps = box.melt_steps + box.run_steps
        facts = {"run": run, "wall_s": wall, "measure_s": measure_s, "lammps_version": lammps.version(),
                 "ranks": ranks, "n_grains": box.n_grains, "nu_box": box.nu_box, "frames": len(t),
                 "grain_steps": float(box.n_grains + box.has_intruder) * steps,
                 "steps_per_s": thermo[-1]["S/CPU"] if thermo else float("nan")}
        shutil.copyfile(work / f"in.{run}", out.input)
        Path(out.facts).write_text(json.dumps(facts, indent=1) + "\n")
    log.write(f"done: engine {wall:.1f} s, measurement {measure_s:.1f} s\n")
