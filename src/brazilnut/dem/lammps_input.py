"""The LAMMPS input script of one vibrated-bed run, generated from a :class:`Bed`.

LAMMPS's own granular models do the physics (``pair_style granular`` with ``hooke`` normal
contacts and ``damping coeff_restitution``, ``fix wall/gran ... wiggle`` for the vibrated
floor, ``fix move ... wiggle`` for the grains glued to it, ``fix enforce2d`` in D = 2,
``fix gravity``); this module only writes the script. The script is self-contained:
``lmp -in in.RUN`` runs it as it stands and writes ``dump.RUN`` (frames at fixed phases of
the drive) and ``start.RUN`` (the first steps of a few grains) in the working directory.

Atom types: 1 grains, 2 the intruder, 3 the floor grains (rough floor only).
"""

from __future__ import annotations

import math

from .bed import Bed

#: Columns of every dump frame, in order (x y z and vx vy vz in D = 3).
DUMP_COLUMNS = {2: ("id", "type", "radius", "x", "y", "vx", "vy"),
                3: ("id", "type", "radius", "x", "y", "z", "vx", "vy", "vz")}

#: The first steps are dumped densely for a few grains and the intruder: the reference of the
#: check that a committed input reruns (chaos makes long horizons diverge between machines).
START_STEPS = 400
START_EVERY = 50
START_GRAINS = 40
START_COLUMNS = {2: ("id", "type", "x", "y", "vx", "vy"), 3: ("id", "type", "x", "y", "z", "vx", "vy", "vz")}

#: Tangential damping as a fraction of the normal damping (LAMMPS's x_gamma,t).
TANGENTIAL_DAMPING = 0.5


def _g(x: float) -> str:
    """A float written so that LAMMPS reads back exactly the same double."""
    return repr(float(x))


def contact_coefficients(bed: Bed) -> str:
    """The granular model's arguments, shared by pair_coeff and fix wall/gran."""
    normal = f"hooke {_g(bed.kn)} {_g(bed.e)} damping coeff_restitution"
    if bed.tangential == "linear_history":
        tangential = f"tangential linear_history {_g(bed.kt_ratio * bed.kn)} {_g(TANGENTIAL_DAMPING)} {_g(bed.friction)}"
    else:
        tangential = f"tangential linear_nohistory {_g(TANGENTIAL_DAMPING)} {_g(bed.friction)}"
    return f"{normal} {tangential}"


def settle_steps(bed: Bed) -> int:
    """Steps of the settling phase, a whole number of frames so that frames stay on phase
    (and at least the densely dumped first steps)."""
    frames = math.ceil(max(bed.settle_time_s / bed.dt, START_STEPS + 1) / bed.steps_per_frame - 1e-9)
    return frames * bed.steps_per_frame


def thermo_every(bed: Bed) -> int:
    """Progress line about every 0.1 s of bed time (whole frames)."""
    return bed.steps_per_frame * max(1, round(0.1 / (bed.dt * bed.steps_per_frame)))


def render(bed: Bed, run: str) -> str:
    """The LAMMPS input script of run ``run`` (its dump and log carry the same name)."""
    D, d, W = bed.D, bed.d, bed.width_cm
    up = "y" if D == 2 else "z"
    side = "p" if bed.sides == "periodic" else "f"
    # the top shrink-wraps (fm): a grain thrown high is never lost, and no lid is needed
    boundary = f"{side} fm p" if D == 2 else f"{side} {side} fm"
    if D == 2:
        box = f"0 {_g(W)} {_g(bed.box_bottom)} {_g(bed.box_top)} -0.5 0.5"
    else:
        box = f"0 {_g(W)} 0 {_g(W)} {_g(bed.box_bottom)} {_g(bed.box_top)}"
    lattice = "sq" if D == 2 else "sc"
    mid = W / 2.0

    def block(lo, hi):
        """A region slab of the full width between two heights."""
        if D == 2:
            return f"0 {_g(W)} {_g(lo)} {_g(hi)} -0.5 0.5"
        return f"0 {_g(W)} 0 {_g(W)} {_g(lo)} {_g(hi)}"

    def point(height):
        return f"{_g(mid)} {_g(height)} 0.0" if D == 2 else f"{_g(mid)} {_g(mid)} {_g(height)}"

    def vec(vertical):
        return f"0.0 {vertical} 0.0" if D == 2 else f"0.0 0.0 {vertical}"

    S = bed.spacing
    y_lo = bed.floor_top + bed.d_max / 2.0 + 0.01 * d  # first row clears the floor (grains) by 0.01 d
    # lattice rows at y_lo + (k + 1/2) S: the origin is the fractional offset of that row
    origin_up = ((y_lo / S) + 0.5) % 1.0
    origin = f"0.5 {_g(origin_up)} 0.0" if D == 2 else f"0.5 0.5 {_g(origin_up)}"
    hole = bed.r_I + bed.d_max / 2.0 + 0.01 * d
    coeff = contact_coefficients(bed)
    walls = f"{up}plane {_g(bed.wall_height)} NULL"
    n_settle = settle_steps(bed)
    n_run = bed.periods * bed.steps_per_period
    columns = " ".join(DUMP_COLUMNS[D])
    start_columns = " ".join(START_COLUMNS[D])
    dims = "2d: spheres moving in a plane" if D == 2 else "3d"
    velocity = 0.1 * math.sqrt(bed.g * d)  # initial random speeds, small against sqrt(g d)

    lines = [
        f"# brazilnut DEM run {run}: vibrated bed ({dims}), one intruder of phi = {bed.phi:g}",
        f"#   e = {bed.e:g}, kn = {bed.kn:g} dyn/cm, friction = {bed.friction:g}, r_F = {bed.r_F:g} cm, "
        f"rho = {bed.rho:g} g/cm^3, polydispersity = {bed.polydispersity:g}",
        f"#   width = {bed.width} d, depth = {bed.depth} layers, sides {bed.sides}, floor {bed.floor}, "
        f"f = {bed.f_hz:g} Hz, Gamma = {bed.Gamma:g} (A = {bed.amplitude:.6g} cm)",
        f"#   dt = {bed.dt:.6g} s = {bed.dt / bed.contact_time:.4g} t_c (t_c = {bed.contact_time:.6g} s), "
        f"{bed.steps_per_frame} steps per frame, {bed.frames_per_period} frames per period, seed {bed.seed}",
        "# Generated by brazilnut.dem from config/config.yaml (block dem:); runs as it stands:",
        f"#   lmp -in in.{run}      (writes dump.{run} and start.{run} here)",
        "# CGS units. Atom types: 1 grains, 2 intruder, 3 floor grains.",
        "units           cgs",
        f"dimension       {D}",
        "atom_style      sphere",
        "atom_modify     map array",
        f"boundary        {boundary}",
        "newton          off",
        f"neighbor        {_g(0.2 * d)} multi",
        "comm_modify     mode multi vel yes",
        "neigh_modify    delay 0 every 1 check yes",
        f"region          box block {box}",
        "create_box      3 box",
        "",
        "# the bed: a lattice of grains, a hole on the floor for the intruder",
        f"lattice         {lattice} {_g(S)} origin {origin}",
        f"region          bed block {block(y_lo, y_lo + bed.depth * S)} units box",
        "create_atoms    1 region bed",
        f"region          hole sphere {point(bed.intruder_start)} {_g(hole)} units box",
        "delete_atoms    region hole",
        f"create_atoms    2 single {point(bed.intruder_start)} units box",
        f"variable        diameter atom {_g(d)}*(1.0+{_g(bed.polydispersity)}*(2.0*random(0.0,1.0,{bed.seed})-1.0))",
        "set             type 1 diameter v_diameter",
        f"set             type 1 density {_g(bed.rho)}",
        f"set             type 2 diameter {_g(2 * bed.r_I)}",
        f"set             type 2 density {_g(bed.rho)}",
    ]
    if bed.floor == "rough":
        lattice_floor = "origin 0.5 0.0 0.0" if D == 2 else "origin 0.5 0.5 0.0"
        lines += [
            "# rough floor: grains of diameter d on a square lattice, glued to the vibrated wall",
            f"lattice         {lattice} {_g(d)} {lattice_floor}",
            f"region          floor block {block(-0.1 * d, 0.1 * d)} units box",
            "create_atoms    3 region floor",
            f"set             type 3 diameter {_g(d)}",
            f"set             type 3 density {_g(bed.rho)}",
        ]
    lines += [
        "group           grains type 1",
        "group           intruder type 2",
        "group           floorgrains type 3",
        "group           mobile type 1 2",
        f"variable        v1 atom normal(0.0,{_g(velocity)},{bed.seed + 1})",
        f"variable        v2 atom normal(0.0,{_g(velocity)},{bed.seed + 2})",
        f"variable        v3 atom normal(0.0,{_g(velocity)},{bed.seed + 3})",
        "velocity        mobile set v_v1 v_v2 " + ("NULL" if D == 2 else "v_v3"),
        "",
        "pair_style      granular",
        f"pair_coeff      * * {coeff}",
        f"timestep        {_g(bed.dt)}",
        "fix             integrate mobile nve/sphere",
        f"fix             gravity mobile gravity {_g(bed.g)} vector {vec(-1)}",
    ]
    if bed.sides == "walls":
        lines.append(f"fix             sidex mobile wall/gran granular {coeff} xplane 0.0 {_g(W)}")
        if D == 3:
            lines.append(f"fix             sidey mobile wall/gran granular {coeff} yplane 0.0 {_g(W)}")
    lines += [
        f"fix             floor mobile wall/gran granular {coeff} {walls}",
    ]
    if D == 2:
        lines.append("fix             plane all enforce2d")
    lines += [
        "compute         intruderheight intruder reduce max " + up,
        "thermo_style    custom step time spcpu cpuremain atoms ke c_intruderheight",
        f"thermo          {thermo_every(bed)}",
        "thermo_modify   lost error flush yes",
        "",
        "# settle under gravity on the resting floor; its first steps are the rerun check's reference",
        f"group           startgrains id <= {START_GRAINS}",
        "group           start union startgrains intruder",
        f"dump            start start custom {START_EVERY} start.{run} {start_columns}",
        "dump_modify     start sort id format float %.17g",
        f"run             {START_STEPS}",
        "undump          start",
        f"run             {n_settle - START_STEPS}",
        "",
        f"# vibrate: z_floor = A sin(2 pi f t) from here on, {bed.periods} periods; frames at fixed phases",
        "unfix           floor",
    ]
    if D == 2:
        lines.append("unfix           plane")
    lines += [
        f"fix             floor mobile wall/gran granular {coeff} {walls} wiggle {up} {_g(bed.amplitude)} {_g(bed.period)}",
    ]
    if bed.floor == "rough":
        lines.append(f"fix             floormove floorgrains move wiggle {vec(_g(bed.amplitude))} {_g(bed.period)}")
    if D == 2:
        lines.append("fix             plane all enforce2d")
    lines += [
        f"dump            frames mobile custom {bed.steps_per_frame} dump.{run} {columns}",
        "dump_modify     frames sort id format float %.9g",
        f"run             {n_run}",
        "",
    ]
    return "\n".join(lines)
