"""The LAMMPS input script of one run of the bed under gravity, generated from a :class:`GravityBed`.

LAMMPS does the physics: ``pair_style granular`` (``hooke`` normal contacts with ``damping
coeff_restitution``, smooth grains), ``fix gravity``, ``fix wall/gran`` for the floor (with
``wiggle`` in the vibrated drive; the intruder's own, stiffer, floor), ``fix wall/reflect`` for
the ceiling, ``fix langevin`` on the grains only for the bath, ``fix setforce`` / ``velocity``
to hold and carry the intruder, ``fix addforce`` for the friction run, and ``fix enforce2d``
last in D = 2 (fixes act in the order they are defined, so every fix added later is followed
by enforce2d again).

The script is self-contained: ``lmp -in in.RUN`` runs it as it stands in an empty folder and
writes there

- ``traj.RUN``: every frame, the intruder's height, vertical and horizontal velocity, and the
  grains' mean height (``fix ave/time``, instantaneous values);
- ``dump.RUN`` (steady runs, from the warm-up's end): every frame, each atom's id, type,
  height, velocity and its share of the pair (contact) stress (``compute stress/atom ... pair``);
- ``fhist.RUN`` and ``zhist.RUN`` (steady runs): per chunk, the grains' vertical contact force
  on the intruder summed in bins of the intruder's height, and the samples per bin (``compute
  group/group`` sampled every ``force_every`` steps into ``fix ave/histo/weight``): LAMMPS's own
  time-averaged contact force against height;
- ``floor.RUN`` (steady runs): per chunk, the mean vertical force of the floor on the intruder
  (the floor's own contact record, ``fix wall/gran ... contacts``, sampled as the histograms
  are) and of the grains on it, and the fractions of the samples in which grains and the floor
  touch it.

``compute group/group`` evaluates the grains' force at the end of a step, with the velocities of
its end where the pair style used those of its middle: its dashpot part differs by about
zeta omega_0 dt (0.6 % of the force at the default e and dt), far below the errors it is
compared with.
- ``start.RUN``: the first steps of a few atoms (the rerun check's reference).

Atom types: 1 grains, 2 the intruder.
"""

from __future__ import annotations

from .gas import START_STEPS
from .gas_input import START_EVERY, START_GRAINS, _g
from .gravity import GravityBed

#: Columns of the gas's frames (D = 2: y is the height; D = 3: z). ``s_h`` is the horizontal
#: diagonal pair stress (summed over the horizontal axes in D = 3), ``s_z`` the vertical.
DUMP_COLUMNS = {2: ("id", "type", "y", "vx", "vy", "c_st[1]", "c_st[2]"),
                3: ("id", "type", "z", "vx", "vy", "vz", "c_st[1]", "c_st[2]", "c_st[3]")}
START_COLUMNS = {2: ("id", "type", "x", "y", "vx", "vy"), 3: ("id", "type", "x", "y", "z", "vx", "vy", "vz")}
#: Columns of traj.RUN after LAMMPS's step: intruder height, v_z, v_x (and v_y in D = 3), grains' mean height.
TRAJ_COLUMNS = {2: ("z_I", "v_z", "v_x", "z_F"), 3: ("z_I", "v_z", "v_x", "v_y", "z_F")}
def contact(kn: float, e: float) -> str:
    """The granular model's arguments: Hookean normal contact at restitution e, no friction."""
    return f"hooke {_g(kn)} {_g(e)} damping coeff_restitution tangential linear_nohistory 0.0 0.0"


def render(bed: GravityBed, run: str) -> str:
    """The LAMMPS input script of run ``run`` (its outputs carry the same name)."""
    D, W = bed.D, bed.width
    up, vec = ("y", "0.0 -1.0 0.0") if D == 2 else ("z", "0.0 0.0 -1.0")
    lines: list[str] = []
    fixes_after_plane = D == 2

    def add(*more):
        lines.extend(more)

    def fix(*more):
        """Fixes added during the run: enforce2d again after them, so it stays last."""
        if fixes_after_plane:
            add("unfix           plane")
        add(*more)
        if fixes_after_plane:
            add("fix             plane all enforce2d")

    def point(x, height):
        return f"{_g(x)} {_g(height)} 0.0" if D == 2 else f"{_g(x)} {_g(x)} {_g(height)}"

    def velocity(vertical: str) -> str:
        v = f"0.0 {vertical} NULL" if D == 2 else f"0.0 0.0 {vertical}"
        return f"velocity        intruder set {v} units box"

    def hold_vertical() -> str:
        return "fix             hold intruder setforce NULL 0.0 NULL" if D == 2 else \
            "fix             hold intruder setforce NULL NULL 0.0"

    mode = {"steady": "the intruder free", "release": f"{bed.releases} releases from {bed.hold_height:.6g} cm",
            "friction": f"friction at {bed.hold_height:.6g} cm, push {bed.push_g:g} m_I g"}[bed.mode]
    drive = (f"Langevin bath on the grains at T = {bed.T_bath_erg:g} erg, damp {bed.bath_damp_s:g} s, over a static floor"
             if bed.drive == "bath" else
             f"floor vibrated at Gamma = {bed.Gamma:g}, f = {bed.f_hz:g} Hz (A = {bed.amplitude:.6g} cm), no bath")
    zlo, zhi = _g(bed.box_bottom), _g(bed.ceiling)
    region = f"0 {_g(W)} {zlo} {zhi} -0.5 0.5" if D == 2 else f"0 {_g(W)} 0 {_g(W)} {zlo} {zhi}"
    fill = (f"0 {_g(W)} {_g(bed.fill_bottom - 0.5 * bed.lattice_spacing)} {_g(bed.fill_top)} -0.5 0.5" if D == 2 else
            f"0 {_g(W)} 0 {_g(W)} {_g(bed.fill_bottom - 0.5 * bed.lattice_spacing)} {_g(bed.fill_top)}")
    a = bed.lattice_spacing
    origin_up = (bed.fill_bottom / a) % 1.0
    lattice = (f"lattice         sq {_g(a)} origin 0.5 {_g(origin_up)} 0.0" if D == 2 else
               f"lattice         sc {_g(a)} origin 0.5 0.5 {_g(origin_up)}")
    centre = point(W / 2.0, bed.hold_height)
    T = _g(bed.T_bath_K)
    add(
        f"# brazilnut DEM run {run}: a bed under gravity in D = {D}, {mode}",
        f"#   {drive}",
        f"#   phi = {bed.phi:g} (r_I = {bed.r_I:.6g} cm), s = {bed.s:g} (m_I = {bed.m_I:.6g} g), e = {bed.e:g}, "
        f"{bed.n_grains} grains of r_F = {bed.r_F:g} cm, rho = {bed.rho:g} g/cm^3, g = {bed.g:g} cm/s^2",
        f"#   box {W:.6g} cm wide, ceiling {bed.ceiling:.6g} cm; kn = {bed.kn:g} dyn/cm (intruder-floor "
        f"{bed.kn_intruder_floor:.6g}); dt = {bed.dt:.6g} s = {bed.dt / bed.contact_time:.4g} t_c; seed {bed.seed}",
        f"#   warm-up {bed.warmup_steps * bed.dt:.6g} s, {bed.total_s:.6g} s in all; frames every {bed.frame_every_s:g} s",
        "# Generated by brazilnut.dem.gravity_input from config/config.yaml (block dem_gravity:); runs as it stands:",
        f"#   lmp -in in.{run}      (writes traj.{run}, start.{run} and, steady runs, dump.{run}, fhist.{run}, zhist.{run}, floor.{run})",
        "# CGS units (LAMMPS's temperatures in K: T [erg] = 1.3806504e-16 T [K]). Atom types: 1 grains, 2 intruder.",
        "units           cgs",
        f"dimension       {D}",
        "atom_style      sphere",
        "atom_modify     map array",
        f"boundary        {'p f p' if D == 2 else 'p p f'}",
        "newton          off",
        f"neighbor        {_g(0.3 * bed.d)} multi",
        "comm_modify     mode multi vel yes",
        "neigh_modify    delay 0 every 1 check yes",
        f"region          box block {region}",
        "create_box      2 box",
        "",
        "# the packing: the grains on random sites of a loose lattice, the intruder's hole left free",
        lattice,
        f"region          layer block {fill} units box",
        f"region          clear sphere {centre} {_g(bed.hole_radius)} side out units box",
        "region          avail intersect 2 layer clear",
        f"create_atoms    1 region avail subset {bed.n_grains} {bed.seed}",
        f"create_atoms    2 single {centre} units box",
        f"set             type 1 diameter {_g(bed.d)}",
        f"set             type 1 density {_g(bed.rho)}",
        f"set             type 2 diameter {_g(2 * bed.r_I)}",
        f"set             type 2 density {_g(bed.s * bed.rho)}",
        "group           grains type 1",
        "group           intruder type 2",
        f"velocity        grains create {T} {bed.seed + 1} dist gaussian mom yes",
        "",
        "pair_style      granular",
        f"pair_coeff      * * {contact(bed.kn, bed.e)}",
        f"timestep        {_g(bed.dt)}",
        "fix             integrate all nve/sphere",
        f"fix             gravity all gravity {_g(bed.g)} vector {vec}",
    )
    wiggle = f" wiggle {up} {_g(bed.amplitude)} {_g(bed.period)}" if bed.drive == "vibrated" else ""
    add(
        f"fix             floor grains wall/gran granular {contact(bed.kn, bed.e)} {up}plane 0.0 NULL{wiggle}",
        f"fix             floorI intruder wall/gran granular {contact(bed.kn_intruder_floor, bed.e)} {up}plane 0.0 NULL{wiggle} "
        "contacts",
        f"fix             ceiling all wall/reflect {up}hi EDGE",
    )
    if bed.drive == "bath":
        add(f"fix             bath grains langevin {T} {T} {_g(bed.bath_damp_s)} {bed.seed + 2} zero no")
    if bed.mode == "release":
        add("fix             hold intruder setforce 0.0 0.0 0.0")
    elif bed.mode == "friction":
        add(hold_vertical(), f"fix             push intruder addforce {_g(bed.push_force)} 0.0 0.0")
        if bed.drive == "vibrated":
            add(f"fix             counter grains addforce {_g(-bed.push_force / bed.n_grains)} 0.0 0.0")
    if D == 2:
        add("fix             plane all enforce2d")
    traj = ["v_zI", "v_vzI", "v_vxI"] + (["v_vyI"] if D == 3 else []) + ["v_zF"]
    add(
        f"variable        zI equal xcm(intruder,{up})",
        f"variable        vzI equal vcm(intruder,{up})",
        "variable        vxI equal vcm(intruder,x)",
        "variable        vyI equal vcm(intruder,y)",
        f"variable        zF equal xcm(grains,{up})",
        "compute         tgrains grains temp",
    )
    if D == 2:  # every atom must stay in the plane: enforce2d comes last (the thermo lines show it)
        add("compute         vzlo all reduce min vz",
            "compute         vzhi all reduce max vz",
            "variable        plane equal abs(bound(all,zmin))+abs(bound(all,zmax))+abs(c_vzlo)+abs(c_vzhi)")
    add(
        f"thermo_style    custom step time spcpu cpuremain atoms c_tgrains v_zI v_zF{' v_plane' if D == 2 else ''}",
        f"thermo          {bed.chunk_steps}",
        "thermo_modify   lost error flush yes",
        f"fix             traj all ave/time {bed.frame_steps} 1 {bed.frame_steps} {' '.join(traj)} file traj.{run} format \" %.10g\"",
        "",
        f"# warm-up, {bed.warmup_steps * bed.dt:.6g} s; its first steps are the rerun check's reference",
        f"group           startgrains id <= {START_GRAINS}",
        "group           start union startgrains intruder",
        f"dump            start start custom {START_EVERY} start.{run} {' '.join(START_COLUMNS[D])}",
        "dump_modify     start sort id format float %.17g",
        f"run             {START_STEPS}",
        "undump          start",
        f"run             {bed.warmup_steps - START_STEPS}",
        "",
    )
    if bed.mode == "steady":
        edges = bed.height_edges
        n, lo, hi = len(edges) - 1, _g(edges[0]), _g(edges[-1])
        every, chunk = bed.force_every, bed.chunk_steps
        add(
            "# the measured part: the gas's frames, and the grains' contact force on the intruder against its height",
            "compute         st all stress/atom NULL pair",
            "compute         fc intruder group/group grains pair yes",
            f"variable        fcI equal c_fc[{2 if D == 2 else 3}]",
            f"fix             fhist all ave/histo/weight {every} {chunk // every} {chunk} {lo} {hi} {n} "
            f"v_zI v_fcI mode scalar ave one file fhist.{run}",
            f"fix             zhist all ave/histo {every} {chunk // every} {chunk} {lo} {hi} {n} "
            f"v_zI mode scalar ave one file zhist.{run}",
            f"compute         floorc intruder reduce sum f_floorI[1] f_floorI[{2 + D - 1}]",
            "variable        floorI equal c_floorc[2]",
            f"variable        grainsI equal ({'+'.join(f'abs(c_fc[{k}])' for k in range(1, D + 1))})>0",
            "variable        touchI equal c_floorc[1]",
            f"fix             floorforce all ave/time {every} {chunk // every} {chunk} v_floorI v_fcI v_grainsI v_touchI "
            f"file floor.{run}",
            f"dump            frames all custom {bed.frame_steps} dump.{run} {' '.join(DUMP_COLUMNS[D])}",
            "dump_modify     frames sort id format float %.9g",
            f"run             {bed.run_steps}",
            "",
        )
    elif bed.mode == "friction":
        add(f"# the measured part: the intruder pushed sideways at a fixed height, {bed.run_steps * bed.dt:.6g} s",
            f"run             {bed.run_steps}", "")
    else:
        hold = _g(bed.hold_height)
        back = _g(bed.return_steps * bed.dt)
        for k in range(bed.releases):
            add(f"# release {k + 1} of {bed.releases}",
                "unfix           hold",
                f"run             {bed.release_steps}")
            if k == bed.releases - 1:
                break
            add(f"variable        back equal ({hold}-v_zI)/{back}")
            fix("fix             hold intruder setforce 0.0 0.0 0.0")
            add(velocity("v_back"),
                f"run             {bed.return_steps}",
                velocity("0.0"))
            if bed.rest_steps:
                add(f"run             {bed.rest_steps}")
        add("")
    return "\n".join(lines)
