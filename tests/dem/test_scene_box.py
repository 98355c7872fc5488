"""The paper's scene in the DEM, before any engine runs: the box a config asks for, the
LAMMPS script it becomes, and the radial measurement on synthetic frames whose answers are
known (exact overlaps by an independent integration, a Maxwell gas's temperature)."""

import math

import numpy as np
import pytest
from scipy import integrate

from brazilnut.dem import gas_input
from brazilnut.dem.analysis import overlap_with_ball
from brazilnut.dem.gas import GasBox, grain_measure
from brazilnut.dem.gas_analysis import summarise
from brazilnut.dem.radial import RadialBins, frame_sums

BASE = dict(D=3, phi=4.0, e=0.85, nu=0.25, intruder="free", seed=1)


@pytest.mark.parametrize("change, key", [
    (dict(box_d=10.0), "box_d"),                 # r0 + margin beyond half the box
    (dict(nu=0.55), "nu"),                       # above what the initial lattice holds
    (dict(D=2, nu=0.80), "nu"),
    (dict(e=0.0), "e"), (dict(e=1.2), "e"),
    (dict(phi=0.5), "phi"),
    (dict(thermostat_damp_s=2.0), "thermostat_damp_s"),  # a bath slower than the run
    (dict(margin=2.0), "margin"),
    (dict(intruder="fixed"), "intruder"),
    (dict(measured_from_s=0.01), "measured_from_s"),     # inside the elastic melt
    (dict(dt_fraction=0.9), "dt_fraction"),
])
def test_a_box_the_engine_cannot_be_asked_for_is_refused_naming_its_key(change, key):
    with pytest.raises(ValueError, match=rf"^DEM scene: {key} = "):
        GasBox(**{**BASE, **change})


@pytest.mark.parametrize("D, phi, nu, intruder", [(3, 4.0, 0.25, "free"), (3, 1.0, 0.25, "none"),
                                                  (3, 8.0, 0.34, "held"), (2, 8.0, 0.34, "free"), (2, 2.0, 0.34, "none")])
def test_the_box_has_the_margin_and_the_packing_asked_for(D, phi, nu, intruder):
    box = GasBox(**{**BASE, "D": D, "phi": phi, "nu": nu, "intruder": intruder})
    assert box.r0 + 3 * box.d <= box.box_cm / 2 * (1 + 1e-12)
    # a whole number of grains: nu within half a grain's share of the free area or volume
    assert abs(box.nu_box - nu) <= 0.5 * grain_measure(box.r_F, D) / box.free_measure + 1e-15
    assert box.lattice_spacing >= 1.01 * box.d * (1 - 1e-12)
    assert box.n_grains <= box.lattice_sites_available
    assert box.r0 == pytest.approx((4.0 if phi == 1 else 2.0) * box.r_I, rel=1e-15)


def test_a_contact_overlaps_about_one_percent_of_a_diameter_at_the_default_stiffness():
    box = GasBox(**BASE)
    assert 0.005 < box.overlap_fraction < 0.02
    stiff = GasBox(**BASE, kn=1.0e8)
    assert stiff.overlap_fraction == pytest.approx(box.overlap_fraction / math.sqrt(10), rel=1e-12)


def test_the_script_holds_what_the_scene_needs():
    text = gas_input.render(GasBox(**BASE), "t")
    assert "create_atoms    1 region avail subset" in text and "fix             centre intruder recenter" in text
    assert "units box" in text.split("region          core")[1].split("\n")[0]
    assert "tangential linear_nohistory 0.0 0.0" in text  # smooth grains
    assert "gravity" not in text and "wall" not in text
    held = gas_input.render(GasBox(**{**BASE, "intruder": "held"}), "t")
    assert "recenter" not in held and "group           mobile type 1\n" in held
    none = gas_input.render(GasBox(**{**BASE, "intruder": "none"}), "t")
    assert "create_atoms    2" not in none and "create_atoms    1 box subset" in none


def test_in_2d_enforce2d_comes_after_every_fix_that_adds_a_force():
    """LAMMPS applies fixes in the order defined: a bath defined after enforce2d would push grains out of the plane."""
    lines = gas_input.render(GasBox(**{**BASE, "D": 2, "nu": 0.34}), "t").splitlines()
    fixes = [ln.split()[1] for ln in lines if ln.startswith("fix ")]
    unfixes = [ln.split()[1] for ln in lines if ln.startswith("unfix ")]
    assert fixes[-1] == "plane" and "bath" in fixes and fixes.index("bath") < len(fixes) - 1
    assert "plane" in unfixes  # redefined after the bath


def _numerical_overlap(s, a, R, D):
    """Measure of a ball (centre at distance s, radius a) inside the ball of radius R, by
    integrating over spheres (circles) of radius rho the part of them inside the grain."""
    def piece(rho):
        if rho == 0 or rho <= s - a or rho >= s + a:
            return (grain_measure(1.0, D) * D * rho ** (D - 1)) if rho < a - s else 0.0
        cos = np.clip((rho**2 + s**2 - a**2) / (2 * rho * s), -1, 1)
        return 2 * math.pi * rho**2 * (1 - cos) if D == 3 else 2 * rho * math.acos(cos)
    return integrate.quad(piece, 0, R, points=[max(s - a, 0), s + a], limit=200, epsabs=1e-14, epsrel=1e-12)[0]


@pytest.mark.parametrize("D", [2, 3])
@pytest.mark.parametrize("s, R", [(0.5, 0.45), (0.5, 0.55), (0.12, 0.2), (0.05, 0.3), (0.9, 1.0),
                                  (0.03, 0.05)])  # the last: the bin's ball inside the grain (R < a - s)
def test_a_grains_overlap_with_a_ball_is_exact(D, s, R):
    a = 0.1
    assert float(overlap_with_ball(np.array([a]), R, np.array([s]), D)[0]) == pytest.approx(
        _numerical_overlap(s, a, R, D), rel=1e-9, abs=1e-13)


@pytest.mark.parametrize("D", [2, 3])
def test_the_bins_share_out_each_grain_exactly(D):
    """Summed over bins that contain every grain, the overlaps are every grain's whole measure."""
    rng = np.random.default_rng(3)
    n, L, r_F = 60, 4.0, 0.1
    pos = rng.uniform(1.2, 2.8, size=(n, D))
    radius = np.full(n, r_F)
    bins = RadialBins.spanning(0.0, 1.5, r_F, D)
    sums = frame_sums(pos, np.zeros((n, D)), np.ones(n), radius, np.ones(n, bool), np.full(D, 2.0), L, bins, None)
    np.testing.assert_allclose(sums["w"].sum(), n * grain_measure(r_F, D), rtol=1e-12)
    assert np.all(sums["w"] >= -1e-15)


def _maxwell_frames(T, D, frames=200, n=400, drift=0.0, seed=5):
    """Frames of a uniform gas at temperature T (unit masses) about a common drift velocity."""
    rng = np.random.default_rng(seed)
    L, r_F = 3.0, 0.1
    bins = RadialBins.spanning(0.4, 1.4, r_F, D)
    out = []
    for _ in range(frames):
        pos = rng.uniform(0, L, size=(n, D))
        vel = rng.normal(0.0, math.sqrt(T), size=(n, D)) + drift
        out.append(frame_sums(pos, vel, np.ones(n), np.full(n, r_F), np.ones(n, bool), np.full(D, L / 2), L, bins, None))
    stack = {k: np.array([f[k] for f in out]) for k in out[0]}
    return np.arange(frames) * 0.01, stack, bins


@pytest.mark.parametrize("D", [2, 3])
def test_a_maxwell_gas_measures_its_own_temperature_whatever_its_drift(D):
    t, sums, bins = _maxwell_frames(7.0, D, drift=0.0)
    kw = dict(r_I=0.4, r0=0.8, r_F=0.1, D=D, measured_from_s=0.0, has_intruder=False)
    rest, _ = summarise(t, sums, bins, **kw)
    t, sums, bins = _maxwell_frames(7.0, D, drift=25.0)
    moving, profile = summarise(t, sums, bins, **kw)
    for summary in (rest, moving):
        assert abs(summary["T_shell_erg"] - 7.0) < 3 * summary["T_shell_err"]
        assert abs(summary["T_shell_over_T_r0"] - 1.0) < 3 * summary["T_shell_over_T_r0_err"]
    assert np.all(np.abs(profile["T_erg"] - 7.0) < 4 * profile["T_err"])


def test_a_heavy_intruders_temperature_is_not_taken_away_by_the_boxs_mean():
    """In a small box a heavy intruder carries much of the momentum: its fluctuation about the
    run's mean velocity is its temperature, about each frame's own mean it would be smaller."""
    rng = np.random.default_rng(11)
    D, n, M, T, L = 2, 30, 40.0, 5.0, 3.0
    bins = RadialBins.spanning(0.4, 1.2, 0.1, D)
    frames = []
    for _ in range(400):
        pos = np.vstack([np.full((1, D), L / 2), rng.uniform(0, L, size=(n, D))])
        vel = rng.normal(0.0, 1.0, size=(n + 1, D)) * np.sqrt(T / np.r_[M, np.ones(n)])[:, None]
        mass = np.r_[M, np.ones(n)]
        grain = np.r_[False, np.ones(n, bool)]
        frames.append(frame_sums(pos, vel, mass, np.r_[0.4, np.full(n, 0.1)], grain, pos[0], L, bins, 0))
    sums = {k: np.array([f[k] for f in frames]) for k in frames[0]}
    summary, _ = summarise(np.arange(400) * 0.01, sums, bins, r_I=0.4, r0=0.8, r_F=0.1, D=D, measured_from_s=0.0)
    assert abs(summary["T_intruder_erg"] - T) < 3 * summary["T_intruder_err"]


@pytest.mark.parametrize("D", [2, 3])
def test_a_frames_bins_are_each_grains_overlap_with_each_shell_edge_by_edge(D):
    """frame_sums overlaps every grain with every bin edge in one broadcast call: the same
    numbers as the lens formula taken edge by edge, grain by grain (to rounding)."""
    rng = np.random.default_rng(8)
    n, L, r_F = 200, 3.0, 0.1
    pos = rng.uniform(0, L, size=(n, D))
    vel = rng.normal(size=(n, D))
    mass = rng.uniform(1, 2, size=n)
    bins = RadialBins.spanning(0.3, 1.2, r_F, D)
    sums = frame_sums(pos, vel, mass, np.full(n, r_F), np.ones(n, bool), np.full(D, L / 2), L, bins, None)
    sep = pos - L / 2
    s = np.sqrt((sep**2).sum(axis=1))
    cum = np.array([[float(overlap_with_ball(np.array([r_F]), R, np.array([si]), D)[0]) for si in s] for R in bins.edges])
    w = np.diff(cum, axis=0)
    np.testing.assert_allclose(sums["w"], w.sum(axis=1), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(sums["wmv2"], w @ (mass * (vel**2).sum(axis=1)), rtol=1e-12, atol=1e-15)
