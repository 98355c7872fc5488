"""The rerun check the DEM stages' data tests share: a committed input's first START_STEPS, run now,
against the committed start (a short horizon: chaos and libm differences make long ones diverge)."""

from pathlib import Path

import numpy as np
import pandas as pd

from brazilnut.dem import gas_input
from common.dem import engine as lammps


def rerun_first_steps(input_path: Path, start_csv: Path, run: str, tmp_path: Path) -> None:
    """Run the input up to its first `run START_STEPS` line in tmp_path and compare the dumped atoms
    with the committed start: the same steps, atoms and types; positions to 1e-9 cm, velocities to
    1e-6 relative (the committed start is written to 17 digits)."""
    text = Path(input_path).read_text()
    first_run = f"run             {gas_input.START_STEPS}\n"
    (tmp_path / f"in.{run}").write_text(text[: text.index(first_run) + len(first_run)])
    with open(tmp_path / "log.txt", "w") as log:
        lammps.run(tmp_path / f"in.{run}", log)
    steps, now = lammps.read_dump(tmp_path / f"start.{run}", gas_input.START_COLUMNS)
    committed = pd.read_csv(start_csv)
    then = committed[list(gas_input.START_COLUMNS)].to_numpy(float).reshape(now.shape)
    assert np.array_equal(committed["step"].unique(), steps)
    assert np.array_equal(now[..., :2], then[..., :2])  # the same atoms, ids and types
    np.testing.assert_allclose(now[..., 2:5], then[..., 2:5], rtol=0, atol=1e-9)  # cm
    np.testing.assert_allclose(now[..., 5:], then[..., 5:], rtol=1e-6, atol=1e-8)  # cm/s
    assert np.abs(now[-1, :, 2:5] - now[0, :, 2:5]).max() > 1e-4  # the grains did move
