"""The drag on the intruder: Eq. (drag)'s Stokes law against kinetic theory (docs/dem-drag.md).

(Eqmov) resists the intruder's motion with the Stokes drag of Eq. (drag), F = 6 pi mu r_I u,
mu = mu0 T0^{1/2} of Appendix A. That law is the hydrodynamic limit of a sphere much larger
than the fluid's mean free path, with the fluid sticking to its surface. The paper's intruder is
2 to 8 grains in radius in a gas whose mean free path is a fraction of a grain: between that
limit and the kinetic one, a heavy tracer struck by grains that have not felt it. Each model is
a friction coefficient zeta [g/s in D = 3] with F = zeta u, a function of a :class:`Scene` (its
nu, its T0 as the gas's temperature, phi, e, r_F, rho); ``DRAG_MODELS``:

- ``paper``: zeta = 6 pi mu r_I, Eq. (drag) as printed, with Appendix A's mu (stick);
- ``slip``: zeta = 4 pi mu r_I, the same sphere with perfect slip (smooth grains exert no
  tangential stress on a smooth intruder);
- ``kinetic``: the Enskog friction of a heavy tracer (:func:`zeta_kinetic`);
- ``parallel``: 1/zeta = 1/zeta_kinetic + 1/zeta_slip (:func:`zeta_parallel`).

The Stokes forms take a viscosity level (:data:`brazilnut.kinetic.KINETIC_LEVELS`): ``exact``
is Appendix A's (the paper's, at every e), ``inelastic`` the inelastic Enskog viscosity of
:func:`brazilnut.kinetic.shear_viscosity`; both agree at e = 1.

In D = 2 Eq. (drag) is evaluated as printed, 6 pi mu r_I with the 2D viscosity mu [g/s]: a
number of units g cm / s, not a friction (the Stokes paradox: a steady Stokes flow past a disc
does not exist), so only its shape in phi can be compared with a 2D drag (docs/errata.md).
"""

from __future__ import annotations

import math

import numpy as np

from ._checks import check_choice
from .kinetic import KINETIC_LEVELS, intruder_contact_value, shear_viscosity
from .scene import Scene, omega_D

DRAG_MODELS = ("paper", "slip", "kinetic", "parallel")

_SQRT_2PI = math.sqrt(2.0 * math.pi)


def viscosity(scene: Scene, level: str = "exact"):
    """The grains' shear viscosity at the scene's nu and T0 (:func:`brazilnut.kinetic.shear_viscosity`)."""
    return shear_viscosity(scene.D, scene.nu, scene.T0, scene.e, scene.r_F, scene.rho, level)


def zeta_paper(scene: Scene, level: str = "exact"):
    """zeta = 6 pi mu r_I, Eq. (drag) (stick), mu at the scene's nu and T0 [g/s in D = 3]."""
    return 6.0 * math.pi * viscosity(scene, level) * scene.r_I


def zeta_slip(scene: Scene, level: str = "exact"):
    """zeta = 4 pi mu r_I, Stokes's sphere with perfect slip [g/s in D = 3]."""
    return 4.0 * math.pi * viscosity(scene, level) * scene.r_I


def zeta_kinetic(scene: Scene):
    """The Enskog friction of a heavy tracer [g/s], with the inelastic collisions' momentum transfer.

        zeta = (4 Omega_D / (D sqrt(2 pi))) sigma^{D-1} n g_IF sqrt(m_red T) (1 + e)/2,

    sigma = r_I + r_F the contact distance, n the grains' number density, g_IF the grain-intruder
    contact value the ladder uses (:func:`brazilnut.kinetic.intruder_contact_value`), m_red =
    m_F m_I / (m_F + m_I), T the scene's T0. D = 3: (8/3) sqrt(2 pi m_red T) n g_IF sigma^2, the
    first Chapman-Enskog approximation of a tracer's friction, zeta = T / D_12 with
    D_12 = 3 / (8 n sigma^2 g) (T / (2 pi m_red))^{1/2} (Chapman & Cowling, The Mathematical
    Theory of Non-Uniform Gases, with Enskog's g); in the dilute limit it is Epstein's drag on a
    specularly reflecting sphere (Phys. Rev. 23, 710 (1924)). D = 2: 2 sqrt(2 pi m_red T) n g_IF
    sigma, derived here as the same momentum-transfer integral over a circle (the test integrates
    it numerically); for equal discs (m_red = m_F / 2) it gives D = T / zeta =
    (1 / (2 n sigma g)) (T / (pi m_F))^{1/2}, the Enskog self-diffusion coefficient of hard discs
    in the form quoted from Gass (J. Chem. Phys. 54, 1898 (1971)), not read here.

    Both D are -d F / d U of specular collisions of Maxwellian grains with a sphere (circle)
    moving at U (tests/test_drag.py integrates it). An inelastic collision transfers (1 + e)/2
    of an elastic one's normal momentum: hence the factor (1 + e)/2 (the intruder's own lower
    temperature at e < 1 is left out, as in the form the paper would need).
    """
    D = scene.D
    sigma = scene.r_I + scene.r_F
    m_red = scene.m_F * scene.m_I / (scene.m_F + scene.m_I)
    g = intruder_contact_value(D, scene.nu, scene.phi)
    return (4.0 * omega_D(D) / (D * _SQRT_2PI) * sigma ** (D - 1) * scene.n * g * np.sqrt(m_red * scene.T0)
            * 0.5 * (1.0 + np.asarray(scene.e, dtype=float)))


def zeta_parallel(scene: Scene, level: str = "exact"):
    """1/zeta = 1/zeta_kinetic + 1/zeta_slip: the kinetic and the hydrodynamic friction as two
    channels in series for the momentum (their mobilities add), the combination attributed to
    Hynes, Kapral & Weinberg for a smooth sphere in a hard-sphere fluid (J. Chem. Phys. 70, 1456
    (1979): the Enskog friction of the first collisions, the slip Stokes friction of the
    hydrodynamic modes). Provenance, plainly: no copy of that paper was at hand (the search corpus
    holds none); the form is taken as it is commonly quoted, and its limits are
    what is tested: below either, zeta_kinetic for a dilute gas (mu stays finite as n -> 0) and
    zeta_slip for a large intruder (zeta_kinetic grows as sigma^{D-1}, zeta_slip as r_I)."""
    return 1.0 / (1.0 / zeta_kinetic(scene) + 1.0 / zeta_slip(scene, level))


def drag_coefficient(scene: Scene, model: str, level: str = "exact"):
    """zeta of one of ``DRAG_MODELS`` (the Stokes forms with viscosity ``level``)."""
    check_choice("model", model, DRAG_MODELS)
    check_choice("level", level, KINETIC_LEVELS)
    if model == "paper":
        return zeta_paper(scene, level)
    if model == "slip":
        return zeta_slip(scene, level)
    if model == "kinetic":
        return zeta_kinetic(scene)
    return zeta_parallel(scene, level)


def reynolds_number(scene: Scene, U):
    """Re = n m_F U (2 r_I) / mu: the fluid's mass density (per volume in 3D, per area in 2D, as mu
    is), the intruder's diameter and Appendix A's viscosity at the scene (a drag is linear in U
    while Re << 1). In 3D n m_F = nu rho."""
    return scene.n * scene.m_F * np.asarray(U, dtype=float) * 2.0 * scene.r_I / viscosity(scene, "exact")
