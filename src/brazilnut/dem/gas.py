"""The paper's own scene (Fig. 1) in the DEM: a homogeneous granular gas around an intruder.

CGS units, as everywhere in brazilnut. A periodic box with no gravity, no wall and no drive
holds grains of radius r_F at solid fraction nu. The grains farther than r0 from the box
centre are thermostatted to T_set (a Langevin bath); inside the sphere (circle in D = 2)
of radius r0 nothing acts but the grains' own inelastic collisions, so the region r < r0
is the region of Fig. 1 held at a temperature T0 on its boundary. Case 1 has one intruder
of radius r_I = phi r_F at the centre (``free``: integrated and kept at the centre by a
uniform shift of every atom; ``held``: not integrated); case 2 (``none``) has no intruder,
its hole filled with grains at the same nu.

Grains are spheres in both D (the library's convention, m_I = phi^3 m_F); in D = 2 they
move in a plane and their packing fraction is that of their discs of radius r_F.

r0 is the paper's r0 = 2 r_I, except for phi = 1, whose 2 r_I = 2 r_F is the contact
distance and leaves no shell for a grain: there r0 = 4 r_I (docs/dem-scene.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .bed import stable_timestep_fraction

#: LAMMPS's own Boltzmann constant in its cgs units [erg/K] (LAMMPS's update.cpp), with
#: which its temperatures in kelvin are converted: T [erg] = K_B_LAMMPS T [K].
K_B_LAMMPS = 1.3806504e-16

INTRUDERS = ("free", "held", "none")

#: Keys of a box that only the drag's runs set (docs/dem-drag.md): the scene's leave them at
#: their defaults, no force and no series, and its tables do not carry them.
DRAG_KEYS = ("force_dyn", "series_every_s")

#: The first steps of every run are dumped densely (the rerun check's reference): the melt must be longer.
START_STEPS = 400

#: Lattice spacing of the initial packing in grain diameters (>= 1: no grain overlaps).
LATTICE_CLEARANCE = 1.01


def grain_measure(r: float, D: int) -> float:
    """Area of a disc (D = 2) or volume of a ball (D = 3) of radius r: a grain's share of nu."""
    return math.pi * r**2 if D == 2 else 4.0 / 3.0 * math.pi * r**3


def grain_mass(r_F: float, rho: float) -> float:
    """Mass of a grain, a sphere in both D: (4 pi / 3) rho r_F^3 [g]."""
    return 4.0 / 3.0 * math.pi * rho * r_F**3


def binary_contact_time(m_F: float, kn: float, e: float) -> float:
    """Duration of a linear spring-dashpot contact of two grains of mass m_F at restitution e,
    sqrt(m_F / (2 kn)) sqrt(pi^2 + ln^2 e) [s] (reduced mass m_F / 2)."""
    return math.sqrt(m_F / 2.0 / kn) * math.sqrt(math.pi**2 + math.log(e) ** 2)


def check_numbers(what: str, obj, numbers=(), optional=(), integers=()) -> None:
    """Refuse, with one line naming the key, a field of ``obj`` that is not a finite number
    (``optional``: or None) or, for ``integers``, not an int (bool is neither)."""
    for key in numbers:
        value = getattr(obj, key)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ValueError(f"{what}: {key} = {value!r} is not a finite number")
    for key in optional:
        value = getattr(obj, key)
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                  or not math.isfinite(value)):
            raise ValueError(f"{what}: {key} = {value!r} is not a finite number (or null)")
    for key in integers:
        value = getattr(obj, key)
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{what}: {key} = {value!r} is not an integer")


@dataclass(frozen=True)
class GasBox:
    """One run of the paper's scene. See config/config.yaml, block ``dem_scene:``.

    Parameters
    ----------
    D : 2 or 3
    phi : >= 1
        Size ratio r_I / r_F (also for ``intruder = "none"``: the case-1 runs it serves).
    e : 0 < e <= 1
        Normal restitution coefficient of every contact (``damping coeff_restitution``).
    nu : solid fraction asked for (area fraction of the discs in D = 2).
    intruder : "free", "held" or "none" (case 2).
    seed : positive int
    kn : dyn/cm, normal stiffness of the linear contact.
    friction : >= 0, Coulomb coefficient (0: smooth grains, the kinetic theory's).
    r_F, rho : cm, g/cm^3.
    T_set_erg : erg, the bath's temperature.
    thermostat_damp_s : s, the Langevin bath's velocity relaxation time.
    thermostat_zero : the bath's random forces summed to zero each step (LAMMPS's ``zero yes``).
        Off by default: with it the box's centre-of-mass motion feels the bath's drag and no
        noise, so it freezes, and a heavy intruder, which carries a large share of the box's
        mass, loses that share of its temperature (equipartition fails by about M_I / M_box).
    margin : grain diameters between r0 and the nearest box face (>= 3).
    box_d : box side in grain diameters, or None for the smallest box with the margin.
    r0_ratio : r0 / r_I, or None for the paper's 2 (4 at phi = 1).
    dt_fraction : timestep in binary contact times of two grains.
    melt_s : s, the elastic melt of the initial lattice (every grain in the bath).
    sim_time_s : s, inelastic time simulated after the melt.
    measured_from_s : s, measured from this time on (counted from the input's first step).
    frame_every_s : s, simulated time between two frames.
    force_dyn : dyn, a constant force along +x on the free intruder from the end of the melt on
        (LAMMPS's ``fix addforce``; the drag's measurement, docs/dem-drag.md). 0: none (the scene's).
    series_every_s : s between two samples of the free intruder's velocity and the bath's mean
        velocity (instantaneous values, written from the end of the melt on), or None for none
        (the scene's). The drag's velocity statistics need it well below m_I / zeta.
    """

    D: int
    phi: float
    e: float
    nu: float
    intruder: str
    seed: int
    kn: float = 1.0e7
    friction: float = 0.0
    r_F: float = 0.1
    rho: float = 2.7
    T_set_erg: float = 100.0
    thermostat_damp_s: float = 0.002
    thermostat_zero: bool = False
    margin: float = 3.0
    box_d: float | None = None
    r0_ratio: float | None = None
    dt_fraction: float = 0.05
    melt_s: float = 0.05
    sim_time_s: float = 1.3
    measured_from_s: float = 0.3
    frame_every_s: float = 0.004
    force_dyn: float = 0.0
    series_every_s: float | None = None

    def __post_init__(self):
        def refuse(key, value, allowed):
            raise ValueError(f"DEM scene: {key} = {value!r} is outside the allowed range ({allowed})")

        check_numbers("DEM scene", self,
                      numbers=("phi", "e", "nu", "kn", "friction", "r_F", "rho", "T_set_erg", "thermostat_damp_s",
                               "margin", "dt_fraction", "melt_s", "sim_time_s", "measured_from_s", "frame_every_s",
                               "force_dyn"),
                      optional=("box_d", "r0_ratio", "series_every_s"))
        if not isinstance(self.thermostat_zero, bool):
            raise ValueError(f"DEM scene: thermostat_zero = {self.thermostat_zero!r} is not true or false")
        check_numbers("DEM scene", self, integers=("D", "seed"))
        if self.D not in (2, 3):
            refuse("D", self.D, "2 or 3")
        if self.phi < 1:
            refuse("phi", self.phi, "an intruder at least as large as a grain: 1 <= phi")
        if not 0 < self.e <= 1:
            refuse("e", self.e, "restitution coefficient: 0 < e <= 1")
        if self.intruder not in INTRUDERS:
            refuse("intruder", self.intruder, "one of " + ", ".join(INTRUDERS))
        if self.seed <= 0:
            refuse("seed", self.seed, "a positive integer")
        for key in ("kn", "r_F", "rho", "T_set_erg", "thermostat_damp_s", "sim_time_s", "frame_every_s", "melt_s"):
            if getattr(self, key) <= 0:
                refuse(key, getattr(self, key), f"0 < {key} < inf")
        if self.friction < 0:
            refuse("friction", self.friction, "0 <= friction < inf")
        if self.margin < 3:
            refuse("margin", self.margin, "at least 3 grain diameters between r0 and the box: margin >= 3")
        if self.r0_ratio is not None and self.r0_ratio * self.phi <= self.phi + 1:
            refuse("r0_ratio", self.r0_ratio, f"r0 beyond the contact distance r_I + r_F: r0_ratio > {1 + 1 / self.phi:g}")
        limit = stable_timestep_fraction(self.e)
        if not 0 < self.dt_fraction < limit:
            refuse("dt_fraction", self.dt_fraction,
                   f"0 < dt_fraction < {limit:.3g}, the stable limit of velocity Verlet on the contact time")
        if not 0 <= self.measured_from_s < self.melt_s + self.sim_time_s:
            refuse("measured_from_s", self.measured_from_s,
                   f"0 <= measured_from_s < melt_s + sim_time_s = {self.melt_s + self.sim_time_s:g} s")
        if self.measured_from_s < self.melt_s:
            refuse("measured_from_s", self.measured_from_s, f"after the elastic melt: measured_from_s >= melt_s = {self.melt_s:g} s")
        if self.thermostat_damp_s >= self.sim_time_s:
            refuse("thermostat_damp_s", self.thermostat_damp_s,
                   f"a bath coupling time shorter than the run: thermostat_damp_s < sim_time_s = {self.sim_time_s:g} s")
        if self.melt_steps <= START_STEPS:
            refuse("melt_s", self.melt_s, f"longer than the {START_STEPS} densely dumped first steps, "
                   f"{START_STEPS * self.dt:.3g} s")
        if self.frame_every_s < self.dt:
            refuse("frame_every_s", self.frame_every_s, f"at least one timestep, {self.dt:.3g} s")
        if self.force_dyn != 0 and self.intruder != "free":
            refuse("force_dyn", self.force_dyn, f"a force acts on a free intruder only (intruder = {self.intruder!r}): "
                   "force_dyn = 0")
        if self.series_every_s is not None:
            if self.intruder != "free":
                refuse("series_every_s", self.series_every_s,
                       f"the series samples a free intruder (intruder = {self.intruder!r}): null")
            if not self.dt <= self.series_every_s <= self.frame_every_s * (1 + 1e-12):
                refuse("series_every_s", self.series_every_s,
                       f"between one timestep, {self.dt:.3g} s, and one frame, {self.frame_every_s:g} s")
        half = self.box_cm / 2.0
        if self.r0 + self.margin * self.d > half * (1 + 1e-12):
            refuse("box_d", self.box_d, f"r0 + margin = {self.r0 + self.margin * self.d:.4g} cm must not pass half "
                   f"the box, {half:.4g} cm: box_d >= {2 * (self.r0 / self.d + self.margin):.4g}")
        if self.n_grains > self.lattice_sites_available:
            refuse("nu", self.nu, f"the initial lattice holds at most {self.lattice_sites_available} grains here, "
                   f"nu <= {self.lattice_sites_available * self.grain_measure / self.free_measure:.4g}")
        if self.n_grains < 2:
            refuse("nu", self.nu, "at least two grains in the box")

    # -- grains and geometry ------------------------------------------------------------
    @property
    def d(self) -> float:
        """Grain diameter 2 r_F [cm]."""
        return 2.0 * self.r_F

    @property
    def r_I(self) -> float:
        """Intruder radius phi r_F [cm] (the case-1 runs' for intruder = "none")."""
        return self.phi * self.r_F

    @property
    def r0_over_rI(self) -> float:
        """r0 / r_I: as given, or the paper's 2 (4 at phi = 1, see the module docstring)."""
        if self.r0_ratio is not None:
            return float(self.r0_ratio)
        return 4.0 if self.phi == 1 else 2.0

    @property
    def r0(self) -> float:
        """Radius of the unthermostatted region of Fig. 1 [cm]."""
        return self.r0_over_rI * self.r_I

    @property
    def box_cm(self) -> float:
        """Side of the periodic box [cm]."""
        if self.box_d is not None:
            return self.box_d * self.d
        return 2.0 * (self.r0 + self.margin * self.d)

    @property
    def has_intruder(self) -> bool:
        return self.intruder != "none"

    @property
    def grain_measure(self) -> float:
        return grain_measure(self.r_F, self.D)

    @property
    def free_measure(self) -> float:
        """Area or volume of the box left to the grains (the box less the intruder's)."""
        taken = grain_measure(self.r_I, self.D) if self.has_intruder else 0.0
        return self.box_cm**self.D - taken

    @property
    def n_grains(self) -> int:
        """Grains in the box: nu times the free area or volume, to the nearest grain."""
        return int(round(self.nu * self.free_measure / self.grain_measure))

    @property
    def nu_box(self) -> float:
        """The solid fraction the box reaches with its whole number of grains."""
        return self.n_grains * self.grain_measure / self.free_measure

    @property
    def lattice_per_side(self) -> int:
        """Lattice sites per box side: spacing >= LATTICE_CLEARANCE d and a divisor of the box."""
        return math.floor(self.box_cm / (LATTICE_CLEARANCE * self.d))

    @property
    def lattice_spacing(self) -> float:
        return self.box_cm / self.lattice_per_side

    @property
    def hole_radius(self) -> float:
        """No lattice site within this distance of the centre (the intruder, with clearance)."""
        return self.r_I + self.r_F + 0.01 * self.d if self.has_intruder else 0.0

    @property
    def lattice_sites_available(self) -> int:
        """Sites of the lattice outside the hole: the most grains the initial packing holds."""
        k, a, c = self.lattice_per_side, self.lattice_spacing, self.box_cm / 2.0
        coords = [(i + 0.5) * a - c for i in range(k)]
        if not self.has_intruder:
            return k**self.D
        h2 = self.hole_radius**2
        if self.D == 2:
            return sum(1 for x in coords for y in coords if x * x + y * y >= h2)
        return sum(1 for x in coords for y in coords for z in coords if x * x + y * y + z * z >= h2)

    @property
    def m_F(self) -> float:
        """Grain mass, a sphere in both D: (4 pi / 3) rho r_F^3 [g]."""
        return grain_mass(self.r_F, self.rho)

    @property
    def m_I(self) -> float:
        return self.phi**3 * self.m_F

    # -- contact, time step, bath -------------------------------------------------------
    @property
    def contact_time(self) -> float:
        """Binary contact time of two grains, sqrt(m_F / (2 kn)) sqrt(pi^2 + ln^2 e) [s]."""
        return binary_contact_time(self.m_F, self.kn, self.e)

    @property
    def frame_steps(self) -> int:
        """Steps between two frames: whole, with dt at most dt_fraction t_c."""
        return max(1, math.ceil(self.frame_every_s / (self.dt_fraction * self.contact_time) - 1e-9))

    @property
    def dt(self) -> float:
        """The timestep [s]: frame_every_s split into whole steps."""
        return self.frame_every_s / self.frame_steps if self.frame_every_s > 0 else math.nan

    @property
    def melt_steps(self) -> int:
        return self.frame_steps * math.ceil(self.melt_s / self.frame_every_s - 1e-9)

    @property
    def run_steps(self) -> int:
        return self.frame_steps * math.ceil(self.sim_time_s / self.frame_every_s - 1e-9)

    @property
    def series_steps(self) -> int:
        """Steps between two samples of the intruder's series: series_every_s in whole steps (>= 1)."""
        if self.series_every_s is None:
            return 0
        return max(1, round(self.series_every_s / self.dt))

    @property
    def T_set_K(self) -> float:
        """The bath's temperature in LAMMPS's cgs kelvin."""
        return self.T_set_erg / K_B_LAMMPS

    @property
    def thermal_speed(self) -> float:
        """sqrt(T_set / m_F) [cm/s], one velocity component's spread in the bath."""
        return math.sqrt(self.T_set_erg / self.m_F)

    @property
    def overlap_fraction(self) -> float:
        """Typical peak overlap of a contact at the thermal speed, in grain diameters:
        v sqrt(m_eff / kn) / d, the softness the kn convergence study varies."""
        return self.thermal_speed * math.sqrt(self.m_F / 2.0 / self.kn) / self.d
