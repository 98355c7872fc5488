"""Array fields of a Scene broadcast like numpy arrays; each element equals the scalar evaluation."""
import numpy as np
import pytest
from numpy.testing import assert_allclose

import brazilnut as bn

PHI = np.array([0.5, 2.0, 4.0, 9.0, 25.0])          # shape (5,)
E = np.array([[0.3], [0.83], [1.0 - 1e-9]])          # shape (3, 1)
RTOL = 1e-15  # vectorised and scalar evaluation run the same float operations


def _scalar_scenes(D):
    for i in range(E.shape[0]):
        for j in range(PHI.size):
            yield (i, j), bn.Scene(D=D, e=float(E[i, 0]), nu=0.34, phi=float(PHI[j]))


@pytest.mark.parametrize("D", [2, 3])
@pytest.mark.parametrize("field", ["linearised", "exact"])
def test_array_fields_broadcast_and_match_scalar_evaluation(D, field):
    s = bn.Scene(D=D, e=E, nu=0.34, phi=PHI)
    tau = np.asarray(bn.temperature_ratio(s, field=field))
    dT = np.asarray(bn.temperature_difference(s, field=field))
    us = np.asarray(bn.settling_velocity(s, field=field, expansion="corrected"))
    z = np.asarray(bn.height(s, 0.5, field=field))
    for arr in (tau, dT, us, z):
        assert arr.shape == (3, 5)
    for (i, j), sc in _scalar_scenes(D):
        assert_allclose(tau[i, j], bn.temperature_ratio(sc, field=field), rtol=RTOL)
        assert_allclose(dT[i, j], bn.temperature_difference(sc, field=field), rtol=RTOL)
        assert_allclose(us[i, j], bn.settling_velocity(sc, field=field, expansion="corrected"), rtol=RTOL)
        assert_allclose(z[i, j], bn.height(sc, 0.5, field=field), rtol=RTOL)


@pytest.mark.parametrize("D", [2, 3])
def test_profiles_broadcast_radius_against_scene_arrays(D):
    s = bn.Scene(D=D, e=0.83, nu=0.34, phi=PHI)
    frac = np.array([[0.0], [0.3], [0.5], [1.0]])  # r / r0, shape (4, 1)
    r = frac * s.r0                                  # shape (4, 5)
    T1, T2 = bn.temperature_profiles(s, r)
    assert np.shape(T1) == (4, 5) and np.shape(T2) == (4, 5)
    for j, phi in enumerate(PHI):
        sc = bn.Scene(D=D, e=0.83, nu=0.34, phi=float(phi))
        for k in range(frac.shape[0]):
            t1, t2 = bn.temperature_profiles(sc, float(r[k, j]))
            assert_allclose(T1[k, j], t1, rtol=RTOL)
            assert_allclose(T2[k, j], t2, rtol=RTOL)


@pytest.mark.parametrize("D", [2, 3])
def test_scalar_scene_with_array_of_radii_and_times(D):
    s = bn.Scene(D=D, e=0.83, nu=0.34, phi=4.0)
    r = np.linspace(0.0, float(s.r0), 9)
    T1, T2 = bn.temperature_profiles(s, r)
    assert np.shape(T1) == r.shape and np.shape(T2) == r.shape
    for k, rk in enumerate(r):
        t1, t2 = bn.temperature_profiles(s, float(rk))
        assert_allclose([T1[k], T2[k]], [t1, t2], rtol=RTOL)
    t = np.geomspace(1e-9, 1e3, 13)
    u, z = bn.rise_velocity(s, t), bn.height(s, t)
    assert np.shape(u) == t.shape and np.shape(z) == t.shape
    for k, tk in enumerate(t):
        assert_allclose([u[k], z[k]], [bn.rise_velocity(s, float(tk)), bn.height(s, float(tk))], rtol=RTOL)


def test_every_field_broadcasts_together():
    kw = dict(D=3, e=np.array([0.7, 0.9]), nu=np.array([[0.2], [0.4], [0.5]]), phi=3.0,
              N=np.array([1e3, 1e5]), r0_ratio=np.array([[1.5], [2.0], [3.0]]), r_F=np.array([0.05, 0.1]),
              rho=2.7, T0=np.array([1e6, 3e7]), g=np.array([[9.81], [100.0], [981.0]]))
    s = bn.Scene(**kw)
    us = np.asarray(bn.settling_velocity(s))
    assert us.shape == (3, 2)
    for i in range(3):
        for j in range(2):
            sc = bn.Scene(**{k: (v if np.ndim(v) == 0 else np.broadcast_to(v, (3, 2))[i, j].item())
                             for k, v in kw.items()})
            assert_allclose(us[i, j], bn.settling_velocity(sc), rtol=RTOL)


def test_shapes_that_do_not_broadcast_are_rejected():
    with pytest.raises(ValueError):
        bn.Scene(D=2, e=np.array([0.5, 0.6, 0.7]), nu=0.34, phi=np.array([1.0, 2.0]))
