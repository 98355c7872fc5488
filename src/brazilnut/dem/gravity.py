"""A fluidised bed under gravity with one intruder: the DEM measurement of where it goes.

CGS units, as everywhere in brazilnut. Grains of radius r_F (smooth, Hookean contacts with
``damping coeff_restitution`` for e; the scene's kind, docs/dem-scene.md) sit under gravity g
above a flat floor, periodic sideways (a square of width W in D = 2, where the grains move in
a plane; a W x W column in D = 3), below a reflecting ceiling high enough that the gas there is
below 1 % of its largest packing. One intruder of radius r_I = phi r_F and density s rho (so
m_I = s phi^3 m_F: grains and intruder are spheres in both D, the library's convention) is
among them. The vertical axis is y in D = 2 and z in D = 3; heights are measured from the
floor (from its mean position when it vibrates).

Two drives keep the gas fluid:

- ``bath``: a Langevin bath on the grains only, never on the intruder, over a static floor,
  its coupling time ``bath_damp_s`` long against the grains' collision time (both stated per
  run); with e < 1 the gas settles below the bath's T and its T(z) varies with height;
- ``vibrated``: no bath, the floor vibrated sinusoidally, z_floor = A sin(2 pi f t),
  A = Gamma g / (2 pi f)^2.

Three kinds of run (``mode``):

- ``steady``: the intruder free from the first step; measured from ``warmup_s`` on;
- ``release``: the intruder held at rest at ``hold_d`` (its centre's height in grain
  diameters) while the bed warms up around it, then released and followed for ``release_s``;
  then carried back to ``hold_d`` at a constant speed over ``return_s``, held for ``rest_s``
  and released again, ``releases`` times (:meth:`GravityBed.release_times`);
- ``friction``: the intruder's height held at ``hold_d`` (its vertical motion stopped, its
  horizontal motion free) and a small horizontal force ``push_g`` m_I g applied to it; its
  mean horizontal velocity gives its friction coefficient in this bed. In the vibrated drive,
  where nothing else acts sideways, the grains carry the opposite force shared out equally,
  so the bed's total horizontal momentum stays zero.

The intruder's contacts with the floor use a stiffness scaled by m_I / m_F, so that they last
as long as a grain's (a heavy intruder on the vibrated floor would otherwise sink deep into it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..fluid import pair_correlation
from .bed import stable_timestep_fraction
from .gravity_analysis import bin_edges
from .gas import K_B_LAMMPS, START_STEPS, binary_contact_time, check_numbers, grain_mass

DRIVES = ("bath", "vibrated")
MODES = ("steady", "release", "friction")

#: Lattice spacing of the initial packing in grain diameters (>= 1: no grain overlaps).
LATTICE_CLEARANCE = 1.01
#: The initial lattice fills a layer about this many times the grains' close-packed height.
FILL_LOOSENESS = 3.0


def enskog_collision_time(D: int, nu, T, r_F: float, m_F: float):
    """Mean time between two collisions of a grain in a gas of smooth hard grains at packing nu
    and temperature T [s]: 1 / omega, the Enskog frequency omega = n sigma_D chi(nu) <|g|>,
    sigma = 2 r_F, with the collision cross-section sigma_D = sigma (D = 2) or pi sigma^2 (D = 3),
    the mean relative speed <|g|> = sqrt(pi T / m_F) (D = 2) or 4 sqrt(T / (pi m_F)) (D = 3), and
    the pair correlation at contact chi of Eq. (Verlet) / Eq. (Carnahan) (brazilnut.fluid).
    That is omega = n sigma chi sqrt(pi T / m) in 2D and 4 n sigma^2 chi sqrt(pi T / m) in 3D."""
    sigma = 2.0 * r_F
    chi = pair_correlation(D, nu)
    if D == 2:
        n = nu / (math.pi * r_F**2)
        omega = n * sigma * chi * (math.pi * T / m_F) ** 0.5
    else:
        n = nu / (4.0 / 3.0 * math.pi * r_F**3)
        omega = 4.0 * n * sigma**2 * chi * (math.pi * T / m_F) ** 0.5
    return 1.0 / omega


@dataclass(frozen=True)
class GravityBed:
    """One run of the bed under gravity. See config/config.yaml, block ``dem_gravity:``.

    Parameters
    ----------
    D : 2 or 3
    drive : "bath" or "vibrated"
    phi : >= 1, the size ratio r_I / r_F
    s : > 0, the density ratio rho_I / rho_F (1: the paper's same-material intruder)
    e : 0 < e <= 1, normal restitution of every contact (grains, intruder, floor)
    seed : positive int
    mode : "steady", "release" or "friction" (module docstring)
    n_grains : grains in the bed
    width_d : the box's width in grain diameters (both horizontal directions in D = 3)
    ceiling_d : height of the reflecting ceiling above the floor, in grain diameters
    r_F, rho, g : cm, g/cm^3, cm/s^2
    kn : dyn/cm, the grains' normal stiffness (the intruder's with the floor: kn m_I / m_F)
    dt_fraction : the timestep in binary contact times of two grains
    T_bath_erg : erg, the bath's temperature; also the initial velocities' (both drives)
    bath_damp_s : s, the bath's velocity relaxation time (bath drive)
    Gamma, f_hz : the floor's peak acceleration in g, and its frequency (vibrated drive)
    warmup_s : s before the measured part (steady, friction) or the first release
    sim_time_s : s, the whole run (steady and friction; a release run's follows from its cycle)
    frame_every_s : s between two frames of the trajectory (and of the gas, steady runs)
    chunk_s : s, the gas's profiles and LAMMPS's contact-force histogram are summed over
        chunks of this length (the blocks of the errors are made of whole chunks)
    force_every : steps between two samples of the grains' contact force on the intruder
    hold_d : the intruder's centre height in grain diameters where it starts (steady), is
        held (release) or moves sideways (friction); None: just clear of the floor, r_I + 0.5 d
        above the floor's highest position
    releases, release_s, return_s, rest_s : release runs (module docstring)
    push_g : the friction run's horizontal force on the intruder, in units of m_I g
    """

    D: int
    drive: str
    phi: float
    s: float
    e: float
    seed: int
    mode: str = "steady"
    n_grains: int = 300
    width_d: float = 40.0
    ceiling_d: float = 100.0
    r_F: float = 0.05
    rho: float = 2.7
    g: float = 981.0
    kn: float = 5.0e5
    dt_fraction: float = 0.05
    T_bath_erg: float = 3.0
    bath_damp_s: float = 0.05
    Gamma: float = 40.0
    f_hz: float = 50.0
    warmup_s: float = 2.0
    sim_time_s: float = 12.0
    frame_every_s: float = 0.005
    chunk_s: float = 0.5
    force_every: int = 4
    hold_d: float | None = None
    releases: int = 20
    release_s: float = 0.6
    return_s: float = 0.15
    rest_s: float = 0.25
    push_g: float = 0.05

    def __post_init__(self):
        def refuse(key, value, allowed):
            raise ValueError(f"DEM gravity bed: {key} = {value!r} is outside the allowed range ({allowed})")

        check_numbers("DEM gravity bed", self,
                      numbers=("phi", "s", "e", "width_d", "ceiling_d", "r_F", "rho", "g", "kn", "dt_fraction",
                               "T_bath_erg", "bath_damp_s", "Gamma", "f_hz", "warmup_s", "sim_time_s",
                               "frame_every_s", "chunk_s", "release_s", "return_s", "rest_s", "push_g"),
                      optional=("hold_d",), integers=("D", "seed", "n_grains", "force_every", "releases"))
        if self.D not in (2, 3):
            refuse("D", self.D, "2 or 3")
        if self.drive not in DRIVES:
            refuse("drive", self.drive, "one of " + ", ".join(DRIVES))
        if self.mode not in MODES:
            refuse("mode", self.mode, "one of " + ", ".join(MODES))
        if self.phi < 1:
            refuse("phi", self.phi, "an intruder at least as large as a grain: 1 <= phi")
        if not 0 < self.e <= 1:
            refuse("e", self.e, "restitution coefficient: 0 < e <= 1")
        if self.seed <= 0:
            refuse("seed", self.seed, "a positive integer")
        for key in ("s", "r_F", "rho", "g", "kn", "T_bath_erg", "bath_damp_s", "f_hz", "frame_every_s", "chunk_s",
                    "release_s", "return_s"):
            if getattr(self, key) <= 0:
                refuse(key, getattr(self, key), f"0 < {key} < inf")
        if self.n_grains < 10:
            refuse("n_grains", self.n_grains, "at least 10 grains")
        if self.force_every < 1:
            refuse("force_every", self.force_every, "at least 1 step")
        if self.rest_s < 0:
            refuse("rest_s", self.rest_s, "0 <= rest_s")
        if self.mode == "friction" and not 0 < self.push_g < 1:
            refuse("push_g", self.push_g, "a small force: 0 < push_g < 1 (units of m_I g)")
        if self.mode == "release" and self.releases < 1:
            refuse("releases", self.releases, "at least one release")
        if self.drive == "vibrated" and self.Gamma <= 1:
            refuse("Gamma", self.Gamma, "the floor must out-accelerate gravity to lift the bed: Gamma > 1")
        limit = stable_timestep_fraction(self.e)
        if not 0 < self.dt_fraction < limit:
            refuse("dt_fraction", self.dt_fraction,
                   f"0 < dt_fraction < {limit:.3g}, the stable limit of velocity Verlet on the contact time")
        if self.frame_every_s < self.dt_fraction * self.contact_time:
            refuse("frame_every_s", self.frame_every_s, f"at least one timestep, {self.dt_fraction * self.contact_time:.3g} s")
        if self.width_d < 4 * self.phi:
            refuse("width_d", self.width_d, f"a box at least two intruder diameters wide: width_d >= {4 * self.phi:g}")
        if self.chunk_s < self.frame_every_s:
            refuse("chunk_s", self.chunk_s, f"at least one frame, {self.frame_every_s:g} s")
        if self.warmup_steps <= START_STEPS:
            refuse("warmup_s", self.warmup_s, f"longer than the {START_STEPS} densely dumped first steps, "
                   f"{START_STEPS * self.dt:.3g} s")
        if self.mode != "release" and self.run_steps < 2 * self.chunk_steps:
            refuse("sim_time_s", self.sim_time_s, f"at least two chunks measured after the warm-up: sim_time_s >= "
                   f"{self.warmup_s + 2 * self.chunk_s:g}")
        if self.hold_height - self.r_I < self.floor_reach:
            refuse("hold_d", self.hold_d, f"the intruder clear of the floor's highest position: hold_d >= "
                   f"{(self.floor_reach + self.r_I) / self.d:.4g}")
        if self.hold_height + self.r_I > self.ceiling:
            refuse("hold_d", self.hold_d, f"below the ceiling: hold_d <= {(self.ceiling - self.r_I) / self.d:.4g}")
        if self.lattice_sites < self.n_grains:
            refuse("n_grains", self.n_grains, f"the initial lattice below the ceiling holds {self.lattice_sites} grains")

    # -- grains, intruder, box ------------------------------------------------------------
    @property
    def d(self) -> float:
        """Grain diameter 2 r_F [cm]."""
        return 2.0 * self.r_F

    @property
    def r_I(self) -> float:
        return self.phi * self.r_F

    @property
    def m_F(self) -> float:
        """Grain mass, a sphere in both D: (4 pi / 3) rho r_F^3 [g]."""
        return grain_mass(self.r_F, self.rho)

    @property
    def m_I(self) -> float:
        """Intruder mass s phi^3 m_F [g]."""
        return self.s * self.phi**3 * self.m_F

    @property
    def width(self) -> float:
        return self.width_d * self.d

    @property
    def footprint(self) -> float:
        """The floor's length (D = 2) or area (D = 3): W^(D-1) [cm^(D-1)]."""
        return self.width ** (self.D - 1)

    @property
    def ceiling(self) -> float:
        return self.ceiling_d * self.d

    @property
    def amplitude(self) -> float:
        """The floor's amplitude A = Gamma g / (2 pi f)^2 [cm] (0 with the bath)."""
        return self.Gamma * self.g / (2.0 * math.pi * self.f_hz) ** 2 if self.drive == "vibrated" else 0.0

    @property
    def period(self) -> float:
        return 1.0 / self.f_hz

    @property
    def floor_reach(self) -> float:
        """The floor's highest position above its mean [cm]: A (0 for the static floor)."""
        return self.amplitude

    @property
    def box_bottom(self) -> float:
        return -self.amplitude - self.d

    @property
    def height_edges(self) -> np.ndarray:
        """Edges of the height bins of every profile (d / 2 wide, from below the floor's lowest
        position to the ceiling) [cm]; LAMMPS's histograms use the same."""
        return bin_edges(self.box_bottom, self.ceiling, self.d)

    @property
    def hold_height(self) -> float:
        """The intruder's centre height where it starts, is held or moves sideways [cm]."""
        if self.hold_d is not None:
            return self.hold_d * self.d
        return self.floor_reach + self.r_I + 0.5 * self.d

    @property
    def kn_intruder_floor(self) -> float:
        """The intruder's stiffness against the floor, kn m_I / m_F: its contact with the floor
        lasts as long as a grain's."""
        return self.kn * self.m_I / self.m_F

    # -- the initial packing ----------------------------------------------------------------
    @property
    def lattice_per_row(self) -> int:
        return math.floor(self.width / (LATTICE_CLEARANCE * self.d))

    @property
    def lattice_spacing(self) -> float:
        """A divisor of the width, at least LATTICE_CLEARANCE d."""
        return self.width / self.lattice_per_row

    @property
    def fill_bottom(self) -> float:
        """The lowest lattice sites' centres: clear of the floor's highest position."""
        return self.floor_reach + 0.6 * self.d

    @property
    def fill_top(self) -> float:
        """The top of the initial layer: FILL_LOOSENESS times the rows the grains need (and the
        intruder's), below the ceiling."""
        rows_needed = self.n_grains / self.lattice_per_row ** (self.D - 1)
        extra = 2.0 * self.r_I / self.lattice_spacing
        height = (FILL_LOOSENESS * rows_needed + extra) * self.lattice_spacing
        return min(self.fill_bottom + height, self.ceiling - self.d)

    @property
    def hole_radius(self) -> float:
        """No grain starts within this distance of the intruder's centre."""
        return self.r_I + self.r_F + 0.01 * self.d

    @property
    def lattice_sites(self) -> int:
        """Sites of the initial lattice in the fill layer outside the intruder's hole."""
        a, k = self.lattice_spacing, self.lattice_per_row
        h = [self.fill_bottom + i * a for i in range(max(0, math.floor((self.fill_top - self.fill_bottom) / a) + 1))]
        xs = [(i + 0.5) * a for i in range(k)]
        c, zc, R2 = self.width / 2.0, self.hold_height, self.hole_radius**2
        if self.D == 2:
            return sum(1 for z in h for x in xs if (x - c) ** 2 + (z - zc) ** 2 >= R2)
        return sum(1 for z in h for x in xs for y in xs if (x - c) ** 2 + (y - c) ** 2 + (z - zc) ** 2 >= R2)

    # -- contact, timestep, schedule -------------------------------------------------------------
    @property
    def contact_time(self) -> float:
        """Binary contact time of two grains [s]."""
        return binary_contact_time(self.m_F, self.kn, self.e)

    @property
    def frame_steps(self) -> int:
        """Steps between two frames: whole, a multiple of force_every, dt <= dt_fraction t_c."""
        per = self.frame_every_s / (self.dt_fraction * self.contact_time)
        return self.force_every * max(1, math.ceil(per / self.force_every - 1e-9))

    @property
    def dt(self) -> float:
        """The timestep [s]: frame_every_s split into whole steps."""
        return self.frame_every_s / self.frame_steps

    def steps(self, seconds: float) -> int:
        """Whole frames covering ``seconds``, in steps."""
        return self.frame_steps * math.ceil(seconds / self.frame_every_s - 1e-9)

    @property
    def chunk_steps(self) -> int:
        return self.steps(self.chunk_s)

    @property
    def warmup_steps(self) -> int:
        """The warm-up, whole chunks (LAMMPS's histograms are written on multiples of a chunk)."""
        return self.chunk_steps * math.ceil(self.steps(self.warmup_s) / self.chunk_steps - 1e-9)

    @property
    def measured_from_s(self) -> float:
        """Simulated time since the input's first step at which the measured part begins."""
        return self.warmup_steps * self.dt

    @property
    def run_steps(self) -> int:
        """Steps after the warm-up (steady and friction runs): whole chunks."""
        rest = max(0, self.steps(self.sim_time_s) - self.warmup_steps)
        return self.chunk_steps * (rest // self.chunk_steps)

    @property
    def release_steps(self) -> int:
        return self.steps(self.release_s)

    @property
    def return_steps(self) -> int:
        return self.steps(self.return_s)

    @property
    def rest_steps(self) -> int:
        return self.steps(self.rest_s)

    @property
    def cycle_steps(self) -> int:
        return self.release_steps + self.return_steps + self.rest_steps

    def release_times(self) -> list[float]:
        """Simulated times [s since the first step] at which the intruder is released."""
        return [(self.warmup_steps + k * self.cycle_steps) * self.dt for k in range(self.releases)]

    @property
    def total_steps(self) -> int:
        """Steps of the whole run (the last release is not carried back)."""
        if self.mode == "release":
            return self.warmup_steps + self.releases * self.cycle_steps - self.return_steps - self.rest_steps
        return self.warmup_steps + self.run_steps

    @property
    def total_s(self) -> float:
        return self.total_steps * self.dt

    # -- the drive -----------------------------------------------------------------------------
    @property
    def T_bath_K(self) -> float:
        """The bath's temperature in LAMMPS's cgs kelvin."""
        return self.T_bath_erg / K_B_LAMMPS

    @property
    def push_force(self) -> float:
        """The friction run's horizontal force on the intruder [dyn]."""
        return self.push_g * self.m_I * self.g

    @property
    def grain_intruder_contact_time(self) -> float:
        """Duration of a grain's contact with the intruder [s] (reduced mass m_F m_I / (m_F + m_I))."""
        return binary_contact_time(2.0 * self.m_F * self.m_I / (self.m_F + self.m_I), self.kn, self.e)

    @property
    def floor_intruder_contact_time(self) -> float:
        """Duration of the intruder's contact with the floor [s]: mass m_I on the stiffness
        kn m_I / m_F, as long as a grain's on the floor."""
        return binary_contact_time(2.0 * self.m_I, self.kn_intruder_floor, self.e)

    def collision_time(self, nu, T):
        """The grains' Enskog collision time at packing nu and temperature T [s]
        (:func:`enskog_collision_time`): the bath's coupling time is stated against it."""
        return enskog_collision_time(self.D, nu, T, self.r_F, self.m_F)

    def overlap_fraction(self, speed: float) -> float:
        """Peak overlap of two grains meeting at relative speed ``speed``, in grain diameters:
        speed sqrt(m_F / (2 kn)) / d, the softness the stiffness convergence point varies."""
        return speed * math.sqrt(self.m_F / 2.0 / self.kn) / self.d
