"""The DEM stages' data side: the engine (engine.py, finds and runs LAMMPS, reads what it writes),
and per stage its run names, sweep and committed data (vibrated.py: the vibrated beds; scene.py:
the paper's scene; cooling.py: the homogeneous cooling state; drag.py: the drag on the intruder;
gravity.py and gravity_points.py: the bed under gravity)."""
