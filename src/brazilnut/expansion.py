"""Thermal expansion coefficient alpha = C(nu) / T0 (Sec. IV and Appendix B)."""

from __future__ import annotations

import numpy as np

from ._checks import check_choice, scalar
from .fluid import eos_factor, eos_factor_derivative
from .scene import CLOSE_PACKING

EXPANSION_FORMS = ("printed", "corrected")


def expansion_C(D: int, nu, form: str = "printed"):
    """Density correction C(nu) of the thermal expansion coefficient alpha = C(nu)/T0.

    form="printed": Appendix B as printed,
        D = 2: C = (nu^2 + 8)^2 / ((nu^3 - 3 nu^2 - 8 nu - 8)(nu - 1)),
        D = 3: C = (nu^3 - nu^2 - nu - 1)(nu - 1) / (nu^4 - 4 nu^3 + 4 nu^2 + 4 nu + 1).
    form="corrected": from the equation of state (eqstate) p = (1+e)/2 n T_g f(nu)
        at constant p and N, alpha = -(1/n)(dn/dT_g)_p = f / ((f + nu f') T_g), so
        C = f / (f + nu f'), which tends to 1 as nu -> 0.

    Errata: the printed 2D C tends to 8, not 1, as nu -> 0 (it equals the
    corrected C times 8 f(nu)); the printed 3D C agrees with the corrected one
    (it follows from the Carnahan-Starling (1 - nu)^3, not the printed (1 - nu^3)).
    """
    if D not in (2, 3) or isinstance(D, bool):
        raise ValueError(f"D = {D!r} is outside the allowed values {{2, 3}}")
    check_choice("form", form, EXPANSION_FORMS)
    nu = np.asarray(nu, dtype=float)
    nu_max = CLOSE_PACKING[D]
    bad = ~((nu > 0) & (nu < nu_max))
    if np.any(bad):
        first = float(nu[bad][0]) if nu.ndim else float(nu)
        raise ValueError(f"nu = {first!r} is outside the allowed range 0 < nu < {nu_max:.6g} (close packing in D = {D})")
    if form == "corrected":
        f = eos_factor(D, nu)
        C = f / (f + nu * eos_factor_derivative(D, nu))
    elif D == 2:
        C = (nu**2 + 8.0) ** 2 / ((nu**3 - 3.0 * nu**2 - 8.0 * nu - 8.0) * (nu - 1.0))
    else:
        C = (nu**3 - nu**2 - nu - 1.0) * (nu - 1.0) / (nu**4 - 4.0 * nu**3 + 4.0 * nu**2 + 4.0 * nu + 1.0)
    return scalar(C)
