"""The drag's point table (common/confront/drag.py) on runs whose answers are known by hand: the
slope through zero, the r0 limit and its check, the phi exponent, the least model."""

import math

import numpy as np
import pandas as pd
import pytest

from common.confront.drag import evaluate, exponents, extrapolate_r0, slope_through_zero


def test_the_slope_through_zero_is_the_weighted_least_squares_mobility():
    """U = F / zeta with F = 1, 2 and U = 0.011, 0.018 (errors 0.001, 0.002): by hand,
    1/zeta = (1*0.011/1e-6 + 2*0.018/4e-6) / (1/1e-6 + 4/4e-6) = 0.0100 and
    var(1/zeta) = 1 / (2e6), so zeta = 100 and its error 100^2 / sqrt(2e6)."""
    zeta, err, chi2, dof = slope_through_zero([0.0, 1.0, 2.0], [0.3, 0.011, 0.018], [0.1, 0.001, 0.002])
    assert zeta == pytest.approx(100.0, rel=1e-12)
    assert err == pytest.approx(1e4 / math.sqrt(2e6), rel=1e-12)
    # residuals 0.001 and -0.002 in units of 0.001 and 0.002: 1 + 1
    assert chi2 == pytest.approx(2.0, rel=1e-9) and dof == 1


def _runs(points):
    """A runs table: one row per (D, phi, e, nu, r0, F, U, U_err) with everything else plausible."""
    rows = []
    for D, phi, e, nu, r0, F, U, U_err in points:
        zeta = F / U if F else math.nan
        rows.append(dict(D=D, phi=phi, e=e, nu_set=nu, r0_ratio=r0, force_dyn=F, U=U, U_err=U_err, zeta=zeta,
                         zeta_err=abs(F) * U_err / U**2 if F else math.nan, nu_near=nu, nu_near_err=0.001,
                         T_near_erg=100.0, T_near_err=1.0, n_grains=1000, nu_box=nu, r_F=0.1, rho=2.7, T_set_erg=100.0,
                         m_I_g=phi**3 * 4 / 3 * math.pi * 2.7e-3, m_F_g=4 / 3 * math.pi * 2.7e-3, r_I_cm=0.1 * phi,
                         drift_sigma=0.1, U_perp=0.0, U_perp_err=1.0, wall_s=1.0, v_bath=0.1, v_bath_err=0.05,
                         v_bath_expected=0.1, T_I_erg=100.0, T_I_err=2.0, D_I=1.0, D_I_err=0.1, tau_v_s=0.005,
                         zeta_einstein=100.0, zeta_einstein_err=10.0))
    return pd.DataFrame(rows)


def test_the_r0_limit_of_an_exact_bath_law_is_recovered_and_its_check_is_null():
    """zeta(r0) = 80 (1 + 0.6 r_I / r0) at r0 = 2, 4, 6 r_I: zeta_inf = 80, c = 0.6, and the third
    point lies on the line through the first two (check_sigma = 0)."""
    pts = []
    for r0 in (2.0, 4.0, 6.0):
        zeta = 80.0 * (1 + 0.6 / r0)
        pts += [(3, 4.0, 1.0, 0.25, r0, 0.0, 0.0, 1.0), (3, 4.0, 1.0, 0.25, r0, 900.0, 900.0 / zeta, 0.5)]
    table = evaluate(_runs(pts), 2.0)
    limit = table[~np.isfinite(table["r0_ratio"])].iloc[0]
    assert limit["zeta"] == pytest.approx(80.0, rel=1e-9)
    assert limit["c_bath"] == pytest.approx(0.6, rel=1e-9)
    assert abs(limit["check_sigma"]) < 1e-9 and limit["check_r0"] == 6.0
    # the limit carries the models at the r0 = 2 r_I point's shell, and its own relaxation time
    two = table[np.isclose(table["r0_ratio"], 2.0)].iloc[0]
    assert limit["zeta_paper"] == pytest.approx(two["zeta_paper"], rel=1e-12)
    assert limit["tau_dem_s"] == pytest.approx(two["m_I_g"] / 80.0, rel=1e-9)


def test_the_r0_limits_error_is_the_two_points_errors_propagated():
    """zeta_inf = (x2 z1 - x1 z2) / (x2 - x1): with x = 1/2, 1/4 its variance is 4 s2^2 + s1^2."""
    pts = [(3, 4.0, 1.0, 0.25, 2.0, 900.0, 900.0 / 110.0, 0.3), (3, 4.0, 1.0, 0.25, 4.0, 900.0, 900.0 / 95.0, 0.3)]
    table = evaluate(_runs(pts), 2.0)
    two, four = (table[np.isclose(table["r0_ratio"], r)].iloc[0] for r in (2.0, 4.0))
    limit = extrapolate_r0(table[np.isfinite(table["r0_ratio"])]).iloc[0]
    assert limit["zeta"] == pytest.approx(2 * four["zeta"] - two["zeta"], rel=1e-12)
    assert limit["zeta_err"] == pytest.approx(math.hypot(2 * four["zeta_err"], two["zeta_err"]), rel=1e-12)


def test_the_exponent_of_a_power_law_is_its_power_for_the_dem_and_for_a_model():
    t = pd.DataFrame({"phi": [2.0, 4.0, 8.0], "zeta": [10 * 2.0**1.5, 10 * 4.0**1.5, 10 * 8.0**1.5],
                      "zeta_err": [1.0, 2.0, 5.0], "zeta_model": [3 * 2.0, 3 * 4.0, 3 * 8.0]})
    fits = exponents(t, ["zeta_model"])
    assert fits["zeta"][0] == pytest.approx(1.5, rel=1e-12)
    assert fits["zeta_model"][0] == pytest.approx(1.0, rel=1e-12)
    assert fits["zeta"][1] > 0


def test_the_least_model_is_the_first_within_the_criterion_and_none_when_none_is():
    # a point whose measured zeta equals its own kinetic model's: kinetic is the least model
    # unless a model before it in the list agrees too
    probe = evaluate(_runs([(3, 4.0, 1.0, 0.25, 2.0, 0.0, 0.0, 1.0), (3, 4.0, 1.0, 0.25, 2.0, 900.0, 9.0, 0.5)]), 2.0)
    zk = float(probe["zeta_kinetic"].iloc[0])
    exact = evaluate(_runs([(3, 4.0, 1.0, 0.25, 2.0, 0.0, 0.0, 1.0),
                            (3, 4.0, 1.0, 0.25, 2.0, 900.0, 900.0 / zk, 1e-4)]), 2.0)
    assert exact["least_model"].iloc[0] == "kinetic"
    far = evaluate(_runs([(3, 4.0, 1.0, 0.25, 2.0, 900.0, 900.0 / (10 * zk), 1e-4)]), 2.0)
    assert far["least_model"].iloc[0] == "none"
