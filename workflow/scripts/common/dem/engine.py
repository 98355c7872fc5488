"""Running LAMMPS and reading what it writes: the DEM stage's file and process side.

The engine is the ``lmp`` executable of the ``lammps`` wheel (it finds the ``mpich``
wheel's MPI library itself); ``mpiexec`` from the ``mpich`` wheel runs it on several ranks.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


class LammpsError(RuntimeError):
    """LAMMPS stopped with an error; the message is LAMMPS's own ERROR line."""


def executable(name: str = "lmp") -> str:
    """Path of ``lmp`` (or ``mpiexec``): beside this Python first, then on PATH."""
    here = Path(sys.executable).parent / name
    if here.exists():
        return str(here)
    found = shutil.which(name)
    if found is None:
        raise FileNotFoundError(f"{name} not found: install the lammps and mpich wheels (make does)")
    return found


def run(input_path: Path, log, ranks: int = 1) -> float:
    """Run ``input_path`` in its own directory, streaming LAMMPS's thermo lines (progress:
    simulated time, steps per second, CPU time left) to ``log`` as they come.

    Returns the wall time in seconds. Raises LammpsError with LAMMPS's own message when it
    fails (lost atoms, a NaN, a bad command).
    """
    input_path = Path(input_path)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    lmp = [executable("lmp"), "-in", input_path.name, "-log", f"log.{input_path.name[3:]}", "-echo", "none"]
    if ranks > 1:
        lmp = [executable("mpiexec"), "-n", str(ranks), *lmp]
    start = time.perf_counter()
    errors = []
    with subprocess.Popen(lmp, cwd=input_path.parent, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, env=env) as proc:
        for line in proc.stdout:
            log.write(line)
            log.flush()
            if line.startswith("ERROR"):
                errors.append(line.strip())
    wall = time.perf_counter() - start
    if proc.returncode != 0 or errors:
        message = errors[0] if errors else f"lmp exited with code {proc.returncode}"
        raise LammpsError(f"LAMMPS failed on {input_path}: {message}")
    return wall


@contextlib.contextmanager
def scratch_run(prefix: str, name: str, script: str, log, ranks: int = 1):
    """Run the LAMMPS input ``script`` as in.<name> in a scratch directory of its own and yield
    (that directory, LAMMPS's wall time in seconds) while its outputs are read; the directory is
    removed afterwards. A LAMMPS failure is written to ``log`` and ends the job with its message
    (the run's outputs are then never half-written)."""
    with tempfile.TemporaryDirectory(prefix=f"{prefix}-{name}-") as scratch:
        work = Path(scratch)
        (work / f"in.{name}").write_text(script)
        try:
            wall = run(work / f"in.{name}", log, ranks=ranks)
        except LammpsError as error:
            log.write(f"{error}\n")
            sys.exit(f"{error}")
        yield work, wall


def version() -> str:
    """LAMMPS's version line, e.g. '22 Jul 2025 - Update 4'."""
    out = subprocess.run([executable("lmp"), "-h"], capture_output=True, text=True, check=True).stdout
    match = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.+?)\s*$", out, re.M)
    if match is None:
        match = re.search(r"LAMMPS \((.+?)\)", out)
    return match.group(1).strip() if match else "unknown"


def read_dump(path: Path, columns: tuple[str, ...]):
    """Frames of a ``dump custom`` file with the given columns, sorted by id.

    Returns (timesteps (F,), data (F, n, len(columns))). Every frame must have the same
    atoms (mobile grains are never created or lost in these runs).
    """
    text = Path(path).read_text()
    chunks = text.split("ITEM: TIMESTEP\n")[1:]
    if not chunks:
        raise ValueError(f"{path}: no frames")
    steps, bodies, n = [], [], None
    for chunk in chunks:
        lines = chunk.split("\n", 8)
        steps.append(int(lines[0]))
        count = int(lines[2])
        header = lines[7].split()[2:]
        if tuple(header) != tuple(columns):
            raise ValueError(f"{path}: columns {header}, expected {list(columns)}")
        if n is None:
            n = count
        elif count != n:
            raise ValueError(f"{path}: frame at step {steps[-1]} has {count} atoms, the first had {n}")
        bodies.append(lines[8] if len(lines) > 8 else "")
    data = np.array(" ".join(bodies).split(), dtype=float)
    frames = len(steps)
    if data.size != frames * n * len(columns):
        raise ValueError(f"{path}: truncated (the run was interrupted?)")
    return np.array(steps), data.reshape(frames, n, len(columns))


def thermo_table(log_text: str) -> list[dict]:
    """The thermo lines of a LAMMPS log, as dicts (one per line, every run)."""
    rows, header = [], None
    for line in log_text.splitlines():
        words = line.split()
        if words[:2] == ["Step", "Time"]:
            header = words
            continue
        if header and len(words) == len(header):
            try:
                rows.append(dict(zip(header, map(float, words))))
            except ValueError:
                header = None
        elif header and words[:2] == ["Loop", "time"]:
            header = None
    return rows



def iter_dump(path: Path, columns: tuple[str, ...]):
    """Frames of a ``dump custom`` file one at a time, sorted by id: (timestep, data (n, len(columns))).

    Holds one frame in memory however long the file (a large box writes millions of rows).
    """
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if line != "ITEM: TIMESTEP\n":
                raise ValueError(f"{path}: expected 'ITEM: TIMESTEP', found {line.strip()!r}")
            step = int(f.readline())
            f.readline()
            count = int(f.readline())
            for _ in range(4):
                f.readline()
            header = f.readline().split()[2:]
            if tuple(header) != tuple(columns):
                raise ValueError(f"{path}: columns {header}, expected {list(columns)}")
            body = [f.readline() for _ in range(count)]
            data = np.array(" ".join(body).split(), dtype=float)
            if data.size != count * len(columns):
                raise ValueError(f"{path}: truncated frame at step {step} (the run was interrupted?)")
            yield step, data.reshape(count, len(columns))


def write_start(dump_path: Path, columns: tuple[str, ...], csv_path: Path) -> None:
    """A run's first steps (a ``dump custom`` of a few atoms, the rerun check's reference) as a CSV:
    one row per atom and step, its step first, every number to 17 digits."""
    steps, start = read_dump(dump_path, columns)
    rows = np.concatenate([np.repeat(steps, start.shape[1])[:, None], start.reshape(-1, start.shape[2])], axis=1)
    np.savetxt(csv_path, rows, delimiter=",", header=",".join(("step",) + tuple(columns)), comments="", fmt="%.17g")
