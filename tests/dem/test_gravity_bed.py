"""The bed under gravity without the engine: its checks, its LAMMPS input's structure, and the
measurement's pieces against references independent of them (numerical integration, exact
laws of synthetic gases and trajectories whose forces are known)."""

import math

import numpy as np
import pytest
from scipy import integrate

from brazilnut.dem import gravity_analysis as ga
from brazilnut.dem import gravity_input
from brazilnut.dem.gravity import GravityBed, enskog_collision_time

BED = dict(D=2, drive="bath", phi=2.0, s=0.5, e=0.85, seed=1)


# -- the bed ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("change, key", [
    (dict(D=4), "D"), (dict(drive="shaken"), "drive"), (dict(mode="tilt"), "mode"), (dict(phi=0.5), "phi"),
    (dict(e=1.2), "e"), (dict(s=0.0), "s"), (dict(seed=0), "seed"), (dict(n_grains=5), "n_grains"),
    (dict(width_d=6.0), "width_d"), (dict(dt_fraction=0.7), "dt_fraction"), (dict(hold_d=0.9), "hold_d"),
    (dict(hold_d=200.0), "hold_d"), (dict(n_grains=40000), "n_grains"), (dict(warmup_s=1e-4, chunk_s=0.001, frame_every_s=0.001), "warmup_s"),
    (dict(drive="vibrated", Gamma=0.5), "Gamma"), (dict(mode="friction", push_g=2.0), "push_g"),
    (dict(mode="release", releases=0), "releases"), (dict(kn=float("nan")), "kn"), (dict(n_grains=300.0), "n_grains"),
    (dict(sim_time_s=1.2), "sim_time_s"),
])
def test_a_bed_the_engine_cannot_be_asked_for_is_refused_naming_its_key(change, key):
    with pytest.raises(ValueError, match=f"{key} = "):
        GravityBed(**{**BED, **change})


def test_the_vibrated_floors_amplitude_is_gamma_g_over_omega_squared_and_the_intruder_starts_clear_of_it():
    bed = GravityBed(**{**BED, "drive": "vibrated", "Gamma": 40.0, "f_hz": 80.0})
    assert bed.amplitude == pytest.approx(40.0 * 981.0 / (2 * math.pi * 80.0) ** 2, rel=1e-12)
    assert bed.hold_height - bed.r_I == pytest.approx(bed.amplitude + 0.5 * bed.d, rel=1e-12)
    assert GravityBed(**BED).amplitude == 0.0


def test_the_schedule_is_whole_frames_and_chunks():
    bed = GravityBed(**{**BED, "mode": "release", "releases": 3})
    assert bed.warmup_steps % bed.chunk_steps == 0 and bed.frame_steps % bed.force_every == 0
    assert bed.dt <= bed.dt_fraction * bed.contact_time * (1 + 1e-12)
    times = bed.release_times()
    cycle = (bed.release_steps + bed.return_steps + bed.rest_steps) * bed.dt
    assert np.allclose(np.diff(times), cycle, rtol=1e-12)
    assert bed.total_s == pytest.approx(times[-1] + bed.release_s, abs=bed.frame_every_s)


def test_the_enskog_collision_time_is_the_mean_relative_speed_over_the_mean_free_path():
    """omega = n sigma_D chi <|g|>, <|g|> integrated here from the relative velocity's Maxwell
    distribution (variance 2T/m per component) instead of the closed form."""
    T, m, r, nu = 1.3, 1.4e-3, 0.05, 0.2
    s2 = 2 * T / m
    for D, measure, cross in ((2, math.pi * r**2, 2 * r), (3, 4 / 3 * math.pi * r**3, math.pi * (2 * r) ** 2)):
        density = (lambda g: g / s2 * math.exp(-g * g / (2 * s2))) if D == 2 else \
            (lambda g: math.sqrt(2 / math.pi) * g * g / s2**1.5 * math.exp(-g * g / (2 * s2)))
        mean_g = integrate.quad(lambda g: g * density(g), 0, math.inf)[0]
        chi = (1 - 7 * nu / 16) / (1 - nu) ** 2 if D == 2 else (1 - nu / 2) / (1 - nu) ** 3
        omega = nu / measure * cross * chi * mean_g
        assert enskog_collision_time(D, nu, T, r, m) == pytest.approx(1 / omega, rel=1e-9)


# -- the LAMMPS input --------------------------------------------------------------------------------
def _runs_and_fixes(text):
    """For every `run` line, the fixes defined (and not undone) before it, in order."""
    fixes, out = [], []
    for line in text.splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == "fix":
            fixes = [f for f in fixes if f[0] != w[1]] + [(w[1], w[3])]
        elif w[0] == "unfix":
            fixes = [f for f in fixes if f[0] != w[1]]
        elif w[0] == "run":
            out.append((int(w[1]), list(fixes)))
    return out


@pytest.mark.parametrize("mode, drive", [("steady", "bath"), ("release", "bath"), ("friction", "vibrated"),
                                         ("release", "vibrated")])
def test_enforce2d_is_the_last_fix_of_every_run_and_the_steps_add_up(mode, drive):
    bed = GravityBed(**{**BED, "mode": mode, "drive": drive, "releases": 3, "hold_d": 12.0})
    text = gravity_input.render(bed, "r")
    runs = _runs_and_fixes(text)
    assert sum(n for n, _ in runs) == bed.total_steps
    for _, fixes in runs:  # the last of the fixes that act on forces or velocities (not the averages)
        acting = [f for f in fixes if not f[1].startswith("ave/")]
        assert acting[-1] == ("plane", "enforce2d")
    assert all("units box" in ln for ln in text.splitlines() if ln.startswith("velocity        intruder"))


def test_the_bath_acts_on_the_grains_only_and_the_intruders_floor_is_stiffer_by_its_mass():
    bed = GravityBed(**BED)
    text = gravity_input.render(bed, "r")
    bath = [ln for ln in text.splitlines() if "langevin" in ln]
    assert len(bath) == 1 and bath[0].split()[2] == "grains"
    floor = [ln for ln in text.splitlines() if "floorI intruder wall/gran" in ln][0]
    assert float(floor.split()[6]) == pytest.approx(bed.kn * bed.m_I / bed.m_F, rel=1e-12)
    vibrated = gravity_input.render(GravityBed(**{**BED, "drive": "vibrated"}), "r")
    assert "langevin" not in vibrated and vibrated.count("wiggle y") == 2


def test_the_friction_run_pushes_the_intruder_and_in_the_vibrated_drive_the_grains_carry_the_opposite_force():
    for drive in ("bath", "vibrated"):
        bed = GravityBed(**{**BED, "mode": "friction", "drive": drive, "hold_d": 10.0})
        lines = gravity_input.render(bed, "r").splitlines()
        push = [ln.split() for ln in lines if " addforce " in ln]
        total = sum(float(w[4]) * (bed.n_grains if w[2] == "grains" else 1) for w in push)
        assert float(push[0][4]) == pytest.approx(bed.push_g * bed.m_I * bed.g, rel=1e-12)
        assert total == pytest.approx(0.0 if drive == "vibrated" else bed.push_force, abs=1e-9 * bed.push_force)


def test_the_histograms_bins_are_the_profiles_bins():
    bed = GravityBed(**{**BED, "drive": "vibrated"})
    line = [ln for ln in gravity_input.render(bed, "r").splitlines() if "ave/histo/weight" in ln][0].split()
    lo, hi, n = float(line[7]), float(line[8]), int(line[9])
    edges = bed.height_edges
    assert (lo, hi, n) == (edges[0], edges[-1], len(edges) - 1)


# -- the gas's profiles -------------------------------------------------------------------------------
@pytest.mark.parametrize("D", [2, 3])
def test_each_grains_overlap_with_the_slabs_is_exact_and_sums_to_the_grain(D):
    rng = np.random.default_rng(1)
    edges = np.arange(-0.1, 1.05, 0.05)
    a = rng.uniform(0.03, 0.08, 20)
    z = rng.uniform(0.1, 0.9, 20)
    w = ga.slab_overlap(z, a, edges, D)
    whole = math.pi * a**2 if D == 2 else 4 / 3 * math.pi * a**3
    np.testing.assert_allclose(w.sum(axis=0), whole, rtol=1e-12)
    # the cross-section at height y integrated over the slab; in 2D the chord 2 sqrt(r^2 - (y - c)^2)
    # with y = c + r sin(t), so that the integrand is smooth where the chord vanishes
    def reference(lo, hi, c, r):
        lo, hi = max(lo, c - r), min(hi, c + r)
        if hi <= lo:
            return 0.0
        if D == 3:
            return integrate.quad(lambda y: math.pi * (r * r - (y - c) ** 2), lo, hi)[0]
        t = [math.asin(max(-1.0, min(1.0, (x - c) / r))) for x in (lo, hi)]
        return integrate.quad(lambda u: 2 * r * r * math.cos(u) ** 2, *t)[0]

    for i in range(0, 20, 3):
        for b in range(len(edges) - 1):
            ref = reference(edges[b], edges[b + 1], z[i], a[i])
            assert w[b, i] == pytest.approx(ref, abs=1e-12 * whole[i])


def _isothermal_atmosphere(rng, n, frames, T, m, g, D, width):
    """Ideal point-like gas in equilibrium under gravity: heights from exp(-m g z / T), Maxwell velocities."""
    z = rng.exponential(T / (m * g), (frames, n))
    v = rng.normal(0, math.sqrt(T / m), (frames, n, D))
    return z, v


def test_an_ideal_atmosphere_measures_its_temperature_and_its_pressure_carries_the_weight_above():
    """No contacts: p_zz = n T, which in equilibrium is the weight of the gas above (dp/dz = -n m g)."""
    rng = np.random.default_rng(2)
    T, m, g, D, W, n, F = 1.3, 1.4e-3, 981.0, 2, 4.0, 300, 400
    z, v = _isothermal_atmosphere(rng, n, F, T, m, g, D, W)
    edges = np.arange(0, 40 * 0.1 + 1e-9, 0.05)
    sums = {k: np.zeros((20, len(edges) - 1)) for k in ga.SUM_KEYS}
    for f in range(F):
        one = ga.frame_sums(z[f], v[f], np.full(n, m), np.full(n, 1e-6), np.zeros(n), np.zeros(n), edges, D)
        for k in ga.SUM_KEYS:
            sums[k][f // 20] += one[k]
    prof = ga.gas_profiles(sums, np.full(20, 20.0), edges, W, D)
    dense = prof["n"] * W * 0.05 * F > 2000  # bins holding more than 2000 samples
    for key in ("T_h", "T_z"):
        zscore = (prof[key][dense] - T) / prof[key + "_err"][dense]
        assert np.mean(np.abs(zscore) < 3) > 0.9, key
    weight = g * prof["mass_above"]
    zscore = (prof["p_zz"] - weight)[dense] / np.hypot(prof["p_zz_err"], g * prof["mass_above_err"])[dense]
    assert np.mean(np.abs(zscore) < 3) > 0.9
    assert abs(np.mean(zscore)) < 1.0
    # the balance between two heights of the bulk holds whatever pushes on the gas from above (a ceiling)
    pushed = {**prof, "p_zz": prof["p_zz"] + 0.2 * np.nanmax(prof["p_zz"])}
    zeros = np.zeros(len(dense))
    balance, _ = ga.momentum_balance(pushed, None, g, zeros, zeros, 0.0, W, dense)
    assert balance["balance_bins"] > 10 and balance["balance_chi2"] < 2 and balance["balance_rms_rel"] < 0.05


def test_a_correlation_time_is_that_of_an_ar1_series():
    rng = np.random.default_rng(3)
    rho, n, dt = 0.9, 200_000, 0.01
    x = np.empty(n)
    x[0] = 0
    noise = rng.normal(size=n)
    for i in range(1, n):
        x[i] = rho * x[i - 1] + noise[i]
    assert ga.correlation_time(x, dt) == pytest.approx(dt * (1 + rho) / (1 - rho), rel=0.1)


# -- the intruder ------------------------------------------------------------------------------------
def test_the_momentum_balance_gives_the_force_that_holds_a_barometric_intruder():
    """Heights exp(-(z - z0)/lambda) and v_z Maxwell at <v_z^2> = c, independent: the steady balance
    d(P c)/dz = P (F/m - g) gives F / (m g) = 1 - c / (g lambda) at every height."""
    rng = np.random.default_rng(4)
    g, lam, c, z0, n = 981.0, 0.3, 0.5 * 981.0 * 0.3, 0.2, 400_000
    z = z0 + rng.exponential(lam, n)
    vz = rng.normal(0, math.sqrt(c), n)
    edges = np.arange(0, 2.0, 0.05)
    prof = ga.intruder_profiles(z, vz, edges, g, 10)
    centres = 0.5 * (edges[1:] + edges[:-1])
    ok = (centres > z0 + 0.1) & np.isfinite(prof["F_c_balance"]) & (centres < 1.0)
    zscore = (prof["F_c_balance"][ok] - 0.5) / prof["F_c_balance_err"][ok]
    assert ok.sum() > 10 and np.mean(np.abs(zscore) < 3) > 0.85
    share = ga.flight_gas_share(z, vz, 0.5, g, 10, 0.05)
    assert share["gas_share_flight"] == pytest.approx(0.5, abs=4 * share["gas_share_flight_err"] + 0.02)


def test_a_ball_thrown_by_the_floor_and_ballistic_in_between_carries_no_force_from_the_gas():
    """z(t) = v0 t - g t^2 / 2 sampled uniformly in time over its flights: F_c = 0 above the floor,
    the gas's share of its weight in flight is 0."""
    rng = np.random.default_rng(5)
    g, v0, n = 981.0, 100.0, 400_000
    t = rng.uniform(0, 2 * v0 / g, n)
    z, vz = 0.1 + v0 * t - 0.5 * g * t * t, v0 - g * t
    share = ga.flight_gas_share(z, vz, 0.5, g, 10, 0.05)
    assert abs(share["gas_share_flight"]) < 4 * share["gas_share_flight_err"] + 0.02
    prof = ga.intruder_profiles(z, vz, np.arange(0, 5.2, 0.1), g, 10)
    ok = np.isfinite(prof["F_c_balance"]) & (np.arange(51) * 0.1 + 0.05 > 0.6) & (np.arange(51) * 0.1 + 0.05 < 4.8)
    zscore = prof["F_c_balance"][ok] / prof["F_c_balance_err"][ok]
    assert np.mean(np.abs(zscore) < 3) > 0.85


def test_a_heavy_intruder_with_the_beds_momentum_conserved_has_the_grains_temperature_once_corrected():
    """Velocities drawn at one T and taken about the centre of mass: the intruder keeps (1 - m/M)
    of its share, which momentum_share undoes."""
    rng = np.random.default_rng(6)
    T, m, mI, n, F = 1.0, 1.0, 200.0, 300, 20000
    masses = np.r_[np.full(n, m), mI]
    v = rng.normal(0, 1, (F, n + 1)) * np.sqrt(T / masses)
    v -= (v * masses).sum(axis=1, keepdims=True) / masses.sum()
    vh = v[:, -1:]
    bins = np.zeros(F, int)
    share = mI / masses.sum()
    ratio, err, _ = ga.temperature_ratio(vh, np.array([T]), bins, mI, 2, 10, share)
    assert ratio == pytest.approx(1.0, abs=4 * err)
    plain, plain_err, _ = ga.temperature_ratio(vh, np.array([T]), bins, mI, 2, 10, 0.0)
    assert 1 - plain > 10 * plain_err  # without the correction it reads (1 - m_I/M) of T


def test_a_release_at_constant_speed_gives_that_speed_and_the_window_follows_the_way_to_the_steady_height():
    rng = np.random.default_rng(7)
    tau = np.arange(0, 0.6001, 0.002)
    z0, zs, u = 0.2, 1.4, 4.0
    clean = np.minimum(z0 + u * tau, zs)
    z = clean[None, :] + rng.normal(0, 0.05, (20, len(tau)))
    out = ga.settling_velocity(tau, z, z0, zs, (0.2, 0.7))
    assert out["u_s"] == pytest.approx(u, abs=4 * out["u_s_err"])
    assert out["window_lo_s"] == pytest.approx(0.2 * (zs - z0) / u, abs=0.02)
    assert out["window_hi_s"] == pytest.approx(0.7 * (zs - z0) / u, abs=0.02)
    falling = ga.settling_velocity(tau, 2 * z0 - z, z0, 2 * z0 - zs, (0.2, 0.7))
    assert falling["u_s"] == pytest.approx(-out["u_s"], rel=1e-9)


def test_a_dense_layer_over_a_dilute_one_is_condensed_and_an_atmosphere_is_not():
    centres = np.arange(0.025, 5, 0.05)
    P = np.exp(-centres)
    atmosphere = 0.35 * np.exp(-centres / 1.5)
    assert not ga.condensation(atmosphere, centres, 0.0, 0.1, P, 2)["condensed"]
    leidenfrost = 0.05 + 0.5 * np.exp(-((centres - 2.0) / 0.4) ** 2)
    result = ga.condensation(leidenfrost, centres, 0.0, 0.1, P, 2)
    assert result["condensed_layer"] and result["condensed"]
    frozen = ga.condensation(np.full_like(centres, 0.75), centres, 0.0, 0.1, P, 2)
    assert frozen["condensed_frozen"] and not frozen["condensed_layer"]


def test_grain_collisions_per_floor_contact_are_the_contact_rates_ratio():
    out = ga.contact_rates([0.02, 0.04], [0.01, 0.01], 1e-4, 2e-4)
    assert out["collisions_per_flight"] == pytest.approx((0.03 / 1e-4) / (0.01 / 2e-4), rel=1e-12)
    assert ga.contact_rates([0.1], [0.0], 1e-4, 2e-4)["collisions_per_flight"] == math.inf
