"""The LAMMPS input script of one run of the paper's scene, generated from a :class:`GasBox`.

LAMMPS does the physics: ``pair_style granular`` (``hooke`` normal contacts with ``damping
coeff_restitution``; smooth grains by default), ``fix langevin`` on a dynamic group of the
grains outside r0 (the bath), ``fix recenter ... shift all`` for the free intruder (a
uniform shift: no relative motion changes) and ``fix enforce2d`` last in D = 2 (fixes act in
the order they are defined, so a force added after it would push grains out of the plane).

The packing is a lattice whose sites outside the intruder's hole are filled at random with
exactly the grains asked for (``create_atoms ... subset``), then melted by an elastic run in
the bath. The script is self-contained: ``lmp -in in.RUN`` runs it as it stands in an empty
folder and writes ``dump.RUN`` (frames: id type radius x y z vx vy vz, from the end of the
melt on) and ``start.RUN`` (the first steps of a few atoms) there; with a series asked for
(``series_every_s``), also ``series.RUN``: the free intruder's velocity and the bath's mean
velocity, instantaneous, every ``series_steps`` steps (:data:`SERIES_COLUMNS`).

The drag's runs (docs/dem-drag.md) are the scene's free intruder with a constant force
along +x (``fix addforce``, from the end of the melt on, before ``enforce2d``); a box with
neither a force nor a series writes exactly the scene's script.

Atom types: 1 grains, 2 the intruder.
"""

from __future__ import annotations

from .gas import START_STEPS, GasBox

DUMP_COLUMNS = ("id", "type", "radius", "x", "y", "z", "vx", "vy", "vz")

#: The first steps of a few grains and the intruder, dumped densely: the reference of the
#: check that a committed input reruns (chaos makes long horizons diverge between machines).
START_EVERY = 50
START_GRAINS = 40
START_COLUMNS = ("id", "type", "x", "y", "z", "vx", "vy", "vz")

#: The series' columns after LAMMPS's step: the intruder's velocity, the bath's mean velocity
#: (the grains beyond r0, the fluid's rest), D components each, and the bath's grains ``nb``
#: (the force's momentum leaves through the bath's drag: <v_bath> = F damp / (m_F <nb>)).
SERIES_COLUMNS = {2: ("vix", "viy", "vbx", "vby", "nb"), 3: ("vix", "viy", "viz", "vbx", "vby", "vbz", "nb")}

#: Tangential model of the rough-grain variant: k_t = (2/7) k_n, damping half the normal.
KT_RATIO = 2.0 / 7.0
TANGENTIAL_DAMPING = 0.5


def _g(x: float) -> str:
    """A float written so that LAMMPS reads back exactly the same double."""
    return repr(float(x))


def contact(box: GasBox, e: float) -> str:
    """pair_coeff's model arguments at restitution e."""
    normal = f"hooke {_g(box.kn)} {_g(e)} damping coeff_restitution"
    if box.friction == 0:
        return f"{normal} tangential linear_nohistory 0.0 0.0"
    return f"{normal} tangential linear_history {_g(KT_RATIO * box.kn)} {_g(TANGENTIAL_DAMPING)} {_g(box.friction)}"


def thermo_every(box: GasBox) -> int:
    """A progress line about every 0.05 s of simulated time (whole frames)."""
    return box.frame_steps * max(1, round(0.05 / box.frame_every_s))


def box_preamble(D: int, L: float, d: float, atom_types: int) -> list[str]:
    """The lines that open every periodic gas box's script: CGS units, finite-size spheres, a
    periodic cube (a square of unit thickness in D = 2) of side L, the neighbour list for grains
    of diameter d, and the simple cubic (square) lattice of the initial packing follows it."""
    zrange = f"0 {_g(L)}" if D == 3 else "-0.5 0.5"
    return [
        "units           cgs",
        f"dimension       {D}",
        "atom_style      sphere",
        "atom_modify     map array",
        "boundary        p p p",
        "newton          off",
        f"neighbor        {_g(0.3 * d)} multi",
        "comm_modify     mode multi vel yes",
        "neigh_modify    delay 0 every 1 check yes",
        f"region          box block 0 {_g(L)} 0 {_g(L)} {zrange}",
        f"create_box      {atom_types} box",
    ]


def lattice(D: int, spacing: float) -> str:
    """The initial packing's lattice: sites at the centres of cells of side ``spacing``."""
    kind, origin = ("sc", "0.5 0.5 0.5") if D == 3 else ("sq", "0.5 0.5 0.0")
    return f"lattice         {kind} {_g(spacing)} origin {origin}"


def series_lines(box: GasBox, run: str) -> list[str]:
    """The intruder's and the bath's velocities every ``series_steps`` steps, into series.RUN.

    Group functions: vcm(intruder) is the intruder's own velocity; vcm(bath) the mean velocity
    of the bath's dynamic group (every grain beyond r0 at that step; grains share one mass)."""
    names = SERIES_COLUMNS[box.D]
    lines = []
    for name in names[:-1]:
        group = "intruder" if name[1] == "i" else "bath"
        lines.append(f"variable        {name} equal vcm({group},{name[2]})")
    lines.append("variable        nb equal count(bath)")
    k = box.series_steps
    lines.append(f"fix             series all ave/time {k} 1 {k} {' '.join('v_' + n for n in names)} "
                 f"file series.{run} format \" %.10g\"")
    return lines


def render(box: GasBox, run: str, block: str = "dem_scene") -> str:
    """The LAMMPS input script of run ``run`` (its dump and log carry the same name), generated
    from the config's block ``block``."""
    D, L, c = box.D, box.box_cm, box.box_cm / 2.0
    centre = f"{_g(c)} {_g(c)} {_g(c)}" if D == 3 else f"{_g(c)} {_g(c)} 0.0"
    recenter = "INIT INIT INIT" if D == 3 else "INIT INIT NULL"
    mobile = "grains intruder" if box.intruder == "free" else "grains"
    T, damp = _g(box.T_set_K), _g(box.thermostat_damp_s)
    zero = "yes" if box.thermostat_zero else "no"
    case = {"free": "case 1, free intruder", "held": "case 1, intruder held at the centre",
            "none": "case 2, no intruder (its hole filled with grains)"}[box.intruder]
    lines = [
        f"# brazilnut DEM run {run}: the paper's scene (Fig. 1) in D = {D}, {case}",
        f"#   phi = {box.phi:g} (r_I = {box.r_I:.6g} cm), r0 = {box.r0:.6g} cm, e = {box.e:g}, "
        f"nu = {box.nu_box:.6g} ({box.n_grains} grains; asked {box.nu:g}), box {L:.6g} cm",
        f"#   kn = {box.kn:g} dyn/cm, friction = {box.friction:g}, r_F = {box.r_F:g} cm, rho = {box.rho:g} g/cm^3, "
        f"T_set = {box.T_set_erg:g} erg, bath damp = {box.thermostat_damp_s:g} s, zero {zero}",
        f"#   dt = {box.dt:.6g} s = {box.dt / box.contact_time:.4g} t_c, melt {box.melt_s:g} s (elastic), "
        f"then {box.sim_time_s:g} s; frames every {box.frame_every_s:g} s; seed {box.seed}",
    ]
    if box.force_dyn != 0 or box.series_every_s is not None:
        series = (f"the intruder's and the bath's velocities every {box.series_steps} steps"
                  if box.series_every_s is not None else "no series")
        lines.append(f"#   force on the intruder {box.force_dyn:g} dyn along +x from the end of the melt; {series}")
    lines += [
        f"# Generated by brazilnut.dem.gas_input from config/config.yaml (block {block}:); runs as it stands:",
        f"#   lmp -in in.{run}      (writes dump.{run} and start.{run} here)" if box.series_every_s is None else
        f"#   lmp -in in.{run}      (writes dump.{run}, start.{run} and series.{run} here)",
        "# CGS units (LAMMPS's temperatures in K: T [erg] = 1.3806504e-16 T [K]). Atom types: 1 grains, 2 intruder.",
        *box_preamble(D, L, box.d, 2),
        "",
        "# the packing: exactly the grains asked for, on random sites of a lattice outside the hole",
        lattice(D, box.lattice_spacing),
    ]
    if box.has_intruder:
        lines += [
            f"region          avail sphere {centre} {_g(box.hole_radius)} side out units box",
            f"create_atoms    1 region avail subset {box.n_grains} {box.seed}",
            f"create_atoms    2 single {centre} units box",
        ]
    else:
        lines.append(f"create_atoms    1 box subset {box.n_grains} {box.seed}")
    lines += [
        f"set             type 1 diameter {_g(box.d)}",
        f"set             type 1 density {_g(box.rho)}",
        f"set             type 2 diameter {_g(2 * box.r_I)}",
        f"set             type 2 density {_g(box.rho)}",
        "group           grains type 1",
        "group           intruder type 2",
        f"group           mobile type {'1 2' if box.intruder == 'free' else '1'}",
        f"velocity        grains create {T} {box.seed + 1} dist gaussian mom yes",
        "",
        "pair_style      granular",
        f"pair_coeff      * * {contact(box, 1.0)}",
        f"timestep        {_g(box.dt)}",
        "fix             integrate mobile nve/sphere",
    ]
    if box.intruder == "free":
        lines.append(f"fix             centre intruder recenter {recenter} shift all units box")
    lines += [
        "compute         tgrains grains temp",
        "thermo_style    custom step time spcpu cpuremain atoms c_tgrains",
        f"thermo          {thermo_every(box)}",
        "thermo_modify   lost error flush yes",
        "",
        f"# melt: elastic contacts, every grain in the bath, {box.melt_s:g} s; its first steps are the rerun check's reference",
        f"fix             melt grains langevin {T} {T} {damp} {box.seed + 2} zero {zero}",
    ]
    if D == 2:
        lines.append("fix             plane all enforce2d")
    lines += [
        f"group           startgrains id <= {START_GRAINS}",
        "group           start union startgrains intruder",
        f"dump            start start custom {START_EVERY} start.{run} {' '.join(START_COLUMNS)}",
        "dump_modify     start sort id format float %.17g",
        f"run             {START_STEPS}",
        "undump          start",
        f"run             {box.melt_steps - START_STEPS}",
        "",
        f"# the scene: restitution e = {box.e:g}, the bath only beyond r0 = {box.r0:.6g} cm of the centre",
        "unfix           melt",
    ]
    if D == 2:
        lines.append("unfix           plane")
    lines += [
        f"pair_coeff      * * {contact(box, box.e)}",
        f"region          core sphere {centre} {_g(box.r0)} side out units box",
        "group           bath dynamic grains region core every 1",
        f"fix             bath bath langevin {T} {T} {damp} {box.seed + 3} zero {zero}",
    ]
    if box.force_dyn != 0:
        lines.append(f"fix             push intruder addforce {_g(box.force_dyn)} 0.0 0.0")
    if D == 2:
        lines.append("fix             plane all enforce2d")
    lines += [
        f"dump            frames all custom {box.frame_steps} dump.{run} {' '.join(DUMP_COLUMNS)}",
        "dump_modify     frames sort id format float %.9g",
        *(series_lines(box, run) if box.series_every_s is not None else []),
        f"run             {box.run_steps}",
        "",
    ]
    return "\n".join(lines)
