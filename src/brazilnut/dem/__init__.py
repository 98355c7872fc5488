"""The discrete-element (DEM) measurement of a vibrated bed with one intruder, by LAMMPS.

``bed``: the scene of one run and its derived numbers (masses, contact time, timestep,
amplitude) with the checks that refuse a bed the measurement cannot use;
``lammps_input``: the LAMMPS input script of a run; ``analysis``: what a run measures,
from its frames; ``gas``, ``gas_input``, ``gas_analysis`` and ``radial``: the paper's own scene
(Fig. 1) as a gas box; ``cooling``: the homogeneous cooling state beside it, Haff's fit and the
rate of Eq. (gammaF) it is judged against; ``gravity``, ``gravity_input`` and ``gravity_analysis``:
an intruder in a fluidised bed under gravity. Running the engine and reading its files is the workflow's job
(workflow/scripts/common/dem/engine.py), not the library's.
"""

from .bed import Bed

__all__ = ["Bed"]
