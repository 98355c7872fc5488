"""What a DEM run measures, on synthetic frames whose answers are known: lens areas against
quadrature, temperatures against direct sums, the mean-flow subtraction against a drift,
and the rise against a constructed trajectory."""

import math

import numpy as np
import pytest

from brazilnut.dem.analysis import (Frames, block_mean, fluctuation_energy, height_profiles, linear_fit,
                                    local_fields, overlap_with_ball, rise, window_average)


def grid_overlap(a, R, c, D, n=801):
    """Measure of ball(a, at distance c) inside ball(R, at 0), by counting grid points."""
    axes = [np.linspace(c - a, c + a, n)] + [np.linspace(-a, a, n)] * (D - 1)
    mesh = np.meshgrid(*axes, indexing="ij")
    in_a = ((mesh[0] - c) ** 2 + sum(m**2 for m in mesh[1:])) <= a**2
    in_R = sum(m**2 for m in mesh) <= R**2
    cell = np.prod([(ax[1] - ax[0]) for ax in axes])
    return np.sum(in_a & in_R) * cell


@pytest.mark.parametrize("D", [2, 3])
@pytest.mark.parametrize("a, R, c", [(0.1, 0.4, 0.45), (0.1, 0.4, 0.35), (0.1, 0.4, 0.2), (0.1, 0.4, 0.55),
                                     (0.1, 0.05, 0.08), (0.1, 0.05, 0.01)])
def test_lens_measure_matches_quadrature(D, a, R, c):
    n = 801 if D == 2 else 161
    reference = grid_overlap(a, R, c, D, n)
    scale = math.pi * a**2 if D == 2 else 4 / 3 * math.pi * a**3
    got = overlap_with_ball(np.array([a]), R, np.array([c]), D)[0]
    assert got == pytest.approx(reference, abs=(0.01 if D == 2 else 0.04) * scale)


def test_fluctuation_energy_ignores_a_common_drift_and_counts_n_minus_one():
    rng = np.random.default_rng(3)
    v = rng.normal(size=(500, 2))
    m = rng.uniform(1, 2, 500)
    members = np.ones(500, bool)
    e0, n0 = fluctuation_energy(v, m, members)
    e1, n1 = fluctuation_energy(v + [300.0, -40.0], m, members)
    assert e1 == pytest.approx(e0, rel=1e-9) and n0 == n1 == 499
    direct = np.sum(m * np.sum((v - v.mean(axis=0)) ** 2, axis=1))
    assert e0 == pytest.approx(direct, rel=1e-12)


def lattice_frames(D=2, drift=(0.0, 0.0, 0.0), T=2.0, seed=0, frames=40):
    """A uniform lattice of equal grains with Maxwellian velocities of temperature T
    (m <v_i^2> = T per component) and an intruder in the middle."""
    rng = np.random.default_rng(seed)
    W, spacing, r, m = (6.0 if D == 2 else 3.0), 0.2, 0.08, 1.0
    xs = np.arange(spacing / 2, W, spacing)
    points = np.array(np.meshgrid(*([xs] * D), indexing="ij")).reshape(D, -1).T
    centre = np.full(D, W / 2)
    keep = np.linalg.norm(points - centre, axis=1) > 0.4 + r
    points = np.vstack([centre, points[keep]])
    n = len(points)
    pos = np.repeat(points[None], frames, axis=0)
    vel = rng.normal(scale=math.sqrt(T / m), size=(frames, n, D)) + np.asarray(drift[:D])
    return Frames(t=np.arange(frames) * 0.01, pos=pos, vel=vel, radius=np.r_[0.4, np.full(n - 1, r)],
                  mass=np.r_[8.0, np.full(n - 1, m)], intruder=0, width=W, periodic=True)


@pytest.mark.parametrize("D", [2, 3])
def test_local_temperatures_recover_a_known_maxwellian_and_ignore_drift(D):
    still = local_fields(lattice_frames(D), r_I=0.4, r0=0.8)
    moving = local_fields(lattice_frames(D, drift=(80.0, -30.0, 5.0)), r_I=0.4, r0=0.8)
    for name in ("T_far", "T_shell"):
        assert np.mean(still[name]) == pytest.approx(2.0, rel=0.06 if name == "T_far" else 0.15)
        assert np.allclose(still[name], moving[name], rtol=1e-8)
    # the intruder's own T is m_I |v_I - <v>|^2 / D: with m_I = 8 and grains' velocities it is 8 T
    assert np.mean(still["T_intruder"]) == pytest.approx(16.0, rel=0.5)
    assert np.allclose(still["T_intruder"], moving["T_intruder"], rtol=1e-8)


def test_shell_and_far_packing_fractions_of_a_uniform_lattice():
    frames = lattice_frames(2)
    fields = local_fields(frames, r_I=0.4, r0=1.2)
    nu_lattice = math.pi * 0.08**2 / 0.2**2
    assert np.mean(fields["nu_far"]) == pytest.approx(nu_lattice, rel=0.03)
    # the shell's grains start at 0.4 + r: the exact overlap sees only the missing lattice sites
    # inside r_I + r, about the grains' share of the annulus between r_I and r_I + r
    assert np.mean(fields["nu_shell"]) < nu_lattice


def test_height_profile_of_a_uniform_gas_is_flat():
    frames = lattice_frames(2)
    h, T, nu = height_profiles(frames, bin_height=0.4, top=6.0)
    inner = (h > 0.5) & (h < 5.5) & (np.abs(h - 3.0) > 0.7)
    assert np.allclose(T[inner], 2.0, rtol=0.12)
    assert np.allclose(nu[inner], math.pi * 0.08**2 / 0.2**2, rtol=0.02)
    assert not np.allclose(T[inner], 2.0 * 1.5, rtol=0.12)  # would catch a wrong 1/D


def test_window_average_and_linear_fit():
    t = np.arange(64) * 0.1
    tw, zw = window_average(t, 2 * t + 1, 16)
    assert np.allclose(tw, [0.75, 2.35, 3.95, 5.55]) and np.allclose(zw, 2 * tw + 1)
    slope, err = linear_fit(tw, zw + np.array([0.01, -0.01, 0.01, -0.01]))
    ref = np.polyfit(tw, zw + np.array([0.01, -0.01, 0.01, -0.01]), 1)[0]
    assert slope == pytest.approx(ref, rel=1e-12) and err > 0


def test_block_mean_error_of_independent_noise():
    rng = np.random.default_rng(1)
    values = rng.normal(5.0, 1.0, 10000)
    mean, err = block_mean(values, blocks=10)
    assert mean == pytest.approx(values.mean())
    assert err == pytest.approx(0.01, rel=0.5)


def test_rise_of_a_ramp_then_plateau_gives_the_ramp_slope():
    tw = np.arange(0.1, 5.0, 0.2)
    zw = np.minimum(1.0 + 0.8 * tw, 2.6)  # climbs 0.8 cm/s until t = 2 s, then stays
    out = rise(tw, zw, np.full_like(tw, 10.0), r_I=0.4, d=0.2, transient_s=0.2)
    assert out["rise_velocity_cm_s"] == pytest.approx(0.8, rel=0.05)
    # from the start level (the first three measured windows, t = 0.3, 0.5, 0.7) to the plateau
    assert out["rise_height_cm"] == pytest.approx(2.6 - (1.0 + 0.8 * 0.5), rel=1e-12)
    assert math.isnan(out["t_surface_s"])
    assert out["t_rise_end_s"] < 2.1


def test_rise_stops_at_the_surface():
    tw = np.arange(0.1, 5.0, 0.2)
    zw = 1.0 + 0.8 * tw
    out = rise(tw, zw, np.full_like(tw, 3.0), r_I=0.4, d=0.2, transient_s=0.2)
    # top of the intruder within one d of the surface: z + 0.4 >= 2.8, z >= 2.4, t >= 1.75
    assert out["t_surface_s"] == pytest.approx(tw[tw >= 1.75][0])
    assert out["rise_velocity_cm_s"] == pytest.approx(0.8, rel=1e-9)


def test_an_intruder_that_does_not_climb_has_no_rise():
    rng = np.random.default_rng(0)
    tw = np.arange(0.1, 5.0, 0.2)
    zw = 1.0 + 0.02 * rng.normal(size=len(tw))
    out = rise(tw, zw, np.full_like(tw, 3.0), r_I=0.4, d=0.2, transient_s=0.2)
    assert abs(out["rise_height_cm"]) < 0.2
    assert abs(out["rise_velocity_cm_s"]) < 3 * out["rise_velocity_err"] + 1e-3


def test_a_run_too_short_to_measure_gives_nan_not_an_error():
    tw = np.array([0.1, 0.3])
    out = rise(tw, np.array([1.0, 1.1]), np.array([3.0, 3.0]), r_I=0.4, d=0.2, transient_s=0.2)
    assert math.isnan(out["rise_velocity_cm_s"]) and math.isnan(out["rise_height_cm"])
