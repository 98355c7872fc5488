"""The numerical methods agree with the closed form within their tolerance across the domain."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from numpy.testing import assert_allclose

import brazilnut as bn
from brazilnut import FIELDS, numerics
from brazilnut.motion import relaxation_time
from conftest import FIG3


# Scenes across the valid domain where the field spans moderate decay (lambda_F r0 up to ~60):
# dilute and dense, small and large intruders, nearly elastic and very inelastic grains,
# thin and thick shells r0 / r_I, few and many grains.
DOMAIN = [
    dict(e=0.83, nu=0.34, phi=4.0),
    dict(e=0.5, nu=0.05, phi=1.2, N=200.0),
    dict(e=0.99, nu=0.6, phi=16.0, r0_ratio=1.1),
    dict(e=0.3, nu=0.2, phi=30.0, r0_ratio=5.0, N=1e6),
    dict(e=0.95, nu=0.45, phi=2.0, r0_ratio=10.0, r_F=0.75, T0=126e6),
]

#: method -> (options, relative tolerance on T1(0), T2(0) and tau; None: see fd_rtol)
TOLERANCES = {
    "bvp": ({"tol": 1e-8}, 1e-8),
    "shooting": ({"rtol": 1e-10}, 1e-8),
    "finite-difference": ({"n": 4000}, None),
}


def fd_rtol(s, field, n):
    """Second-order truncation error: the decay per step is off by (lambda h)^2 / 24 over
    lambda r0 / (lambda h) steps, so T(0) is off by ~(lambda_F r0)^3 / (24 n^2); 6x margin."""
    from brazilnut.temperature import decay_rates
    lam_r0 = float(np.max(decay_rates(s, field)[1] * s.r0))
    return (lam_r0**3 + 1.0) / (4.0 * n**2)


def rtol_of(method, s, field):
    options, rtol = TOLERANCES[method]
    return rtol if rtol is not None else fd_rtol(s, field, options["n"])


def scene(D, **kw):
    return bn.Scene(**dict(FIG3, D=D, **kw))


@pytest.mark.parametrize("method", TOLERANCES)
@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("D", [2, 3])
def test_numerical_centre_temperatures_agree_with_closed_form_across_the_domain(D, field, method):
    options = TOLERANCES[method][0]
    for kw in DOMAIN:
        s = scene(D, **kw)
        rtol = rtol_of(method, s, field)
        want = bn.temperature_profiles(s, 0.0, field)
        got = numerics.centre_temperatures(s, field, method, **options)
        assert_allclose(got, want, rtol=rtol, err_msg=f"{method} {field} D={D} {kw}")
        assert_allclose(bn.temperature_ratio(s, field, method=method, **options),
                        bn.temperature_ratio(s, field), rtol=rtol)


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("D", [2, 3])
def test_bvp_with_tol_1e_8_is_within_1e_6_of_the_closed_form(D, field):
    """The methods' accuracy target: method="bvp", tol=1e-8 within 1e-6 of the closed form (tau and Delta T)."""
    for kw in DOMAIN:
        s = scene(D, **kw)
        assert_allclose(bn.temperature_ratio(s, field, method="bvp", tol=1e-8), bn.temperature_ratio(s, field),
                        rtol=1e-6)
        assert_allclose(bn.temperature_difference(s, field, method="bvp", tol=1e-8),
                        bn.temperature_difference(s, field), rtol=1e-6)


@settings(max_examples=12, deadline=None)
@given(D=st.sampled_from([2, 3]), field=st.sampled_from(FIELDS),
       e=st.floats(0.2, 0.999), nu=st.floats(0.02, 0.6), phi=st.floats(1.05, 40.0),
       r0_ratio=st.floats(1.05, 6.0))
def test_bvp_agrees_with_closed_form_on_random_scenes(D, field, e, nu, phi, r0_ratio):
    s = scene(D, e=e, nu=nu, phi=phi, r0_ratio=r0_ratio)
    assert_allclose(numerics.centre_temperatures(s, field, "bvp", tol=1e-8),
                    bn.temperature_profiles(s, 0.0, field), rtol=1e-8)


@pytest.mark.parametrize("method", TOLERANCES)
@pytest.mark.parametrize("field", FIELDS)
def test_numerical_profiles_agree_with_closed_form_profiles(field, method):
    options = TOLERANCES[method][0]
    for D in (2, 3):
        s = scene(D, e=0.7, phi=6.0)
        rtol = rtol_of(method, s, field)
        r = np.linspace(0.0, float(s.r0), 13)  # r_I = r0 / 2 is the 7th point
        assert_allclose(bn.temperature_profiles(s, r, field, method=method, **options),
                        bn.temperature_profiles(s, r, field), rtol=10 * rtol)


def test_numerical_methods_broadcast_over_array_scenes_and_radii():
    s = bn.Scene(**dict(FIG3, e=np.array([0.7, 0.9]), phi=np.array([[2.0], [8.0], [12.0]])))
    for method in TOLERANCES:
        T1, T2 = numerics.centre_temperatures(s, "linearised", method)
        assert T1.shape == T2.shape == (3, 2)
        r = 0.25 * s.r0
        P1, P2 = numerics.profiles(s, r, "exact", method)
        assert P1.shape == (3, 2)
        assert_allclose((P1, P2), bn.temperature_profiles(s, r, "exact"), rtol=10 * rtol_of(method, s, "exact"))


def test_nearly_elastic_and_elastic_grains_give_T0_not_nan():
    for e in (1.0, 1 - 1e-12):
        s = scene(3, e=e)
        for method in TOLERANCES:
            T1, T2 = numerics.centre_temperatures(s, "exact", method)
            assert_allclose((T1, T2), s.T0, rtol=1e-8)


def test_bvp_solves_the_nonlinear_ec1_not_its_linearisation():
    """The exact field (closed form in U = T^{3/2}) is the solution of Eq. (ec1) in T itself,
    while the linearised field (Eq. (eqw)) is a different function."""
    s = scene(3, e=0.5, phi=8.0)
    r = np.linspace(0.0, float(s.r0), 9)
    exact = bn.temperature_profiles(s, r, "exact")
    assert_allclose(numerics.profiles(s, r, "exact", "bvp", tol=1e-10), exact, rtol=1e-9)
    linearised = bn.temperature_profiles(s, r, "linearised")
    assert np.max(np.abs(linearised[0][:-1] / exact[0][:-1] - 1)) > 1e-2


@pytest.mark.parametrize("integrator", ["RK45", "DOP853", "LSODA", "Radau"])
def test_height_ivp_agrees_with_closed_form_height_to_its_rtol(integrator):
    s = bn.Scene(**dict(FIG3, phi=np.array([[2.0], [8.0]]), D=3))
    t = relaxation_time(s) * np.array([1e-3, 0.1, 1.0, 10.0, 300.0])
    want = bn.height(s, t)
    for rtol in (1e-5, 1e-9):
        got = numerics.height_ivp(s, t, integrator=integrator, rtol=rtol)
        assert_allclose(got, want, rtol=300 * rtol)
    assert numerics.height_ivp(s, 0.0 * t, integrator=integrator).max() == 0.0
