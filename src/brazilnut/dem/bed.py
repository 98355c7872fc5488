"""A vibrated bed for the discrete-element (DEM) measurement: grains, intruder, container, drive.

CGS units, as everywhere in brazilnut: cm, g, s, erg, dyn. Grains are spheres in both
D = 2 and D = 3 (the library's convention, Sec. II of the paper and docs/library.md's
conventions): mass (pi/6) rho d^3 and moment of inertia m d^2 / 10 also in a 2D bed,
where they move in a plane. The vertical axis is y in D = 2 and z in D = 3.

The bed is the scene of one LAMMPS run: a rough (or flat) floor vibrated sinusoidally,
z_floor(t) = A sin(2 pi f t), A = Gamma g / (2 pi f)^2, a layer of small grains of mean
diameter d = 2 r_F, and one intruder of radius r_I = phi r_F starting on the floor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: What each key may be; the error messages quote these.
CONTACT_MODELS = ("hooke",)
TANGENTIAL_MODELS = ("linear_history", "linear_nohistory")
SIDES = ("periodic", "walls")
FLOORS = ("rough", "flat")

G_EARTH = 981.0  # cm/s^2


def stable_timestep_fraction(e: float) -> float:
    """Largest stable dt / t_c of velocity Verlet for a linear spring-dashpot contact.

    The undamped contact oscillates at omega0 = sqrt(k/m_eff) and velocity Verlet is stable
    for omega0 dt < 2; with t_c = sqrt(m_eff/k) sqrt(pi^2 + ln^2 e) that is
    dt / t_c < 2 / sqrt(pi^2 + ln^2 e) (about 0.64).
    """
    return 2.0 / math.sqrt(math.pi**2 + math.log(e) ** 2)


@dataclass(frozen=True)
class Bed:
    """One DEM scene. Every key is required; see config/config.yaml, block ``dem:``.

    Parameters
    ----------
    D : 2 or 3
        Dimension of the bed (grains move in a plane in D = 2).
    e : 0 < e <= 1
        Normal restitution coefficient, grain-grain, grain-intruder and grain-wall.
    kn : dyn/cm
        Normal spring stiffness of the linear (``hooke``) contact.
    friction : >= 0
        Coulomb friction coefficient of the tangential contact.
    r_F : cm
        Mean radius of the small grains.
    rho : g/cm^3
        Material density of grains and intruder.
    polydispersity : 0 <= p < 0.5
        Grain diameters are uniform on d (1 - p) ... d (1 + p) (the intruder is exact).
    phi : >= 1
        Intruder size ratio r_I / r_F.
    width : grains
        Cell width in mean grain diameters (both horizontal directions in D = 3).
    depth : layers
        Grain layers poured (lattice rows before settling).
    f_hz, Gamma : Hz, > 1
        Drive frequency and dimensionless acceleration Gamma = A (2 pi f)^2 / g.
    sim_time_s : s
        Vibrated time simulated (after the bed has settled).
    dt_fraction : 0 < . < stable limit
        Timestep as a fraction of the binary contact time of two of the smallest grains.
    seed : positive int
        Seed of the grains' diameters and initial velocities.
    """

    D: int
    e: float
    kn: float
    friction: float
    r_F: float
    rho: float
    polydispersity: float
    phi: float
    width: int
    depth: int
    f_hz: float
    Gamma: float
    sim_time_s: float
    dt_fraction: float
    seed: int
    contact: str = "hooke"
    tangential: str = "linear_history"
    sides: str = "periodic"
    floor: str = "rough"
    frames_per_period: int = 8
    settle_time_s: float = 0.3
    lattice_spacing: float = 1.05
    kt_ratio: float = 2.0 / 7.0
    g: float = G_EARTH

    def __post_init__(self):
        def refuse(key, value, allowed):
            raise ValueError(f"DEM bed: {key} = {value!r} is outside the allowed range ({allowed})")

        for key in ("e", "kn", "friction", "r_F", "rho", "polydispersity", "phi", "f_hz", "Gamma",
                    "sim_time_s", "dt_fraction", "settle_time_s", "lattice_spacing", "kt_ratio", "g"):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"DEM bed: {key} = {value!r} is not a finite number")
        for key in ("D", "width", "depth", "seed", "frames_per_period"):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int):
                raise ValueError(f"DEM bed: {key} = {value!r} is not an integer")
        if self.D not in (2, 3):
            refuse("D", self.D, "2 or 3")
        if not 0 < self.e <= 1:
            refuse("e", self.e, "restitution coefficient: 0 < e <= 1")
        for key in ("kn", "r_F", "rho", "f_hz", "sim_time_s", "g"):
            if getattr(self, key) <= 0:
                refuse(key, getattr(self, key), f"0 < {key} < inf")
        if self.friction < 0:
            refuse("friction", self.friction, "0 <= friction < inf")
        if not 0 <= self.polydispersity < 0.5:
            refuse("polydispersity", self.polydispersity, "0 <= polydispersity < 0.5")
        if self.phi < 1:
            refuse("phi", self.phi, "an intruder at least as large as a grain: 1 <= phi")
        if self.Gamma <= 1:
            refuse("Gamma", self.Gamma, "the floor must out-accelerate gravity to lift the bed: Gamma > 1")
        if self.seed <= 0:
            refuse("seed", self.seed, "a positive integer")
        if self.frames_per_period < 2:
            refuse("frames_per_period", self.frames_per_period, "at least 2 frames per period")
        if self.settle_time_s < 0:
            refuse("settle_time_s", self.settle_time_s, "0 <= settle_time_s")
        if not 0 < self.kt_ratio <= 1:
            refuse("kt_ratio", self.kt_ratio, "0 < kt_ratio <= 1")
        if self.contact not in CONTACT_MODELS:
            refuse("contact", self.contact, "one of " + ", ".join(CONTACT_MODELS))
        if self.tangential not in TANGENTIAL_MODELS:
            refuse("tangential", self.tangential, "one of " + ", ".join(TANGENTIAL_MODELS))
        if self.sides not in SIDES:
            refuse("sides", self.sides, "one of " + ", ".join(SIDES))
        if self.floor not in FLOORS:
            refuse("floor", self.floor, "one of " + ", ".join(FLOORS))
        limit = stable_timestep_fraction(self.e)
        if not 0 < self.dt_fraction < limit:
            refuse("dt_fraction", self.dt_fraction,
                   f"0 < dt_fraction < {limit:.3g}, the stable limit of velocity Verlet on the contact time")
        if self.lattice_spacing < 1:
            refuse("lattice_spacing", self.lattice_spacing,
                   "lattice_spacing >= 1 largest grain diameter, or the initial grains overlap")
        # An intruder wider than the cell cannot be placed at all.
        if 2 * self.r_I >= self.width_cm:
            refuse("phi", self.phi, f"an intruder narrower than the cell: 2 r_I = {2 * self.r_I:.4g} cm "
                   f"< width = {self.width_cm:.4g} cm")
        # The measurement needs room: far from the intruder (beyond r0 = 2 r_I) must exist across
        # the cell, and the intruder must have a rise of several diameters to make.
        if self.width < math.ceil(4 * self.phi - 1e-9):
            refuse("width", self.width, f"width >= 4 r0 = 8 r_I = {4 * self.phi:g} grain diameters at phi = {self.phi:g}, "
                   "so that grains farther than r0 from the intruder exist")
        if self.depth < math.ceil(3 * self.phi - 1e-9):
            refuse("depth", self.depth, f"depth >= 3 intruder diameters = {3 * self.phi:g} layers at phi = {self.phi:g}")

    # -- grains ---------------------------------------------------------------------------
    @property
    def d(self) -> float:
        """Mean grain diameter 2 r_F [cm]."""
        return 2.0 * self.r_F

    @property
    def d_min(self) -> float:
        return self.d * (1.0 - self.polydispersity)

    @property
    def d_max(self) -> float:
        return self.d * (1.0 + self.polydispersity)

    @property
    def r_I(self) -> float:
        """Intruder radius phi r_F [cm]."""
        return self.phi * self.r_F

    def sphere_mass(self, diameter: float) -> float:
        """(pi/6) rho d^3 [g]: spheres in both D (LAMMPS's ``set density`` gives the same in 2D)."""
        return math.pi / 6.0 * self.rho * diameter**3

    @property
    def m_F(self) -> float:
        """Mass of a grain of the mean diameter [g]."""
        return self.sphere_mass(self.d)

    @property
    def m_I(self) -> float:
        """Intruder mass phi^3 m_F [g]."""
        return self.sphere_mass(2.0 * self.r_I)

    # -- contact and time step ------------------------------------------------------------
    @property
    def contact_time(self) -> float:
        """Binary contact time of two of the smallest grains [s].

        For a linear spring k with the dashpot that gives restitution e (LAMMPS's
        ``damping coeff_restitution``), t_c = sqrt(m_eff / k) sqrt(pi^2 + ln^2 e),
        m_eff = m/2 for two equal grains.
        """
        m_eff = self.sphere_mass(self.d_min) / 2.0
        return math.sqrt(m_eff / self.kn) * math.sqrt(math.pi**2 + math.log(self.e) ** 2)

    @property
    def period(self) -> float:
        return 1.0 / self.f_hz

    @property
    def steps_per_frame(self) -> int:
        """Steps between two output frames: frames fall on exact phases of the drive."""
        return max(1, math.ceil(self.period / self.frames_per_period / (self.dt_fraction * self.contact_time)))

    @property
    def dt(self) -> float:
        """The timestep used [s]: at most dt_fraction t_c, and an exact fraction of the period."""
        return self.period / (self.frames_per_period * self.steps_per_frame)

    @property
    def steps_per_period(self) -> int:
        return self.frames_per_period * self.steps_per_frame

    @property
    def periods(self) -> int:
        """Whole drive periods simulated (sim_time_s rounded up)."""
        return math.ceil(self.sim_time_s * self.f_hz - 1e-9)

    @property
    def amplitude(self) -> float:
        """Floor amplitude A = Gamma g / (2 pi f)^2 [cm]."""
        return self.Gamma * self.g / (2.0 * math.pi * self.f_hz) ** 2

    # -- geometry -------------------------------------------------------------------------
    @property
    def width_cm(self) -> float:
        return self.width * self.d

    @property
    def spacing(self) -> float:
        """Lattice spacing of the poured grains [cm], a divisor of the width."""
        per_row = math.floor(self.width_cm / (self.lattice_spacing * self.d_max))
        return self.width_cm / per_row

    @property
    def floor_top(self) -> float:
        """Height of the top of the floor: the floor grains' centres are at 0 (rough floor)."""
        return self.r_F if self.floor == "rough" else 0.0

    @property
    def wall_height(self) -> float:
        """Rest height of the vibrated wall: below the floor grains, or the floor itself."""
        return -self.r_F if self.floor == "rough" else 0.0

    @property
    def intruder_start(self) -> float:
        """Initial height of the intruder's centre: resting on the floor."""
        return self.floor_top + self.r_I + 0.01 * self.d

    @property
    def bed_top(self) -> float:
        """Top of the poured lattice (before settling)."""
        return self.floor_top + self.depth * self.spacing

    @property
    def box_top(self) -> float:
        """Initial top of the box, above the poured bed (it shrink-wraps upward as grains fly)."""
        return self.bed_top + 2 * self.d

    @property
    def box_bottom(self) -> float:
        return self.wall_height - self.amplitude - 2 * self.d

