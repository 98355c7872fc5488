"""Grain-fluid properties of the small grains (Sec. II and Appendix A of the paper).

Pair correlation, equation-of-state factor, transport-coefficient prefactors
kappa0 and mu0, and the dissipation factors xi_F and xi_I. CGS units.
"""

from __future__ import annotations

import math

import numpy as np

from .scene import Scene, grain_mass, number_density, omega_D

__all__ = [
    "omega_D",
    "pair_correlation",
    "pair_correlation_derivative",
    "eos_factor",
    "eos_factor_derivative",
    "kappa0",
    "kappa0_of",
    "xi_F_of",
    "mu0",
    "mu0_of",
    "xi_F",
    "xi_I",
    "one_minus_e2",
]

_SQRT_2PI = math.sqrt(2.0 * math.pi)


def pair_correlation(D: int, nu):
    """Pair correlation at contact g0(nu): Eq. (Verlet) for D = 2, Eq. (Carnahan) for D = 3."""
    nu = np.asarray(nu, dtype=float)
    if D == 2:
        return (1.0 - 7.0 / 16.0 * nu) / (1.0 - nu) ** 2
    return (2.0 - nu) / (2.0 * (1.0 - nu) ** 3)


def pair_correlation_derivative(D: int, nu):
    """d g0 / d nu of Eqs. (Verlet) and (Carnahan), differentiated by hand."""
    nu = np.asarray(nu, dtype=float)
    if D == 2:
        return (25.0 - 7.0 * nu) / (16.0 * (1.0 - nu) ** 3)
    return (5.0 - 2.0 * nu) / (2.0 * (1.0 - nu) ** 4)


def eos_factor(D: int, nu):
    """f(nu) in p = (1+e)/2 n T_g f(nu), Eq. (eqstate): f = 1 + (Omega_D / 2D) n g0 (2 r_F)^D.

    With nu = Omega_D n r_F^D / D this is f = 1 + 2^{D-1} nu g0(nu). For D = 3 it is
    the Carnahan-Starling factor with (1 - nu)^3; Appendix B prints (1 - nu^3)
    (erratum; the printed 3D C(nu) follows from (1 - nu)^3).
    """
    return 1.0 + 2.0 ** (D - 1) * np.asarray(nu, dtype=float) * pair_correlation(D, nu)


def eos_factor_derivative(D: int, nu):
    """d f / d nu for :func:`eos_factor`."""
    nu = np.asarray(nu, dtype=float)
    return 2.0 ** (D - 1) * (pair_correlation(D, nu) + nu * pair_correlation_derivative(D, nu))


def one_minus_e2(e):
    """1 - e^2 computed as (1 - e)(1 + e): exact 1 - e keeps nearly elastic grains accurate."""
    e = np.asarray(e, dtype=float)
    return (1.0 - e) * (1.0 + e)


def _G(scene: Scene):
    return scene.nu * pair_correlation(scene.D, scene.nu)


def kappa0_of(D: int, nu, r_F, rho):
    """:func:`kappa0` as a function of plain arrays (nu, r_F [cm], rho [g cm^-3]), Eq. (k1).

    The same expression with n and m_F from :func:`brazilnut.scene.number_density` and
    :func:`brazilnut.scene.grain_mass`; nu may be any value in 0 < nu < 1 (no Scene check),
    which the model ladder's solvers need while they iterate.
    """
    nu = np.asarray(nu, dtype=float)
    G = nu * pair_correlation(D, nu)
    base = number_density(D, nu, r_F) * np.asarray(r_F, dtype=float) * np.sqrt(math.pi / grain_mass(r_F, rho))
    if D == 2:
        return 3.0 * base * (1.0 + 1.0 / (3.0 * G) + 0.75 * (1.0 + 16.0 / (9.0 * math.pi)) * G)
    return 15.0 / 8.0 * base * (1.0 + 5.0 / (24.0 * G) + 1.2 * (1.0 + 32.0 / (9.0 * math.pi)) * G)


def kappa0(scene: Scene):
    """Prefactor of the thermal conductivity kappa = kappa0 T_g^{1/2}, Appendix A, Eq. (k1).

    D = 2: 3 n r_F (pi/m_F)^{1/2} [1 + 1/(3G) + (3/4)(1 + 16/(9 pi)) G];
    D = 3: (15/8) n r_F (pi/m_F)^{1/2} [1 + 5/(24G) + (6/5)(1 + 32/(9 pi)) G]; G = nu g0.
    """
    return kappa0_of(scene.D, scene.nu, scene.r_F, scene.rho)


def mu0_of(D: int, nu, r_F, rho):
    """:func:`mu0` as a function of plain arrays (nu, r_F [cm], rho [g cm^-3]), Appendix A.

    The same expression with n and m_F from :func:`brazilnut.scene.number_density` and
    :func:`brazilnut.scene.grain_mass`; no Scene check on nu, as for :func:`kappa0_of`.
    """
    nu = np.asarray(nu, dtype=float)
    G = nu * pair_correlation(D, nu)
    base = number_density(D, nu, r_F) * np.asarray(r_F, dtype=float) * np.sqrt(math.pi * grain_mass(r_F, rho))
    if D == 2:
        return 0.25 * base * (2.0 + 1.0 / G + (1.0 + 8.0 / math.pi) * G)
    return base / 3.0 * (1.0 + 5.0 / (16.0 * G) + 0.8 * (1.0 + 12.0 / math.pi) * G)


def mu0(scene: Scene):
    """Prefactor of the shear viscosity mu = mu0 T_g^{1/2}, Appendix A, Eq. (mu2D) and its 3D form.

    D = 2: (1/4) n r_F (pi m_F)^{1/2} [2 + 1/G + (1 + 8/pi) G];
    D = 3: (1/3) n r_F (pi m_F)^{1/2} [1 + 5/(16G) + (4/5)(1 + 12/pi) G].
    """
    return mu0_of(scene.D, scene.nu, scene.r_F, scene.rho)


def xi_F_of(D: int, nu, e, r_F, rho):
    """:func:`xi_F` as a function of plain arrays (nu, e, r_F [cm], rho [g cm^-3]), Eq. (gammaF).

    No Scene check on nu (0 < nu < 1 evaluates), as for :func:`kappa0_of`.
    """
    return (omega_D(D) / (2.0 * _SQRT_2PI) * one_minus_e2(e) * number_density(D, nu, r_F) ** 2
            * pair_correlation(D, nu) * (2.0 * np.asarray(r_F, dtype=float)) ** (D - 1)
            * np.sqrt(2.0 / grain_mass(r_F, rho)))


def xi_F(scene: Scene):
    """Dissipation factor of the small grains, gamma_F = xi_F T_g^{3/2}, Eq. (gammaF).

    xi_F = Omega_D / (2 sqrt(2 pi)) (1 - e^2) n^2 g0 (2 r_F)^{D-1} (2/m_F)^{1/2}.
    """
    return xi_F_of(scene.D, scene.nu, scene.e, scene.r_F, scene.rho)


def xi_I(scene: Scene):
    """Dissipation factor near the intruder, gamma_I = xi_I T_g^{3/2}, Eq. (gammaI) as printed.

    xi_I = Omega_D / (2 sqrt(2 pi)) (1 - e^2) (n/V) g0 (r_F + r_I)^{D-1} ((m_I + m_F)/(m_I m_F))^{1/2}.
    (gammaI) uses (r_F + r_I)^{D-1} where the collision frequency (freqI) has r_I^{D-1}
    (erratum); the printed (gammaI) is used.
    """
    D = scene.D
    reduced = np.sqrt((scene.m_I + scene.m_F) / (scene.m_I * scene.m_F))
    return (omega_D(D) / (2.0 * _SQRT_2PI) * one_minus_e2(scene.e) * scene.n / scene.V
            * pair_correlation(D, scene.nu) * (scene.r_F + scene.r_I) ** (D - 1) * reduced)
