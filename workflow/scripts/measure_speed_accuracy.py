"""Seconds per scene against worst relative error, for tau and z, every method and setting.

x = median over repeats of (time of one pass over a batch) / (scenes in the batch), each
method used the way it is fastest: the closed forms in one vectorised call per (D, field)
group on the scene set tiled to a batch of ~`batch` scenes (their cost per scene falls with
the batch size until numpy's per-element cost dominates); the iterative methods on the
scene set itself (brazilnut.numerics loops over the scenes; a tiled copy would only hit
its cache); height_ivp once per (D, field) group of the scene set (Eq. (Eqmov) in units of
u_s and tau_r is one ODE for the whole group). y = worst relative error against the
50-digit reference over the scene set. A failure (ConvergenceError) makes rel_error inf
and is counted in `failures`. Timings depend on the machine: this output is not byte-stable.
"""

import itertools
import statistics
import sys
import time
import warnings

import numpy as np
import pandas as pd

from brazilnut import SCENE_KEYS, ConvergenceError, Scene, height, naive, numerics, temperature_ratio
from common.tables import log_to, read_csv, write_csv

log_to(snakemake)
warnings.simplefilter("ignore", RuntimeWarning)
p = snakemake.params
ref_tau = read_csv(snakemake.input.tau)
ref_z = read_csv(snakemake.input.z)


def groups(table):
    """(D, field, Scene of the group's arrays, its rows) per (D, field) group."""
    for (D, field), rows in table.groupby(["D", "field"], sort=False):
        scene = Scene(D=int(D), **{k: rows[k].to_numpy(float) for k in SCENE_KEYS if k != "D"})
        yield field, scene, rows


def measure(quantity, method, setting, table, compute, repeats, tile=1):
    """Median seconds per scene of compute(field, scene, rows) over table tiled `tile` times,
    and its worst relative error over table itself."""
    value = pd.Series(np.nan, index=table.index)
    failures = 0
    timed = table if tile == 1 else pd.concat([table] * tile, ignore_index=True)
    parts = list(groups(timed))
    times = []
    for repeat in range(repeats):
        start = time.perf_counter()
        for field, scene, rows in parts:
            try:
                out = compute(field, scene, rows)
            except ConvergenceError as failure:
                if repeat == 0 and tile == 1:
                    print(f"    {method} {setting}: {failure}", file=sys.stderr)
                    failures += len(rows)
                continue
            if repeat == 0 and tile == 1:  # the first timed pass is the accuracy pass
                value[rows.index] = np.broadcast_to(out, len(rows))
        times.append(time.perf_counter() - start)
    if tile > 1:  # accuracy on the scene set itself (the tiles are copies)
        for field, scene, rows in groups(table):
            value[rows.index] = np.broadcast_to(compute(field, scene, rows), len(rows))
    value = value.to_numpy(float)
    with np.errstate(all="ignore"):
        rel = np.abs(value / table["reference"].to_numpy() - 1.0)
    rel = np.where(np.isnan(rel), np.inf, rel)
    worst = int(np.argmax(rel))
    w = table.iloc[worst]
    where = f"D={w['D']} field={w['field']} e={w['e']:g} phi={w['phi']:g}" + (f" t={w['t']:.3g}" if "t" in w else "")
    row = {"quantity": quantity, "method": method, "setting": setting,
           "seconds": statistics.median(times) / len(timed), "rel_error": float(rel[worst]),
           "failures": failures, "n_scenes": len(table), "batch": len(timed), "repeats": repeats,
           "worst_at": where}
    print(f"  {quantity:3s} {method:17s} {setting:12s} {row['seconds']:.3e} s/scene (batch {len(timed)})  "
          f"rel_error {row['rel_error']:.2e}  ({where})", file=sys.stderr, flush=True)
    return row


rows = []
reps_vec, reps_it, reps_ivp = p.repeats["vectorised"], p.repeats["iterative"], p.repeats["ivp"]
tile_tau = max(1, round(p.batch / len(ref_tau)))  # vectorised methods: a batch of ~p.batch scenes
tile_z = max(1, round(p.batch / len(ref_z)))
for method, sweep in p.tau.items():
    if not sweep:
        rows.append(measure("tau", method, "-", ref_tau,
                            lambda f, s, r, m=method: temperature_ratio(s, f, method=m), reps_vec, tile_tau))
        continue
    for key, values in sweep.items():
        for value in values:
            rows.append(measure("tau", method, f"{key}={value:g}", ref_tau,
                                lambda f, s, r, m=method, o={key: value}: temperature_ratio(s, f, method=m, **o),
                                reps_it))


def times_of(rows):
    return rows["t"].to_numpy(float)


z = p.z
rows.append(measure("z", "closed-form", "-", ref_z, lambda f, s, r: height(s, times_of(r), f), reps_vec, tile_z))
rows.append(measure("z", "closed-form-naive", "-", ref_z, lambda f, s, r: naive.height(s, times_of(r), f),
                    reps_vec, tile_z))
for integrator, rtol in itertools.product(z["integrators"], z["rtol"]):
    rows.append(measure("z", f"solve_ivp {integrator}", f"rtol={rtol:g}", ref_z,
                        lambda f, s, r, i=integrator, q=rtol: numerics.height_ivp(s, times_of(r), f, integrator=i, rtol=q),
                        reps_ivp))

write_csv(pd.DataFrame(rows), snakemake.output[0])
