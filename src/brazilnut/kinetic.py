"""Local kinetic-theory coefficients of the small grains, for the model ladder (docs/library.md).

Functions of plain arrays that broadcast (no Scene, so that a solver may evaluate them at
a local volume fraction nu(r) and temperature T(r)); CGS units, T the granular temperature
of the paper ((D/2) T is the mean kinetic energy of a grain) in erg, r_F in cm, rho in
g cm^-3. The radial heat flux is q = -kappa dT/dr - mu_n dn/dr.

Two levels of the coefficients, ``KINETIC_LEVELS``:

- ``"exact"``: the paper's own, Appendix A's elastic Enskog conductivity kappa = kappa0
  T^{1/2} (Eqs. (conductivity), (k1)), no density-gradient term, and the dissipation
  gamma_F = xi_F T^{3/2} of Eq. (gammaF);
- ``"inelastic"``: the inelastic Enskog coefficients (see the functions' docstrings for
  the approximation and the equations of the papers they come from).

Also the grain-intruder collisions of the ladder's ``surface`` level: the contact value
of the grain-intruder pair correlation at infinite dilution of the intruder, the free
intruder's temperature, and the energy those collisions dissipate.
"""

from __future__ import annotations

import math

import numpy as np

from ._checks import check_choice
from .fluid import eos_factor, kappa0_of, mu0_of, one_minus_e2, pair_correlation, pair_correlation_derivative, xi_F_of
from .scene import grain_mass, number_density, omega_D

KINETIC_LEVELS = ("exact", "inelastic")

#: Freezing volume fraction of hard discs (D = 2) and spheres (D = 3): above it a level of
#: the ladder refuses a scene (the value the DEM's condensation flag uses).
FREEZING = {2: 0.69, 3: 0.494}

_SQRT_2PI = math.sqrt(2.0 * math.pi)


def _temperature(T):
    return np.asarray(T, dtype=float)


def conductivity(D: int, nu, T, e, r_F, rho, level: str = "exact"):
    """Thermal conductivity kappa [CGS] with q = -kappa dT/dr - mu_n dn/dr.

    ``exact``: kappa = kappa0(nu) T^{1/2}, Eqs. (conductivity) and (k1) (Appendix A).
    ``inelastic``: see :func:`inelastic_coefficients`.
    """
    check_choice("level", level, KINETIC_LEVELS)
    if level == "exact":
        return kappa0_of(D, nu, r_F, rho) * np.sqrt(_temperature(T))
    return inelastic_coefficients(D, nu, T, e, r_F, rho)["kappa"]


def density_conductivity(D: int, nu, T, e, r_F, rho, level: str = "exact"):
    """Coefficient mu_n of the heat flux's density-gradient term, q = -kappa dT/dr - mu_n dn/dr.

    Zero for ``exact`` (an elastic gas has none); ``inelastic``: see :func:`inelastic_coefficients`.
    """
    check_choice("level", level, KINETIC_LEVELS)
    if level == "exact":
        return np.zeros(np.broadcast_shapes(np.shape(nu), np.shape(T), np.shape(e), np.shape(r_F), np.shape(rho)))
    return inelastic_coefficients(D, nu, T, e, r_F, rho)["mu_n"]


def dissipation(D: int, nu, T, e, r_F, rho, level: str = "exact"):
    """gamma, the energy dissipated per unit volume and time [erg cm^-D s^-1].

    ``exact``: the paper's gamma_F = xi_F T^{3/2}, Eq. (gammaF); it equals the Enskog
    cooling rate of a Maxwellian, zeta^(0) of Garzo & Dufty (1999). ``inelastic``: with
    the cooling rate's Sonine correction, see :func:`inelastic_coefficients`.
    """
    check_choice("level", level, KINETIC_LEVELS)
    if level == "exact":
        return xi_F_of(D, nu, e, r_F, rho) * _temperature(T) ** 1.5
    return inelastic_coefficients(D, nu, T, e, r_F, rho)["gamma"]


def cooling_rate(D: int, nu, T, e, r_F, rho, level: str = "exact"):
    """zeta [1/s] of the homogeneous cooling state, dT/dt = -zeta T: zeta = 2 gamma / (D n T).

    Haff's law is then T(t) = T0 / (1 + zeta(T0) t / 2)^2, since zeta is proportional to T^{1/2}.
    """
    gamma = dissipation(D, nu, T, e, r_F, rho, level)
    return 2.0 * gamma / (D * number_density(D, nu, r_F) * _temperature(T))


def pressure_factor(D: int, nu, e, level: str = "exact"):
    """p / (n T), the equation of state of the level's fluid.

    ``exact``: (1 + e)/2 f(nu), Eq. (eqstate) as the library has it (f of
    :func:`brazilnut.fluid.eos_factor`); ``inelastic``: the inelastic Enskog pressure
    1 + 2^{D-2} (1 + e) nu g0(nu) (Garzo & Dufty 1999, Eq. (3.3) in D dimensions), whose
    kinetic part n T is not multiplied by (1 + e)/2. Both are f(nu) at e = 1.
    """
    check_choice("level", level, KINETIC_LEVELS)
    nu, e = np.asarray(nu, dtype=float), np.asarray(e, dtype=float)
    if level == "exact":
        return 0.5 * (1.0 + e) * eos_factor(D, nu)
    return 1.0 + 2.0 ** (D - 2) * (1.0 + e) * nu * pair_correlation(D, nu)


def sonine_a2(D: int, e):
    """The fourth cumulant a2 of the homogeneous cooling state, first Sonine approximation.

    a2 = 16 (1 - e)(1 - 2 e^2) / (9 + 24 D - e (41 - 8 D) + 30 (1 - e) e^2)
    (van Noije & Ernst, Granular Matter 1, 57 (1998), in D dimensions; Garzo & Dufty 1999
    use c* = 2 a2 in D = 3). Zero at e = 1 and at e = 1/sqrt(2); the same for the Enskog
    equation, whose pair correlation factors out of the homogeneous state.
    """
    e = np.asarray(e, dtype=float)
    return 16.0 * (1.0 - e) * (1.0 - 2.0 * e**2) / (9.0 + 24.0 * D - e * (41.0 - 8.0 * D) + 30.0 * (1.0 - e) * e**2)


def inelastic_coefficients(D: int, nu, T, e, r_F, rho):
    """The inelastic Enskog coefficients in the modified first Sonine approximation, D dimensions.

    The Chapman-Enskog solution of the (revised) Enskog equation for smooth inelastic hard
    spheres (D = 3) or discs (D = 2) of diameter sigma = 2 r_F, constant restitution e,
    Garzo & Dufty, PRE 59, 5895 (1999), with the modified first Sonine approximation (the
    homogeneous cooling state's distribution as the Sonine weight) of Garzo, Santos &
    Montanero, Physica A 376, 94 (2007), Sec. 6, which Garzo, arXiv:1204.5114 (2012), works
    out in D dimensions (its equations were out of our reach; the D forms below are checked
    against a derivation instead, see Provenance). Reduced by the elastic dilute values
    eta0 = ((D+2)/8) Gamma(D/2) pi^{-(D-1)/2} (m T)^{1/2} sigma^{1-D},
    kappa0 = D (D+2) eta0 / (2 (D-1) m) and nu0 = n T / eta0, with chi = g0(nu) of
    Eqs. (Verlet) and (Carnahan), a2 of :func:`sonine_a2`, c = 3 2^{D-2} / (D+2) and
    chi' = d ln chi / d ln nu:

    - zeta* = (D+2)/(4D) chi (1 - e^2)(1 + 3 a2 / 16), the cooling rate with its Sonine
      correction: gamma = (D/2) n T nu0 zeta* = gamma_F (1 + 3 a2 / 16), Eq. (gammaF);
    - nu_kappa* = (1+e)/D chi [(D-1)/2 + 3 (D+8)(1-e)/16 + (296 + 217 D - 3 (160 + 11 D) e) a2 / 256];
    - kappa_k* = (D-1)/D [1 + 2 a2 + (c/2) nu chi (1+e)^2 (2e - 1 + a2 (1+e))] / (nu_kappa* - 2 zeta*);
    - kappa* = kappa_k* (1 + c nu chi (1+e)) + 2^{2D+1} (D-1) / ((D+2)^2 pi) nu^2 chi (1+e)(1 + 7 a2 / 16);
    - mu_k* = [zeta* kappa_k* (1 + chi') + (D-1)/D (a2 + c nu chi (1+e)(1 + chi'/2)
      (e (e-1) + a2 (10 + 2D - 3e + 3e^2)/6))] / (nu_kappa* - 3 zeta* / 2);
    - mu* = mu_k* (1 + c nu chi (1+e));

    kappa = kappa0 kappa*, mu_n = (T kappa0 / n) mu*. At e = 1 (a2 = zeta* = mu* = 0) kappa
    is Appendix A's kappa0 T^{1/2}, Eq. (k1), in both D (tests/test_kinetic.py).

    Provenance: for D = 3 these are the equations of Garzo, Tenneti, Subramaniam & Hrenya,
    J. Fluid Mech. 712, 129 (2012), Eqs. (7.12)-(7.22) without the gas, as transcribed in
    MFIX (model/calc_mu_s.f, subroutine GT_PDE_GTSH). In both D every coefficient is checked
    (tests/test_kinetic.py) against an independent Chapman-Enskog derivation in this
    approximation, every collision integral exact (tests/enskog_sonine.py, which itself
    reproduces the printed 3D equations). The collisional a2 term of mu_k*,
    (10 + 2D - 3e + 3e^2)/6, is that derivation's: 16 - 3e + 3e^2 in 3D as printed,
    14 - 3e + 3e^2 in 2D.

    Returns a dict: kappa, mu_n, gamma (CGS) and the reduced a2, zeta*, nu_kappa*, kappa_k*,
    kappa*, mu_k*, mu*.
    """
    nu = np.asarray(nu, dtype=float)
    T = _temperature(T)
    e = np.asarray(e, dtype=float)
    d = D
    sigma = 2.0 * np.asarray(r_F, dtype=float)
    m = grain_mass(r_F, rho)
    n = number_density(D, nu, r_F)
    eta0 = (d + 2) / 8.0 * math.gamma(d / 2.0) * math.pi ** (-(d - 1) / 2.0) * np.sqrt(m * T) * sigma ** (1 - d)
    k0 = d * (d + 2) / (2.0 * (d - 1)) * eta0 / m
    nu0 = n * T / eta0
    a2 = sonine_a2(D, e)
    chi = pair_correlation(D, nu)
    dlnchi = nu * pair_correlation_derivative(D, nu) / chi
    c = 3.0 * 2.0 ** (d - 2) / (d + 2)
    zeta = (d + 2) / (4.0 * d) * chi * one_minus_e2(e) * (1.0 + 3.0 * a2 / 16.0)
    nu_k = (1.0 + e) / d * chi * ((d - 1) / 2.0 + 3.0 * (d + 8) * (1.0 - e) / 16.0
                                  + (296.0 + 217.0 * d - 3.0 * (160.0 + 11.0 * d) * e) * a2 / 256.0)
    kappa_k = ((d - 1) / d * (1.0 + 2.0 * a2 + 0.5 * c * nu * chi * (1.0 + e) ** 2 * (2.0 * e - 1.0 + a2 * (1.0 + e)))
               / (nu_k - 2.0 * zeta))
    transfer = 1.0 + c * nu * chi * (1.0 + e)
    kappa = (kappa_k * transfer + 2.0 ** (2 * d + 1) * (d - 1) / ((d + 2) ** 2 * math.pi) * nu**2 * chi * (1.0 + e)
             * (1.0 + 7.0 * a2 / 16.0))
    mu_k = ((zeta * kappa_k * (1.0 + dlnchi)
             + (d - 1) / d * (a2 + c * nu * chi * (1.0 + e) * (1.0 + 0.5 * dlnchi)
                              * (e * (e - 1.0) + a2 * (10.0 + 2.0 * d - 3.0 * e + 3.0 * e**2) / 6.0)))
            / (nu_k - 1.5 * zeta))
    return {"kappa": k0 * kappa, "mu_n": T * k0 / n * mu_k * transfer, "gamma": 0.5 * d * n * T * nu0 * zeta,
            "a2": a2, "zeta*": zeta, "nu_kappa*": nu_k, "kappa_k*": kappa_k, "kappa*": kappa, "mu_k*": mu_k,
            "mu*": mu_k * transfer}


def shear_viscosity(D: int, nu, T, e, r_F, rho, level: str = "exact"):
    """Shear viscosity eta [g cm^{2-D} s^-1] of the small grains (the drag's Stokes forms).

    ``exact``: Appendix A's mu = mu0 T^{1/2} (:func:`brazilnut.fluid.mu0_of`), the elastic
    Enskog viscosity the paper's drag uses at every e. ``inelastic``: the inelastic Enskog
    shear viscosity in the same approximation and from the same sources as
    :func:`inelastic_coefficients` (Garzo & Dufty 1999; Garzo, Santos & Montanero 2007;
    D = 3 as in Garzo, Tenneti, Subramaniam & Hrenya 2012, Eqs. (7.3)-(7.9) without the gas,
    MFIX's GT_PDE_GTSH), in units of eta0 with chi = g0(nu), a2 of :func:`sonine_a2` and
    zeta* of :func:`inelastic_coefficients`:

    - nu_eta* = 3/(4D) chi (1 - e + 2D/3)(1 + e)(1 + 7 a2 / 16);
    - eta_k* = [1 - 2^{D-2}/(D+2) (1 + e)(1 - 3e) nu chi] / (nu_eta* - zeta*/2);
    - eta* = eta_k* [1 + 2^{D-1}/(D+2) nu chi (1 + e)] + D/(D+2) gamma*,
      gamma* = 2^{2D+1}/(pi (D+2)) nu^2 chi (1 + e)(1 - a2 / 16) (the bulk viscosity).

    At e = 1 this is Appendix A's mu0 T^{1/2} in both D (tests/test_kinetic.py); the a2
    coefficients 7/16 and 1/16 are their D = 3 values, used in D = 2 too, as for mu_k*.
    """
    check_choice("level", level, KINETIC_LEVELS)
    if level == "exact":
        return mu0_of(D, nu, r_F, rho) * np.sqrt(_temperature(T))
    nu = np.asarray(nu, dtype=float)
    e = np.asarray(e, dtype=float)
    d = D
    state = inelastic_coefficients(D, nu, T, e, r_F, rho)  # the cooling rate and a2 of the same approximation
    a2, zeta = state["a2"], state["zeta*"]
    sigma = 2.0 * np.asarray(r_F, dtype=float)
    eta0 = (d + 2) / 8.0 * math.gamma(d / 2.0) * math.pi ** (-(d - 1) / 2.0) * np.sqrt(
        grain_mass(r_F, rho) * _temperature(T)) * sigma ** (1 - d)  # the elastic dilute viscosity
    chi = pair_correlation(D, nu)
    nu_eta = 3.0 / (4.0 * d) * chi * (1.0 - e + 2.0 * d / 3.0) * (1.0 + e) * (1.0 + 7.0 * a2 / 16.0)
    eta_k = (1.0 - 2.0 ** (d - 2) / (d + 2) * (1.0 + e) * (1.0 - 3.0 * e) * nu * chi) / (nu_eta - 0.5 * zeta)
    bulk = 2.0 ** (2 * d + 1) / (math.pi * (d + 2)) * nu**2 * chi * (1.0 + e) * (1.0 - a2 / 16.0)
    return eta0 * (eta_k * (1.0 + 2.0 ** (d - 1) / (d + 2) * nu * chi * (1.0 + e)) + d / (d + 2.0) * bulk)


# --------------------------------------------------------------------------
# Grain-intruder collisions (the ladder's "surface" level)
# --------------------------------------------------------------------------
def intruder_contact_value(D: int, nu, phi):
    """Contact value chi_FI of the grain-intruder pair correlation, the intruder infinitely dilute.

    With R = sigma_F sigma_I / (sigma_F (sigma_F + sigma_I)) = phi / (1 + phi) (sigma the diameters):

    - D = 3, Boublik (1970), Mansoori, Carnahan, Starling & Leland (1971), J. Chem. Phys. 54,
      1523 (BMCSL): chi = 1/(1-nu) + 3 nu R/(1-nu)^2 + 2 nu^2 R^2/(1-nu)^3;
    - D = 2, Jenkins & Mancini (1987), J. Appl. Mech. 54, 27 (the form Garzo and co-workers
      use for disc mixtures): chi = 1/(1-nu) + (9/8) nu R/(1-nu)^2.

    At phi = 1 both reduce to the paper's g0, Eq. (Carnahan) and Eq. (Verlet).
    """
    nu = np.asarray(nu, dtype=float)
    R = np.asarray(phi, dtype=float) / (1.0 + np.asarray(phi, dtype=float))
    if D == 2:
        return 1.0 / (1.0 - nu) + 9.0 / 8.0 * nu * R / (1.0 - nu) ** 2
    return 1.0 / (1.0 - nu) + 3.0 * nu * R / (1.0 - nu) ** 2 + 2.0 * (nu * R) ** 2 / (1.0 - nu) ** 3


def intruder_temperature_ratio(e, phi):
    """T_I / T of a free intruder of mass phi^3 m_F among grains at temperature T, steady state.

    Zero mean energy gain of the intruder in grain-intruder collisions of Maxwellian
    velocities (grains at T, intruder at T_I, restitution e):
    T_I / T = (1 + e) m_I / ((1 - e) m_F + 2 m_I). 1 at e = 1; (1 + e)/2 for m_I >> m_F.
    """
    e = np.asarray(e, dtype=float)
    m = np.asarray(phi, dtype=float) ** 3
    return (1.0 + e) * m / ((1.0 - e) + 2.0 * m)


def intruder_loss(D: int, nu, T, e, phi, r_F, rho, intruder: str = "free"):
    """Energy per unit time [erg/s] dissipated in collisions of grains with the intruder.

    Grains of number density n and temperature T at contact, contact value chi of
    :func:`intruder_contact_value`, contact distance sigma = r_I + r_F, Maxwellian
    velocities, restitution e:

        P = Omega_D sigma^{D-1} n chi (1 - e^2) m_red s^3 / sqrt(2 pi),   s^2 = T/m_F + T_I/m_I,

    m_red = m_F m_I / (m_F + m_I), the mean of (1/2) m_red (1 - e^2) g_n^2 over the collision
    rate (the rate of Eq. (freqI) with sigma for r_I). ``intruder="free"``: T_I of
    :func:`intruder_temperature_ratio`; ``"held"``: immovable (m_red = m_F, s^2 = T/m_F).
    """
    check_choice("intruder", intruder, ("free", "held"))
    T = _temperature(T)
    m_F = grain_mass(r_F, rho)
    sigma = (np.asarray(phi, dtype=float) + 1.0) * np.asarray(r_F, dtype=float)
    if intruder == "held":
        m_red, s2 = m_F, T / m_F
    else:
        m_I = np.asarray(phi, dtype=float) ** 3 * m_F
        m_red = m_F * m_I / (m_F + m_I)
        s2 = T / m_F + intruder_temperature_ratio(e, phi) * T / m_I
    n = number_density(D, nu, r_F)
    return (omega_D(D) * sigma ** (D - 1) * n * intruder_contact_value(D, nu, phi) * one_minus_e2(e)
            * m_red * s2**1.5 / _SQRT_2PI)

