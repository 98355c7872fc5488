"""The confrontation of the intruder-under-gravity models with the bed under gravity
(workflow/scripts/common/confront/gravity_scene.py and gravity.py), piece by piece against hand cases, then the
committed tables against what must hold in them.

Hand cases: the excluded volume's slice weights (their moments against the disk's and the ball's),
the volume average (exact on a linear profile), the mean velocity across a window (closed form for
u linear in z), the gas's profile cut where the gas ends, the hydrostatic z_rel of an intruder in
an isothermal exponential atmosphere (closed form for P(z), integrated by scipy's quad), the
friction's Enskog scaling, and the least model of hand-made groups.
"""

import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import quad

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from common.confront import gravity as cg  # noqa: E402
from common.confront import gravity_scene as gs  # noqa: E402

from brazilnut import intruder as bi  # noqa: E402
from brazilnut.scene import grain_mass, number_density  # noqa: E402

R_F, RHO, G = 0.05, 2.7, 981.0
D_GRAIN = 2 * R_F


# ------------------------------------------------------------------ the excluded volume's kernel
@pytest.mark.parametrize("D", [2, 3])
@pytest.mark.parametrize("phi", [1.0, 4.0, 6.0])
def test_the_kernel_is_the_balls_measure_in_each_bin_normalised_and_symmetric(D, phi):
    # each weight against quad of the slice's measure (the chord 2 sqrt(sigma^2 - x^2) in 2D, the
    # disk pi (sigma^2 - x^2) in 3D) over its bin, over the ball's whole measure (pi sigma^2, 4/3 pi sigma^3)
    sigma, h = (phi + 1) * R_F, D_GRAIN / 2
    w = gs.excluded_volume_kernel(D, sigma, h)
    K = len(w) // 2
    slice_ = (lambda x: 2 * math.sqrt(max(sigma**2 - x**2, 0.0))) if D == 2 else (lambda x: math.pi * (sigma**2 - x**2))
    whole = math.pi * sigma**2 if D == 2 else 4 / 3 * math.pi * sigma**3
    for i, k in enumerate(range(-K, K + 1)):
        a, b = max(k * h - h / 2, -sigma), min(k * h + h / 2, sigma)
        ref = quad(slice_, a, b, epsabs=1e-15, epsrel=1e-12)[0] / whole if b > a else 0.0
        assert w[i] == pytest.approx(ref, rel=1e-9, abs=1e-15), k
    np.testing.assert_allclose(w, w[::-1], atol=1e-15)
    assert w.sum() == pytest.approx(1.0, abs=1e-14)


def test_the_volume_average_keeps_a_linear_profile_down_to_the_floor_and_a_constant_everywhere():
    # the ball's weights are symmetric, and below the first bin the profile goes on as its lowest
    # bins' straight line: a linear profile is its own average but in the top K bins (carried flat)
    kernel = gs.excluded_volume_kernel(2, 5 * R_F, D_GRAIN / 2)
    K = len(kernel) // 2
    z = np.linspace(0.0, 3.0, 61)
    np.testing.assert_allclose(gs.volume_average(3.0 - 0.7 * z, kernel)[:-K], (3.0 - 0.7 * z)[:-K], rtol=1e-13)
    np.testing.assert_allclose(gs.volume_average(np.full(61, 2.5), kernel), 2.5, rtol=1e-14)


# ------------------------------------------------------------------ the gas at the floor
def test_below_the_floors_layering_the_gas_is_the_fluid_above_carried_down():
    # an exponential gas above z_b with layers below it (nu doubling and halving bin by bin)
    z = np.arange(0.025, 3.0, 0.05)
    H, z_b = 0.9, 0.3
    nu = 0.3 * np.exp(-z / H)
    layered = np.where(z < z_b, nu * np.where(np.arange(len(z)) % 2, 2.0, 0.5), nu)
    T = 1.2 + 0.1 * z
    nu_out, T_out = gs.floor_gas(z, layered, np.where(z < z_b, 5.0, T), z_b, D_GRAIN)
    np.testing.assert_allclose(nu_out, nu, rtol=1e-12)  # ln nu is a line: its fit is exact
    np.testing.assert_allclose(T_out, T, rtol=1e-12)


def test_below_the_floors_layering_the_pressure_is_the_weight_of_the_gas_above():
    # p_zz from the per-atom stresses falls towards 0 at the floor; the weight above does not
    z = np.arange(0.025, 3.0, 0.05)
    weight = 100.0 * np.exp(-z / 0.9)
    p_zz = np.where(z < 0.3, 10.0 * z, weight + 3.0)  # the ceiling's push: a constant on top
    out = gs.floor_pressure(z, p_zz, weight, 0.3)
    np.testing.assert_allclose(out, weight + 3.0, rtol=1e-13)


# ------------------------------------------------------------------ the mean velocity over a window
def test_the_window_velocity_of_a_constant_u_is_u_and_of_a_linear_u_its_closed_form():
    z = np.linspace(1.0, 2.0, 9)
    assert gs.window_velocity(z, np.full(9, -0.3)) == pytest.approx(-0.3, rel=1e-14)
    # u = a + b z > 0: time = ln(u1/u0)/b, mean velocity = b (z1 - z0) / ln(u1/u0); the trapezoid
    # rule on 9 nodes of 1/u (a convex function) is within 1e-3 relative here
    u = 0.5 + 0.4 * z
    exact = 0.4 * 1.0 / math.log(u[-1] / u[0])
    assert gs.window_velocity(z, u) == pytest.approx(exact, rel=1e-3)
    # a window walked downward gives the same speed, of the same sign as u
    assert gs.window_velocity(z[::-1], u[::-1]) == pytest.approx(exact, rel=1e-3)


def test_a_velocity_that_changes_sign_in_the_window_stops_the_intruder_there():
    z = np.linspace(0.0, 1.0, 9)
    assert gs.window_velocity(z, 0.5 - z) == 0.0
    assert math.isnan(gs.window_velocity(z, np.r_[np.full(8, 0.1), np.nan]))


def test_the_release_window_is_the_stated_fractions_of_the_way_to_the_steady_height():
    r = pd.Series({"window_fractions": "0.2-0.7", "hold_d": 25.0, "z_steady_d": 5.0})
    lo, hi = gs.release_window(r, D_GRAIN)
    assert (lo, hi) == (pytest.approx((25 - 0.2 * 20) * D_GRAIN), pytest.approx((25 - 0.7 * 20) * D_GRAIN))


# ------------------------------------------------------------------ a synthetic run in an ideal atmosphere
def atmosphere(T=1.3, nu0=0.3, bins=240, empty_top=6, h=D_GRAIN / 2):
    """A run and its profile: an isothermal gas, nu = nu0 exp(-z/H), H = T/(m_F g), p = n T (ideal),
    bins h wide (the DEM's: d/2) from below the floor (empty) to an empty top."""
    m_F = float(grain_mass(R_F, RHO))
    H = T / (m_F * G)
    edges = -2 * h + h * np.arange(bins + 1)
    z = 0.5 * (edges[1:] + edges[:-1])
    nu = np.where(z > 0, nu0 * np.exp(-z / H), 0.0)
    nu[-empty_top:] = 0.0
    n = number_density(2, nu, R_F)
    T_z = np.where(nu > 0, T, np.nan)
    prof = pd.DataFrame({"run": "synthetic", "z_lo_cm": edges[:-1], "z_hi_cm": edges[1:], "z_cm": z, "nu": nu,
                         "T_z_erg": T_z, "T_h_erg": T_z, "p_zz": n * T, "P_intruder": np.where(nu > 0, 1.0, 0.0),
                         "F_c_balance": np.nan, "F_c_balance_err": np.nan, "F_c_lammps": np.nan,
                         "F_c_lammps_err": np.nan, "P_intruder_err": np.nan})
    z_F = float(np.sum(z * nu) / np.sum(nu))
    return prof, H, z_F


def run_row(phi, s, e=1.0, drive="bath", z_F=1.0, nu_at=0.2, reach=0.0):
    """A run's row; ``reach``: the floor's highest position (the vibrated floor's amplitude) [cm]."""
    return pd.Series({"run": "synthetic", "D": 2, "drive": drive, "e": e, "phi": phi, "s": s, "r_F": R_F, "rho": RHO,
                      "g": G, "n_grains": 300, "amplitude_cm": reach, "z_F_d": z_F / D_GRAIN, "nu_at_intruder": nu_at})


def test_the_gas_profile_starts_above_the_floor_and_ends_where_the_gas_does():
    prof, _, z_F = atmosphere()
    gas = gs.gas_profile(prof, run_row(4.0, 0.05, z_F=z_F))
    # the gas ends below a thousandth of its largest packing (nu0 exp(-z/H) is monotonic: one cut)
    kept = prof[(prof["z_cm"] > 0) & (prof["nu"] >= 1e-3 * prof["nu"].max())]
    np.testing.assert_array_equal(gas.z, kept["z_cm"].to_numpy())
    assert gas.z_F_mean == pytest.approx(z_F)
    # a bin without a temperature (no grain passed) ends it there, though grains are found above
    holed = prof.copy()
    holed.loc[holed.index[40], "T_z_erg"] = np.nan
    assert gs.gas_profile(holed, run_row(4.0, 0.05, z_F=z_F)).z[-1] == pytest.approx(holed["z_cm"].iloc[39])


def archimedes_error(phi, s, h):
    """The archimedes model's z_rel in an ideal isothermal atmosphere binned by h, less the closed form
    (in d): F_c = V_ex n m_F g, T_I = T, so P(z) ~ exp(-m_I g z / T - c V_ex n(z)) where the model sees
    the gas averaged over the excluded volume, n -> c n with c = sum_k w_k exp(-k h / H) (exact for an
    exponential away from the profile's ends: the intruder's reach starts 1 cm up, where the floor's
    reach puts it, above the bins the bottom's padding touches; the gas's top is far above it)."""
    T = 1.3
    prof, H, z_F = atmosphere(T=T, bins=int(round(400 * (D_GRAIN / 2) / h)), h=h)
    run = run_row(phi, s, z_F=z_F, reach=1.0)
    gas = gs.gas_profile(prof, run)
    scene = gs.intruder_scene(run, prof, gas)
    sigma = (phi + 1) * R_F
    w = gs.excluded_volume_kernel(2, sigma, h)
    k = np.arange(len(w)) - len(w) // 2
    c = float(w @ np.exp(-k * h / H))
    m_I = s * phi**3 * float(grain_mass(R_F, RHO))
    V_ex = math.pi * sigma**2
    n0 = float(number_density(2, 0.3, R_F))
    logP = lambda z: -m_I * G * z / T - c * V_ex * n0 * math.exp(-z / H)
    lo = gas.z[gas.z >= 1.0 + scene.r_I][0]
    hi = gas.z[-len(w) // 2 - 1]  # the top's padded bins differ from the exponential: stop below them
    ref = max(logP(z) for z in np.linspace(lo, hi, 2000))
    assert len(w) // 2 * h < lo - gas.z[0], "the floor's padding reaches the intruder"
    assert logP(hi) - ref < math.log(1e-6), "the intruder reaches the padded top"  # its share there moves z_rel < 1e-4 d
    Z = quad(lambda z: math.exp(logP(z) - ref), lo, gas.z[-1], limit=400)[0]
    mean = quad(lambda z: z * math.exp(logP(z) - ref), lo, gas.z[-1], limit=400)[0] / Z
    return gs.relative_height_d(scene, gas, "archimedes") - (mean - z_F) / D_GRAIN


@pytest.mark.parametrize("phi, s", [(4.0, 0.05), (4.0, 0.08), (2.0, 0.5), (6.0, 0.03), (3.0, 0.15)])
def test_archimedes_z_rel_in_an_ideal_atmosphere_converges_to_the_closed_form_as_the_bins_shrink(phi, s):
    # the library integrates P(z) on the bins by the trapezoid rule, its hard floor in the first bin:
    # an error O(h^2) that a quarter of the bins' width shrinks about sixteen-fold
    coarse, fine = (archimedes_error(phi, s, h) for h in (D_GRAIN / 2, D_GRAIN / 8))
    assert abs(coarse) < 0.05  # d, at the DEM's bins (d/2): a third of the smallest SE of a committed z_rel (0.14 d)
    assert abs(fine) < abs(coarse) / 8 + 1e-4


def test_at_e_1_the_intruders_own_temperature_is_the_gas_and_nonequipartition_is_archimedes():
    prof, _, z_F = atmosphere()
    run = run_row(4.0, 0.1, e=1.0, z_F=z_F)
    out = gs.predict_run(run, prof, with_threshold=False)
    assert out["nonequipartition"]["T_ratio"] == 1.0
    assert out["nonequipartition"]["z_rel_d"] == out["archimedes"]["z_rel_d"]


def test_a_heavy_intruder_sinks_and_a_light_one_rises_in_every_hydrostatic_model():
    prof, _, z_F = atmosphere()
    for s, sign in ((1.0, -1), (0.01, 1)):
        out = gs.predict_run(run_row(4.0, s, e=0.9, z_F=z_F), prof, with_threshold=False)
        assert all(out[m]["sign"] == sign for m in gs.HYDROSTATIC), (s, out)


def test_the_profile_threshold_is_where_the_models_z_rel_changes_sign():
    prof, _, z_F = atmosphere()
    run = run_row(4.0, 0.1, z_F=z_F)
    gas = gs.gas_profile(prof, run)
    scene = gs.intruder_scene(run, prof, gas)
    s_star = gs.profile_threshold(scene, gas, "archimedes")
    assert 1e-3 < s_star < 1e3
    assert gs.relative_height_d(scene, gas, "archimedes", s_star * 0.97) > 0
    assert gs.relative_height_d(scene, gas, "archimedes", s_star * 1.03) < 0


# ------------------------------------------------------------------ the friction
def test_the_enskog_rate_shape_scales_with_n_sqrt_T_and_one_plus_e():
    base = bi.MeasuredScene(D=2, drive="bath", e=0.8, phi=4.0, s=1.0, nu=0.2, T_erg=1.0, dnu_dz=0.0, dT_dz=0.0,
                            r_F=R_F, rho=RHO, g=G, N=300)
    from dataclasses import replace
    from brazilnut import kinetic

    chi = lambda nu: float(kinetic.intruder_contact_value(2, nu, 4.0))
    assert gs.enskog_rate_shape(replace(base, T_erg=4.0)) / gs.enskog_rate_shape(base) == pytest.approx(2.0, rel=1e-14)
    assert gs.enskog_rate_shape(replace(base, e=1.0)) / gs.enskog_rate_shape(base) == pytest.approx(2.0 / 1.8, rel=1e-14)
    ratio = gs.enskog_rate_shape(replace(base, nu=0.1)) / gs.enskog_rate_shape(base)
    assert ratio == pytest.approx(0.5 * chi(0.1) / chi(0.2), rel=1e-14)


# ------------------------------------------------------------------ the least model
def group_tables(signs, z_rel, z_err, s_star_dem=math.nan, s_star_err=math.nan, s_stars=None, judged=None):
    n = len(z_rel)
    table = pd.DataFrame({"D": 2, "drive": "bath", "phi": 4.0, "e": 0.85, "s": np.geomspace(0.01, 1, n),
                          "judged": judged if judged is not None else [True] * n, "z_rel_d": z_rel, "z_rel_err_d": z_err,
                          **{f"sign_{m}": signs[m] for m in gs.MODELS}})
    sstar = pd.DataFrame([{"D": 2, "drive": "bath", "phi": 4.0, "e": 0.85, "s_values": n, "bracket": "",
                           "s_star_dem": s_star_dem, "s_star_dem_err": s_star_err,
                           **{f"s_star_{m}": (s_stars or {}).get(m, math.nan) for m in gs.MODELS}}])
    return table, sstar


def test_the_least_model_is_the_first_that_gets_every_sign_and_s_star():
    signs = {"paper": [1, 1, 1], "weight": [1, -1, -1], "archimedes": [1, 1, -1], "nonequipartition": [1, 1, -1],
             "enskog": [1, 1, -1]}
    table, sstar = group_tables(signs, [3.0, 2.0, -5.0], [0.5, 0.5, 0.5], s_star_dem=0.4, s_star_err=0.05,
                                s_stars={"weight": 0.05, "archimedes": 0.2, "nonequipartition": 0.45, "enskog": 0.41})
    out = cg.least_models(table, sstar, 2.0).iloc[0]
    assert (out["passes_paper"], out["passes_weight"], out["passes_archimedes"]) == (False, False, False)
    assert out["least_library"] == "nonequipartition" and out["least"] == "nonequipartition"


def test_a_group_only_the_enskog_rung_describes_has_no_least_of_the_librarys_four():
    signs = {m: [1, -1] for m in gs.MODELS}
    table, sstar = group_tables(signs, [3.0, -4.0], [0.5, 0.5], s_star_dem=0.1, s_star_err=0.01,
                                s_stars={"weight": 0.5, "archimedes": 0.3, "nonequipartition": 0.2, "enskog": 0.105})
    out = cg.least_models(table, sstar, 2.0).iloc[0]
    assert out["least_library"] == "" and out["least"] == "enskog"


def test_a_group_without_a_judged_point_is_not_judged_and_says_why():
    signs = {m: [1] for m in gs.MODELS}
    table, sstar = group_tables(signs, [3.0], [0.5], judged=[False])
    out = cg.least_models(table, sstar, 2.0).iloc[0]
    assert out["least"] == "" and "no judged point" in out["least_note"]


# ------------------------------------------------------------------ the committed tables
TABLE = ROOT / "figures" / "dem_gravity.csv"


@pytest.fixture(scope="module")
def committed():
    if not TABLE.exists():
        pytest.skip("figures/dem_gravity.csv not built")
    return pd.read_csv(TABLE), pd.read_csv(ROOT / "figures" / "dem_gravity_measured.csv")


def test_the_committed_table_carries_the_dems_measured_points_unchanged(committed):
    table, measured = committed
    both = table.merge(measured, on=gs.POINT, suffixes=("", "_measured"))
    assert len(both) == len(table) == len(measured)
    for col in ("z_rel_d", "z_rel_err_d", "T_ratio", "T_ratio_err", "nu_at_intruder", "u_s", "u_s_err"):
        np.testing.assert_array_equal(both[col].to_numpy(float), both[f"{col}_measured"].to_numpy(float), err_msg=col)


def test_in_the_committed_table_nonequipartition_is_archimedes_at_e_1_and_the_bath_grain_has_its_closed_form(committed):
    table, _ = committed
    elastic = table[table["e"] == 1.0]
    np.testing.assert_array_equal(elastic["z_rel_d_nonequipartition"], elastic["z_rel_d_archimedes"])
    grain = table[(table["drive"] == "bath") & (table["phi"] == 1.0) & (table["s"] == 1.0)]
    e = grain["e"].to_numpy(float)
    # a grain the bath does not heat: (1 + e)/(3 - e) (kinetic.intruder_temperature_ratio at equal masses)
    np.testing.assert_allclose(grain["T_ratio_nonequipartition"], (1 + e) / (3 - e), rtol=1e-14)


def test_the_committed_signs_are_those_of_the_models_z_rel_and_the_papers_is_up(committed):
    table, _ = committed
    for m in gs.HYDROSTATIC:
        np.testing.assert_array_equal(table[f"sign_{m}"], np.sign(table[f"z_rel_d_{m}"]).astype(int))
    assert (table.loc[table["e"] < 1, "sign_paper"] == 1).all()
    assert (table.loc[table["e"] == 1, "sign_paper"] == 0).all()


def test_the_papers_stokes_friction_is_six_pi_mu_r_I_in_3d_blind_to_the_intruders_density_and_absent_in_2d():
    # Appendix A's dilute viscosity at nu -> 0 is Chapman-Enskog's 5/(16 sigma^2) sqrt(m T / pi) for
    # spheres of diameter sigma = 2 r_F; at nu = 1e-6 the Enskog corrections are ~1e-5 of it
    from dataclasses import replace
    T, phi = 2.0, 4.0
    base = bi.MeasuredScene(D=3, drive="bath", e=0.85, phi=phi, s=1.0, nu=1e-6, T_erg=T, dnu_dz=0.0, dT_dz=0.0,
                            r_F=R_F, rho=RHO, g=G, N=2500)
    mu = 5.0 / (16.0 * (2 * R_F) ** 2) * math.sqrt(grain_mass(R_F, RHO) * T / math.pi)
    assert gs.stokes_friction(base) == pytest.approx(6 * math.pi * mu * phi * R_F, rel=1e-3)
    assert gs.stokes_friction(replace(base, s=0.1)) == pytest.approx(gs.stokes_friction(base), rel=1e-12)
    assert math.isnan(gs.stokes_friction(replace(base, D=2)))


def test_the_friction_figure_csv_carries_the_measured_friction_unchanged_and_the_ratio_to_stokes():
    path = ROOT / "figures" / "dem_gravity_friction.csv"
    if not path.exists():
        pytest.skip("figures/dem_gravity_friction.csv is not built")
    out, measured = pd.read_csv(path), pd.read_csv(ROOT / "data" / "dem" / "gravity" / "friction.csv")
    assert list(out["run"]) == list(measured["run"])
    pd.testing.assert_frame_equal(out[measured.columns], measured)  # copied, not recomputed
    three = out["D"] == 3
    assert three.any() and (~three).any()  # the sweep measures the friction in both dimensions
    assert out.loc[~three, "stokes_friction"].isna().all()  # no friction's units in 2D
    assert (out.loc[three, "stokes_friction"] > 0).all()
    np.testing.assert_allclose(out["gamma_over_stokes"], out["gamma"] / out["stokes_friction"], rtol=1e-12)
