"""The drag run's velocity statistics (brazilnut.dem.drag) on series whose answers are known.

An Ornstein-Uhlenbeck velocity (a Brownian particle of mass m, friction zeta, temperature T)
sampled exactly, v_{k+1} = a v_k + sqrt((1 - a^2) T / m) xi, a = exp(-h / tau), tau = m / zeta,
has D = T / zeta = T tau / m and <v^2> = T / m per component in closed form: the estimators
must return them within their own errors, and their errors must be the spread they show over
independent series (not smaller: an error bar that is too small makes every later verdict too
strict, one too large makes them empty).
"""

import math

import numpy as np
import pytest

from brazilnut.dem.drag import (autocorrelation, block_mean, diffusion_coefficient, drift, integral_error,
                                intruder_temperature, mean_error)


def ou_series(n, h, tau, T, m, D, rng, drift_x=0.0):
    a = math.exp(-h / tau)
    s = math.sqrt((1 - a * a) * T / m)
    v = np.empty((n, D))
    v[0] = rng.normal(0, math.sqrt(T / m), D)
    noise = rng.normal(0, s, (n, D))
    for k in range(1, n):
        v[k] = a * v[k - 1] + noise[k]
    v[:, 0] += drift_x
    return v


def test_the_autocorrelation_is_the_direct_average_over_pairs_of_samples():
    rng = np.random.default_rng(3)
    v = rng.normal(size=(37, 3)) + 0.4
    dv = v - v.mean(axis=0)
    direct = [np.mean([dv[t] @ dv[t + k] for t in range(37 - k)]) / 3 for k in range(6)]
    # FFT against a direct sum of products: rounding only (1e-12 relative of terms of order 1)
    np.testing.assert_allclose(autocorrelation(v, 5), direct, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("D, n", [(2, 40000), (3, 40000), (3, 3000)])
def test_an_ornstein_uhlenbeck_velocity_gives_its_diffusion_coefficient_and_temperature(D, n):
    """n = 3000 samples is 150 correlation times, a large intruder's run: the errors must hold there too."""
    h, tau, T, m = 1e-4, 2e-3, 100.0, 0.7
    z_D, z_T, z_U = [], [], []
    for seed in range(12):
        v = ou_series(n, h, tau, T, m, D, np.random.default_rng(seed))
        got = diffusion_coefficient(v, h)
        z_D.append((got["D_I"] - T * tau / m) / got["D_I_err"])
        T_I, T_err = intruder_temperature(v, m, blocks=10, max_lag=got["cutoff_lag"])
        z_T.append((T_I - T) / T_err)
        d = drift(v, np.zeros_like(v), blocks=10, max_lag=got["cutoff_lag"])
        z_U.append(d["U"] / d["U_err"])
        # the correlation time it reports is tau (to the run's statistics: 3 SE of D_I)
        assert abs(got["tau_v_s"] / tau - 1) < 3 * got["D_I_err"] / got["D_I"] + 0.05
    for z in (np.array(z_D), np.array(z_T), np.array(z_U)):
        # unbiased within the spread of 12 means (3 / sqrt(12) in units of one series' error)
        assert abs(z.mean()) < 3 / math.sqrt(12), z
        # the errors are the spread: the z-scores' spread is 1 within what 12 values allow
        # (chi-square with 11 degrees of freedom: 0.5 < s < 1.5 holds with 99.8 % probability)
        assert 0.5 < z.std(ddof=1) < 1.5, z


def test_a_drift_relative_to_the_bath_is_measured_and_the_transverse_drift_is_a_null():
    h, tau, T, m = 1e-4, 2e-3, 100.0, 0.7
    rng = np.random.default_rng(7)
    v_I = ou_series(40000, h, tau, T, m, 3, rng, drift_x=5.0)
    v_b = 0.3 + rng.normal(0, 4.0, (40000, 3))  # a bath drifting at 0.3 cm/s, noisy
    v_b[:, 1:] -= 0.3
    got = drift(v_I, v_b, blocks=10, max_lag=200)
    assert abs(got["U"] - 4.7) < 3 * got["U_err"]
    assert abs(got["v_bath"] - 0.3) < 3 * got["v_bath_err"]
    assert abs(got["U_perp"]) < 3 * got["U_perp_err"]
    # the drift's error is the Brownian one, sqrt(2 D / t) with D = T tau / m (within 50 %:
    # ten blocks estimate it with about a quarter's relative error)
    assert 0.5 < got["U_err"] / math.sqrt(2 * T * tau / m / (40000 * h)) < 1.5


def test_the_drift_of_the_intruder_is_not_its_temperature():
    h, tau, T, m = 1e-4, 2e-3, 100.0, 0.7
    v = ou_series(40000, h, tau, T, m, 3, np.random.default_rng(5), drift_x=30.0)
    T_I, T_err = intruder_temperature(v, m, blocks=10, max_lag=200)
    assert abs(T_I - T) < 3 * T_err


@pytest.mark.parametrize("blocks", [1, 0, 2.5, True])
def test_a_block_count_below_two_is_refused_naming_it(blocks):
    with pytest.raises(ValueError, match="blocks"):
        block_mean(np.ones(100), blocks)


def test_too_few_samples_for_the_blocks_are_refused():
    with pytest.raises(ValueError, match="samples"):
        block_mean(np.ones(7), 4)


def test_the_mean_error_of_a_correlated_series_is_the_closed_form_of_an_ar1_process():
    """AR(1), x_k = a x_{k-1} + noise: Var(mean) -> (sigma^2 / n)(1 + a)/(1 - a) for n >> 1/(1 - a)."""
    a, n = 0.9, 200000
    rng = np.random.default_rng(11)
    x = ou_series(n, 1.0, -1.0 / math.log(a), 1.0, 1.0, 1, rng)[:, 0]
    # 5 %: the estimate's own noise at 200000 samples and a cutoff of 200 lags is about 2 %
    assert abs(mean_error(x, 200) / math.sqrt((1 + a) / (1 - a) / n) - 1) < 0.05


def test_the_integral_error_of_an_exponential_autocorrelation_is_what_direct_repetition_shows():
    """The Gaussian-process variance of the trapezoid integral, computed from the exact C, against the
    spread of the integral over 200 independent series (direct repetition, no formula shared)."""
    h, tau, n, L = 1.0, 10.0, 4000, 100
    C = np.exp(-np.arange(L + 1) * h / tau)
    predicted = integral_error(C, h, n, 1)
    rng = np.random.default_rng(2)
    values = []
    for _ in range(200):
        v = ou_series(n, h, tau, 1.0, 1.0, 1, rng)
        c = autocorrelation(v, L)
        values.append(h * (c.sum() - 0.5 * (c[0] + c[-1])))
    # 200 values estimate a standard deviation to about 5 %; 15 % allows three of those
    assert abs(np.std(values, ddof=1) / predicted - 1) < 0.15
