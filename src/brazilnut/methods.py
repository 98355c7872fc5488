"""The temperature field by a method of choice: ``method=`` of the public functions.

``method="closed-form"`` (the default) is :mod:`brazilnut.temperature`, the closed form
rearranged so that it neither overflows nor cancels; ``"closed-form-naive"`` is
:mod:`brazilnut.naive`, the printed formulas transcribed literally; ``"bvp"``,
``"shooting"`` and ``"finite-difference"`` are the numerical solvers of
:mod:`brazilnut.numerics`. Every method but the closed form exists only to race and check
it (docs/methods.md). This module sits above all three, so none of them imports it.
"""

from __future__ import annotations

import numpy as np

from . import naive, numerics, temperature
from ._checks import check_choice, scalar
from .scene import Scene
from .temperature import FIELDS

METHODS = ("closed-form", "closed-form-naive") + numerics.METHODS


def _check_method(method, options):
    check_choice("method", method, METHODS)
    if method in ("closed-form", "closed-form-naive") and options:
        raise ValueError(f"method={method!r} takes no options, got {sorted(options)}; "
                         "tol, rtol and n belong to 'bvp', 'shooting' and 'finite-difference'")


def _centre_temperatures(scene, field, method, options):
    if method == "closed-form-naive":
        return naive.centre_temperatures(scene, field)
    return numerics.centre_temperatures(scene, field, method, **options)


def temperature_ratio(scene: Scene, field: str = "linearised", method: str = "closed-form", **options):
    """tau = T1(0) / T2(0), the temperature ratio of Sec. III.C (Fig. 2).

    Depends on D, e, nu, phi, N and r0_ratio only. tau > 1 when lambda_I < lambda_F,
    tau = 1 exactly for e = 1. ``method`` other than "closed-form" is for
    comparison only (see brazilnut.naive and brazilnut.numerics).
    """
    check_choice("field", field, FIELDS)
    _check_method(method, options)
    if method == "closed-form":
        return temperature.temperature_ratio(scene, field)
    T1, T2 = _centre_temperatures(scene, field, method, options)
    return scalar(np.asarray(T1) / np.asarray(T2))


def temperature_difference(scene: Scene, field: str = "linearised", method: str = "closed-form", **options):
    """Delta T_g = T1(0) - T2(0) [erg], Eqs. (deltaT1) and (deltaT2).

    The closed form keeps full relative accuracy for nearly elastic grains and gives a
    correctly signed 0 where the Bessel arguments are huge; the other methods take the
    plain difference of T1(0) and T2(0). Zero for e = 1.
    """
    check_choice("field", field, FIELDS)
    _check_method(method, options)
    if method == "closed-form":
        return temperature.temperature_difference(scene, field)
    T1, T2 = _centre_temperatures(scene, field, method, options)
    return scalar(np.asarray(T1) - np.asarray(T2))


def temperature_profiles(scene: Scene, r, field: str = "linearised", method: str = "closed-form", **options):
    """(T1(r), T2(r)) [erg] for 0 <= r <= r0: Eqs. (Temp12D), (Temp22D), (Temp13D), (Temp23D).

    T1 is the temperature with the intruder (Fig. 1a), T2 without (Fig. 1b).
    ``r`` broadcasts against the scene's arrays.
    """
    check_choice("field", field, FIELDS)
    _check_method(method, options)
    if method == "closed-form":
        return temperature.temperature_profiles(scene, r, field)
    r = temperature.check_radius(scene, r)
    if method == "closed-form-naive":
        return naive.profiles(scene, r, field)
    return numerics.profiles(scene, r, field, method, **options)
