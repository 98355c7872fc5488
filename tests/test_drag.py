"""The drag models (brazilnut.drag) and the shear viscosity they use (brazilnut.kinetic), against
hand values, closed forms of the literature and a direct numerical integral.

- zeta_paper at one scene, Appendix A's mu written out by hand at 50 digits (mpmath);
- zeta_kinetic in the dilute limit against the momentum that specular collisions of Maxwellian
  grains transfer to a sphere (circle) moving at U, integrated numerically (scipy.integrate):
  Epstein's drag in 3D, its 2D analogue;
- zeta_kinetic at phi = 1 against the Enskog self-diffusion coefficients of hard spheres
  (3 / (8 n sigma^2 g)) (T / (pi m))^{1/2} and of hard discs (1 / (2 n sigma g)) (T / (pi m))^{1/2}
  (Gass 1971), D = T / zeta;
- zeta_parallel's limits; the inelastic viscosity at e = 1 is Appendix A's, in 3D at e < 1 the
  printed equations of Garzo, Tenneti, Subramaniam & Hrenya (2012) as MFIX transcribes them.
"""

import math

import mpmath as mp
import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy import integrate

from brazilnut import drag, kinetic
from brazilnut.scene import Scene

mp.mp.dps = 50


def test_zeta_paper_at_one_scene_is_six_pi_mu_r_I_with_appendix_a_by_hand():
    """3D, nu = 0.25, T0 = 100 erg, phi = 4, r_F = 0.1 cm, rho = 2.7 g/cm^3: Appendix A's
    mu = (1/3) n r_F (pi m_F T)^{1/2} [1 + 5/(16 G) + (4/5)(1 + 12/pi) G], G = nu g0,
    g0 = (2 - nu) / (2 (1 - nu)^3), n = 3 nu / (4 pi r_F^3), m_F = (4/3) pi rho r_F^3."""
    nu, T, phi, r, rho = mp.mpf("0.25"), mp.mpf(100), mp.mpf(4), mp.mpf("0.1"), mp.mpf("2.7")
    g0 = (2 - nu) / (2 * (1 - nu) ** 3)
    G = nu * g0
    n = 3 * nu / (4 * mp.pi * r**3)
    m = 4 * mp.pi / 3 * rho * r**3
    mu = n * r * mp.sqrt(mp.pi * m * T) / 3 * (1 + 5 / (16 * G) + mp.mpf(4) / 5 * (1 + 12 / mp.pi) * G)
    expected = 6 * mp.pi * mu * phi * r
    got = drag.zeta_paper(Scene(D=3, e=1.0, nu=0.25, phi=4.0, T0=100.0))
    # 1e-13: a dozen double operations on O(1) numbers
    assert_allclose(float(got), float(expected), rtol=1e-13)
    assert_allclose(float(drag.zeta_slip(Scene(D=3, e=1.0, nu=0.25, phi=4.0, T0=100.0))), float(expected) * 2 / 3,
                    rtol=1e-13)


def _specular_drag(D, sigma, n, m, T, U):
    """F_x on a sphere (D = 3) or circle (D = 2) of radius sigma at rest in a Maxwellian gas
    streaming at -U along x: the gas's normal velocity at a surface element of outward normal
    with x-component c is Gaussian, mean -U c, variance T/m; the element's pressure is
    2 n m int_{w<0} w^2 p(w) dw (specular reflection), and F_x = -int dS c P(c)."""
    s = math.sqrt(T / m)

    def pressure(c):
        mean = -U * c
        f = lambda w: w * w * math.exp(-0.5 * ((w - mean) / s) ** 2) / (s * math.sqrt(2 * math.pi))  # noqa: E731
        return 2 * n * m * integrate.quad(f, -12 * s + mean, 0.0, epsabs=0, epsrel=1e-12, limit=200)[0]

    if D == 3:
        total = integrate.quad(lambda c: 2 * math.pi * sigma**2 * c * pressure(c), -1, 1, epsrel=1e-11)[0]
    else:
        total = integrate.quad(lambda th: sigma * math.cos(th) * pressure(math.cos(th)), 0, 2 * math.pi,
                               epsrel=1e-11)[0]
    return -total


@pytest.mark.parametrize("D", [2, 3])
def test_zeta_kinetic_in_the_dilute_limit_is_the_drag_specular_grains_exert(D):
    """nu -> 0 (g_IF -> 1) and a heavy intruder (m_red -> m_F): -dF/dU at U -> 0 of the direct
    integral (a central difference at U = 1e-4 of the thermal speed: the drag is odd in U, so its
    error is O(U^2) relative, 1e-8) against the library's closed form."""
    scene = Scene(D=D, e=1.0, nu=1e-9, phi=1e4, T0=100.0)
    sigma = float(scene.r_I + scene.r_F)
    U = 1e-4 * math.sqrt(100.0 / float(scene.m_F))
    F_plus = _specular_drag(D, sigma, float(scene.n), float(scene.m_F), 100.0, U)
    F_minus = _specular_drag(D, sigma, float(scene.n), float(scene.m_F), 100.0, -U)
    zeta_direct = -(F_plus - F_minus) / (2 * U)
    # the closed form's own small terms: g_IF - 1 ~ 4 nu R ~ 4e-9, m_red / m_F - 1 = -1e-12;
    # the quadratures' 1e-10
    assert_allclose(float(drag.zeta_kinetic(scene)), zeta_direct, rtol=1e-7)


@pytest.mark.parametrize("nu", [0.05, 0.25, 0.34])
def test_zeta_kinetic_of_a_tagged_grain_is_the_enskog_self_diffusion_coefficient(nu):
    """phi = 1: m_red = m_F / 2, sigma = 2 r_F, g = the grains' own g0 (the contact value at
    phi = 1); D = T / zeta must be Enskog's self-diffusion coefficient of hard spheres,
    3/(8 n sigma^2 g0) (T/(pi m))^{1/2} (Chapman & Cowling), and of hard discs,
    1/(2 n sigma g0) (T/(pi m))^{1/2} (Gass, J. Chem. Phys. 54, 1898 (1971)), each with its
    paper's g0 (Eqs. (Carnahan) and (Verlet))."""
    T, r = 100.0, 0.1
    for D in (2, 3):
        s = Scene(D=D, e=1.0, nu=nu, phi=1.0, T0=T, r_F=r)
        m, n, sigma = float(s.m_F), float(s.n), 2 * r
        if D == 3:
            g0 = (2 - nu) / (2 * (1 - nu) ** 3)
            D_E = 3 / (8 * n * sigma**2 * g0) * math.sqrt(T / (math.pi * m))
        else:
            g0 = (1 - 7 * nu / 16) / (1 - nu) ** 2
            D_E = 1 / (2 * n * sigma * g0) * math.sqrt(T / (math.pi * m))
        # 1e-12: the same rational expressions in another order
        assert_allclose(T / float(drag.zeta_kinetic(s)), D_E, rtol=1e-12, err_msg=f"D = {D}")


def test_an_inelastic_collision_transfers_one_plus_e_over_two_of_the_momentum():
    base = Scene(D=3, e=1.0, nu=0.25, phi=4.0, T0=100.0)
    for e in (0.5, 0.85):
        s = Scene(D=3, e=e, nu=0.25, phi=4.0, T0=100.0)
        assert_allclose(float(drag.zeta_kinetic(s) / drag.zeta_kinetic(base)), (1 + e) / 2, rtol=1e-14)


@pytest.mark.parametrize("D", [2, 3])
def test_the_parallel_drag_lies_below_both_and_tends_to_each_in_its_limit(D):
    for phi in (1.0, 2.0, 4.0, 8.0):
        s = Scene(D=D, e=1.0, nu=0.25, phi=phi, T0=100.0)
        p = float(drag.zeta_parallel(s))
        assert p < min(float(drag.zeta_kinetic(s)), float(drag.zeta_slip(s)))
    # a large intruder: zeta_kinetic grows as sigma^{D-1} (D = 3: phi^2), zeta_slip as phi
    if D == 3:
        big = Scene(D=3, e=1.0, nu=0.25, phi=1e5, T0=100.0)
        assert abs(float(drag.zeta_parallel(big) / drag.zeta_slip(big)) - 1) < 1e-3
    # a dilute gas: zeta_slip grows without bound relative to zeta_kinetic (mu -> its dilute value
    # while n -> 0), so the kinetic channel decides
    thin = Scene(D=D, e=1.0, nu=1e-6, phi=4.0, T0=100.0)
    assert abs(float(drag.zeta_parallel(thin) / drag.zeta_kinetic(thin)) - 1) < 1e-3


@pytest.mark.parametrize("D", [2, 3])
@pytest.mark.parametrize("nu", [0.05, 0.25, 0.34])
def test_the_inelastic_viscosity_at_e_one_is_appendix_a(D, nu):
    exact = kinetic.shear_viscosity(D, nu, 100.0, 1.0, 0.1, 2.7, "exact")
    inelastic = kinetic.shear_viscosity(D, nu, 100.0, 1.0, 0.1, 2.7, "inelastic")
    # 1e-13: Garzo's reduced form and Appendix A's are the same polynomial in nu g0, arranged apart
    assert_allclose(inelastic, exact, rtol=1e-13)


@pytest.mark.parametrize("e", [0.5, 0.7, 0.85, 0.95])
def test_the_inelastic_viscosity_in_3d_is_the_printed_gtsh_equations(e):
    """Eqs. (7.3)-(7.9) of Garzo, Tenneti, Subramaniam & Hrenya (2012) without the gas, as MFIX
    writes them (model/calc_mu_s.f, GT_PDE_GTSH): nu_eta = (1/4) chi (3 - e)(1 + e)(1 + 0.4375 a2),
    eta_k = (1 - 0.4 (1 + e)(1 - 3e) nu chi) / (nu_eta - zeta/2), mu_b = (25.6/pi) nu^2 chi (1 + e)
    (1 - a2/16), eta = eta_k (1 + 0.8 nu chi (1 + e)) + 0.6 mu_b, in units of eta0 =
    (5/16) (m T / pi)^{1/2} / sigma^2."""
    nu, T, r, rho = 0.25, 100.0, 0.1, 2.7
    chi = (2 - nu) / (2 * (1 - nu) ** 3)
    a2 = 16 * (1 - e) * (1 - 2 * e**2) / (81 - 17 * e + 30 * e**2 * (1 - e))
    zeta = 5.0 / 12.0 * chi * (1 - e**2) * (1 + 3.0 / 16.0 * a2)
    nu_eta = 0.25 * chi * (3 - e) * (1 + e) * (1 + 0.4375 * a2)
    eta_k = (1 - 0.4 * (1 + e) * (1 - 3 * e) * nu * chi) / (nu_eta - 0.5 * zeta)
    mu_b = 25.6 / math.pi * nu**2 * chi * (1 + e) * (1 - a2 / 16)
    m = 4 * math.pi / 3 * rho * r**3
    eta0 = 0.3125 / (math.sqrt(math.pi) * (2 * r) ** 2) * math.sqrt(m * T)
    expected = eta0 * (eta_k * (1 + 0.8 * nu * chi * (1 + e)) + 0.6 * mu_b)
    # 1e-12: the same rational functions arranged differently (0.4375 = 7/16, 25.6/pi = 2^7/(5 pi))
    assert_allclose(kinetic.shear_viscosity(3, nu, T, e, r, rho, "inelastic"), expected, rtol=1e-12)


def test_the_viscosity_is_proportional_to_the_square_root_of_the_temperature():
    for level in kinetic.KINETIC_LEVELS:
        ratio = kinetic.shear_viscosity(3, 0.25, 400.0, 0.8, 0.1, 2.7, level) / kinetic.shear_viscosity(
            3, 0.25, 100.0, 0.8, 0.1, 2.7, level)
        assert_allclose(ratio, 2.0, rtol=1e-14)


def test_a_model_or_level_outside_the_list_is_refused_with_the_choices():
    s = Scene(D=3, e=1.0, nu=0.25, phi=4.0, T0=100.0)
    with pytest.raises(ValueError, match="model"):
        drag.drag_coefficient(s, "oseen")
    with pytest.raises(ValueError, match="level"):
        drag.drag_coefficient(s, "paper", level="dilute")


def test_every_model_broadcasts_over_arrays_of_scenes():
    s = Scene(D=3, e=np.array([1.0, 0.85]), nu=np.array([0.25, 0.3]), phi=np.array([2.0, 8.0]), T0=100.0)
    for model in drag.DRAG_MODELS:
        got = drag.drag_coefficient(s, model)
        for i in range(2):
            one = Scene(D=3, e=float(s.e[i]), nu=float(s.nu[i]), phi=float(s.phi[i]), T0=100.0)
            assert_allclose(got[i], float(drag.drag_coefficient(one, model)), rtol=1e-15)


def test_the_reynolds_number_is_the_textbook_one_in_3d_and_linear_in_u():
    """3D: Re = nu rho U (2 r_I) / mu (n m_F = nu rho for spheres); in both D it is linear in U."""
    s = Scene(D=3, e=1.0, nu=0.25, phi=4.0, T0=100.0)
    mu = float(kinetic.shear_viscosity(3, 0.25, 100.0, 1.0, 0.1, 2.7))
    assert_allclose(float(drag.reynolds_number(s, 9.4)), 0.25 * 2.7 * 9.4 * 0.8 / mu, rtol=1e-14)
    s2 = Scene(D=2, e=1.0, nu=0.34, phi=4.0, T0=100.0)
    assert_allclose(float(drag.reynolds_number(s2, 2.0) / drag.reynolds_number(s2, 1.0)), 2.0, rtol=1e-14)
