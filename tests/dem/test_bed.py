"""The DEM bed: the numbers derived from its keys, checked against independent references
(a direct integration of the spring-dashpot contact, the drive's own definition), and the
one-line errors that refuse a bed before LAMMPS starts."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from brazilnut.dem import Bed
from brazilnut.dem.bed import stable_timestep_fraction

BED = dict(D=2, e=0.85, kn=1.0e6, friction=0.5, r_F=0.1, rho=2.7, polydispersity=0.1, phi=4.0,
           width=24, depth=14, f_hz=10.0, Gamma=2.5, sim_time_s=5.0, dt_fraction=0.05, seed=1)


def bed(**changes):
    return Bed(**(BED | changes))


def spring_dashpot_collision(m_eff, k, e):
    """Duration and restitution of a linear spring-dashpot contact, integrated numerically.

    The dashpot is the one LAMMPS's ``damping coeff_restitution`` sets for a hooke contact:
    eta = 2 sqrt(m_eff k) (-ln e) / sqrt(pi^2 + ln^2 e) (critical damping scaled so that the
    half-period of the damped oscillation returns the speed times e).
    """
    eta = 2 * math.sqrt(m_eff * k) * (-math.log(e)) / math.sqrt(math.pi**2 + math.log(e) ** 2)

    def rhs(t, y):
        return [y[1], -(k * y[0] + eta * y[1]) / m_eff]

    def separated(t, y):
        return y[0]
    separated.terminal, separated.direction = True, -1
    v0 = 10.0
    sol = solve_ivp(rhs, (0, 1.0), [1e-15, v0], events=separated, rtol=1e-11, atol=1e-18, max_step=1e-6)
    t_end = sol.t_events[0][0]
    return t_end, -sol.y_events[0][0][1] / v0


@pytest.mark.parametrize("e", [0.5, 0.85, 0.95])
def test_contact_time_is_the_duration_of_an_integrated_spring_dashpot_collision(e):
    b = bed(e=e)
    m_eff = b.sphere_mass(b.d_min) / 2
    duration, restitution = spring_dashpot_collision(m_eff, b.kn, e)
    assert b.contact_time == pytest.approx(duration, rel=1e-6)
    assert restitution == pytest.approx(e, rel=1e-6)  # the dashpot formula used above is the right one


def test_amplitude_gives_the_configured_dimensionless_acceleration():
    b = bed(f_hz=15.0, Gamma=3.3)
    assert b.amplitude * (2 * math.pi * 15.0) ** 2 / b.g == pytest.approx(3.3, rel=1e-14)


@pytest.mark.parametrize("f_hz, dt_fraction", [(10.0, 0.05), (7.0, 0.025), (20.0, 0.1), (3.0, 0.3)])
def test_timestep_is_at_most_the_configured_fraction_and_frames_fall_on_exact_phases(f_hz, dt_fraction):
    b = bed(f_hz=f_hz, dt_fraction=dt_fraction)
    assert b.dt <= dt_fraction * b.contact_time * (1 + 1e-12)
    assert b.dt > 0.9 * dt_fraction * b.contact_time or b.steps_per_frame == 1
    assert b.steps_per_period * b.dt == pytest.approx(1 / f_hz, rel=1e-13)
    assert b.steps_per_period == b.frames_per_period * b.steps_per_frame


def test_grains_are_spheres_in_two_dimensions_too():
    b = bed()
    assert b.m_F == pytest.approx(4 / 3 * math.pi * b.r_F**3 * b.rho, rel=1e-14)
    assert b.m_I == pytest.approx(b.phi**3 * b.m_F, rel=1e-13)


def test_stable_limit_is_where_velocity_verlet_goes_unstable_on_an_undamped_contact():
    # velocity Verlet on x'' = -w^2 x is stable for w dt < 2; t_c = sqrt(m/k) sqrt(pi^2 + ln^2 e)
    for e in (0.3, 0.85, 1.0):
        limit = stable_timestep_fraction(e)
        w, t_c = 1.0, math.sqrt(math.pi**2 + math.log(e) ** 2)
        for factor, stable in ((0.99, True), (1.01, False)):
            dt, x, v = factor * limit * t_c, 1.0, 0.0
            for _ in range(2000):
                v += -0.5 * dt * w**2 * x
                x += dt * v
                v += -0.5 * dt * w**2 * x
            assert (abs(x) < 10) == stable, (e, factor)


@pytest.mark.parametrize("changes, key, words", [
    ({"Gamma": 1.0}, "Gamma", "Gamma > 1"),
    ({"Gamma": 0.5}, "Gamma", "Gamma > 1"),
    ({"phi": 25.0}, "phi", "narrower than the cell"),
    ({"dt_fraction": 0.7}, "dt_fraction", "stable limit"),
    ({"lattice_spacing": 0.95}, "lattice_spacing", "overlap"),
    ({"width": 15}, "width", "4 r0"),
    ({"depth": 11}, "depth", "3 intruder diameters"),
    ({"e": 1.2}, "e", "0 < e <= 1"),
    ({"polydispersity": 0.5}, "polydispersity", "0 <= polydispersity < 0.5"),
    ({"phi": 0.5}, "phi", "1 <= phi"),
    ({"sides": "open"}, "sides", "periodic, walls"),
    ({"floor": "soft"}, "floor", "rough, flat"),
    ({"kn": -1.0}, "kn", "0 < kn"),
    ({"kn": float("nan")}, "kn", "finite"),
    ({"width": 24.5}, "width", "integer"),
])
def test_a_bed_the_measurement_cannot_use_is_refused_with_one_line_naming_the_key(changes, key, words):
    with pytest.raises(ValueError) as info:
        bed(**changes)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"DEM bed: {key} = ")
    assert words in message


def test_bed_size_checks_follow_phi():
    # the largest phi a 24-wide, 14-deep bed can hold: width >= 4 phi, depth >= 3 phi
    bed(phi=4.0)  # accepted
    bed(phi=4.5, depth=14)  # 3 * 4.5 = 13.5 <= 14 and 4 * 4.5 = 18 <= 24
    with pytest.raises(ValueError, match="depth"):
        bed(phi=4.7)
    assert np.isfinite(bed(phi=1.0).spacing)
