"""The claims section "The intruder under gravity in the DEM" (common/claims/dem_gravity.py): each
row's verdict follows its criterion on hand-made points and can go either way, a row over thin
evidence is not resolved (the minimum decided share), missing data say why, and the committed
section is what the committed tables give."""

import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from common.claims import dem_gravity as cgv  # noqa: E402
from common.claims.verdicts import CONTRADICTED, DEPENDS, NOT_RESOLVED, SUPPORTED, UNTESTABLE  # noqa: E402
from common.confront.gravity_scene import MODELS  # noqa: E402

K = 2.0
QUOTES = {f["id"]: f for f in yaml.safe_load((ROOT / "data" / "paper_claims.yaml").read_text())["facts"]}
QUOTE = "“a quote” (Sec. V)"


def point(**kw):
    """A judged point of figures/dem_gravity.csv with every column the section reads."""
    row = dict(D=2, drive="bath", phi=4.0, s=1.0, e=0.85, judged=True, flags="", seeds=1, z_rel_d=-5.0,
               z_rel_err_d=1.0, sign_dem=-1, u_s=math.nan, u_s_err=math.nan, T_ratio=1.0, T_ratio_err=0.05,
               T_ratio_nonequipartition=0.93, above_share=0.5, excess=0.05, excess_err=0.01, excess_enskog=0.04,
               thermal_printed=0.05, thermal_corrected=0.004, measured_s_total=8.0, gas_share=0.9,
               gas_share_err=0.01, archimedes_above=0.85, enskog_above=0.86)
    for m in MODELS:
        row.update({f"sign_{m}": -1, f"z_rel_d_{m}": -4.0, f"u_s_{m}": math.nan})
    row.update(kw)
    if "z_rel_d" in kw and "sign_dem" not in kw:
        x, se = row["z_rel_d"], row["z_rel_err_d"]
        row["sign_dem"] = int(np.sign(x)) if abs(x) > K * se else 0
    return row


def table(*rows):
    return pd.DataFrame(list(rows))


# ------------------------------------------------------------------ a large same-material intruder rises
@pytest.mark.parametrize("z, verdict", [((6.0, 8.0, 9.0), SUPPORTED), ((-6.0, -8.0, -9.0), CONTRADICTED),
                                        ((6.0, -8.0, 9.0), DEPENDS), ((6.0, 0.5, -0.5), NOT_RESOLVED)])
def test_the_rise_row_follows_the_signs_of_z_rel_at_s_1(z, verdict):
    t = table(*[point(phi=p, z_rel_d=x) for p, x in zip((2.0, 4.0, 6.0), z)])
    assert cgv.rises(t, QUOTE, "bath", K)["word"] == verdict


def test_the_rise_row_leaves_out_light_condensed_and_other_drives_points_and_says_when_nothing_is_left():
    t = table(point(s=0.1, z_rel_d=5.0), point(judged=False, z_rel_d=5.0), point(drive="vibrated", z_rel_d=5.0),
              point(phi=1.0, z_rel_d=5.0))
    r = cgv.rises(t, QUOTE, "bath", K)
    assert r["word"] == UNTESTABLE and "no judged point" in r["detail"]


def test_the_rise_row_states_2d_and_3d_apart():
    rows = [point(phi=p, z_rel_d=-8.0, **{"sign_weight": -1}) for p in (2.0, 4.0)]
    rows += [point(D=3, phi=p, z_rel_d=-3.0, **{"sign_weight": 1, "z_rel_d_archimedes": 7.0}) for p in (2.0, 4.0, 6.0)]
    r = cgv.rises(table(*rows), QUOTE, "bath", K)
    assert r["dem"] == ["2D z_rel -8 d at 2 φ; 3D z_rel -3 d at 3 φ"]
    assert "weight: 2D sign −−; 3D sign +++" in r["models"]
    assert "archimedes: 2D -4 d; 3D 7 d" in r["models"]


# ------------------------------------------------------------------ the rise velocity grows with phi
def test_the_rise_velocity_row_is_the_sign_of_the_slope_of_u_s_against_phi():
    grows = table(*[point(phi=p, u_s=0.1 * p, u_s_err=0.01) for p in (2.0, 4.0, 6.0)])
    falls = table(*[point(phi=p, u_s=-0.1 * p, u_s_err=0.01) for p in (2.0, 4.0, 6.0)])
    flat = table(*[point(phi=p, u_s=0.1, u_s_err=0.5) for p in (2.0, 4.0, 6.0)])
    assert cgv.rise_grows(grows, QUOTE, K)["word"] == SUPPORTED
    assert cgv.rise_grows(falls, QUOTE, K)["word"] == CONTRADICTED
    assert cgv.rise_grows(flat, QUOTE, K)["word"] == NOT_RESOLVED
    two = table(*[point(phi=p, u_s=0.1 * p, u_s_err=0.01) for p in (2.0, 4.0)])
    assert cgv.rise_grows(two, QUOTE, K)["word"] == UNTESTABLE


def test_the_rise_velocity_row_gives_each_model_one_line_naming_the_series_where_its_u_s_grows():
    rows = [point(phi=p, u_s=0.1 * p, u_s_err=0.01, u_s_weight=0.2 * p, u_s_archimedes=1.0 / p) for p in (2.0, 4.0, 6.0)]
    rows += [point(phi=p, s=0.1, u_s=0.1 * p, u_s_err=0.01, u_s_weight=-0.2 * p, u_s_archimedes=0.3 * p)
             for p in (2.0, 4.0, 6.0)]
    models = cgv.rise_grows(table(*rows), QUOTE, K)["models"]
    assert "weight: u_s increasing in 1 of 2 series (bath, s = 1)" in models
    assert "archimedes: u_s increasing in 1 of 2 series (bath, the light s)" in models
    assert not any(line.startswith("paper") for line in models)  # in 2D the paper's u_s is not a velocity


def test_the_rise_velocity_row_keeps_3d_points_out_of_the_2d_series():
    # 2D grows at three phi; 3D's two points, falling fast, would turn the series' slope if they joined it
    rows = [point(phi=p, u_s=0.1 * p, u_s_err=0.01) for p in (2.0, 4.0, 6.0)]
    rows += [point(D=3, phi=p, u_s=-10.0 * p, u_s_err=0.01) for p in (2.0, 4.0)]
    r = cgv.rise_grows(table(*rows), QUOTE, K)
    assert r["word"] == SUPPORTED and "3D bath, s = 1: 2 φ, fewer than 3" in r["dem"]


# ------------------------------------------------------------------ u_s fits, each model
def test_u_s_fits_is_judged_in_2d_on_the_shape_against_phi_and_in_3d_on_magnitudes():
    rows = []
    for p in (2.0, 4.0, 6.0):
        # weight: the DEM's shape at twice its size; archimedes: the wrong shape; the paper: the shape x 35
        rows.append(point(phi=p, u_s=-0.2 * p, u_s_err=0.02, **{"u_s_weight": -0.4 * p, "u_s_archimedes": -0.2 * p**2,
                                                                "u_s_paper": -7.0 * p}))
    r = cgv.u_s_fits(table(*rows), QUOTE, K)
    assert "weight: supported" in r["models"] and "archimedes: contradicted" in r["models"]
    assert r["word"] == SUPPORTED and "nonequipartition: not testable here" in r["models"]
    r3 = cgv.u_s_fits(table(*[dict(row, D=3) for row in rows]), QUOTE, K)
    assert "weight: contradicted" in r3["models"] and r3["word"] == CONTRADICTED  # in 3D the magnitude decides


def test_a_model_that_stops_at_the_reference_phi_misses_only_where_the_dem_moves_there():
    # archimedes' intruder stops inside the window at phi = 4 (u_s = 0): no shape to compare
    def rows(u_ref, se_ref):
        return table(*[point(phi=p, s=0.1, u_s=u_ref if p == 4.0 else 2.0 * p, u_s_err=se_ref if p == 4.0 else 0.5,
                             **{"u_s_archimedes": 0.0 if p == 4.0 else 1.0 * p}) for p in (2.0, 4.0, 6.0)])
    moving = cgv.u_s_fits(rows(8.0, 0.5), QUOTE, K)
    assert "archimedes: contradicted" in moving["models"]
    assert any(line.startswith("archimedes: fits 0 of 1 series") for line in moving["dem"])
    still = cgv.u_s_fits(rows(0.3, 0.5), QUOTE, K)  # the DEM's u_s at phi = 4 within 2 SE of 0
    assert "archimedes: not testable here" in still["models"]


def test_u_s_fits_without_a_release_is_not_testable_and_says_so():
    r = cgv.u_s_fits(table(point()), QUOTE, K)
    assert r["word"] == UNTESTABLE and "no release" in r["detail"]


# ------------------------------------------------------------------ no threshold
@pytest.mark.parametrize("z, verdict", [((6.0, 8.0, 9.0), SUPPORTED), ((-6.0, 0.5, 9.0), CONTRADICTED),
                                        ((-6.0, -8.0, -9.0), UNTESTABLE)])
def test_the_threshold_row_finds_a_threshold_only_below_a_rise(z, verdict):
    t = table(*[point(phi=p, z_rel_d=x) for p, x in zip((2.0, 4.0, 6.0), z)])
    assert cgv.no_threshold(t, QUOTE, K)["word"] == verdict


def test_the_threshold_row_judges_3d_apart_from_2d():
    # 2D rises at phi = 4 and 6; a 3D phi = 2 that sinks must not read as 2D's threshold below them
    rows = [point(phi=p, z_rel_d=8.0) for p in (4.0, 6.0)] + [point(D=3, phi=p, z_rel_d=-8.0) for p in (2.0, 4.0)]
    r = cgv.no_threshold(table(*rows), QUOTE, K)
    assert any(line.startswith("bath: ") and "every φ > 1 rises" in line for line in r["dem"])
    assert any(line.startswith("3D bath: ") and "no φ rises" in line for line in r["dem"])


# ------------------------------------------------------------------ the buoyancy
def test_the_buoyancy_row_is_f_b_where_the_excess_is_the_thermal_term_and_not_where_it_is_not():
    assert cgv.buoyancy(table(point(excess=0.052, excess_err=0.01)), K)["word"] == SUPPORTED
    assert cgv.buoyancy(table(point(excess=-0.2, excess_err=0.01)), K)["word"] == CONTRADICTED


def test_the_buoyancy_row_is_not_resolved_where_2_se_exceed_the_thermal_term_with_the_length_that_would_resolve_it():
    r = cgv.buoyancy(table(point(excess=0.0, excess_err=0.1, thermal_printed=0.05, measured_s_total=8.0)), K)
    assert r["word"] == NOT_RESOLVED
    # SE ~ length^(-1/2): 2 SE = 0.2 falls to 0.05 at 8 s x (0.2 / 0.05)^2 = 128 s
    assert "128 s" in r["points"][0][2] and "128 s" in r["numbers"]


def test_the_buoyancy_row_leaves_out_the_elastic_points_and_intruders_on_the_floor():
    t = table(point(e=1.0, thermal_printed=0.0), point(above_share=0.05))
    assert cgv.buoyancy(t, K)["word"] == UNTESTABLE


# ------------------------------------------------------------------ the temperature
def test_the_temperature_row_judges_the_large_intruders_against_1_and_keeps_phi_1_as_the_baseline():
    equal = table(point(T_ratio=1.02, T_ratio_err=0.02), point(phi=1.0, T_ratio=0.86, T_ratio_err=0.02))
    unequal = table(point(T_ratio=0.8, T_ratio_err=0.02), point(phi=6.0, T_ratio=0.7, T_ratio_err=0.02))
    assert cgv.temperature(equal, K)["word"] == SUPPORTED
    assert cgv.temperature(unequal, K)["word"] == CONTRADICTED
    assert any("baseline φ = 1" in line for line in cgv.temperature(equal, K)["dem"])


# ------------------------------------------------------------------ which model each drive needs
def sstar_row(phi, least, least_library, judged=2, note=""):
    return dict(D=2, drive="bath", phi=phi, e=0.85, s_values=judged, judged_s=judged, bracket="0.1-0.2",
                s_star_dem=0.15, s_star_dem_err=0.01, least=least, least_library=least_library, least_note=note,
                **{f"s_star_{m}": 0.15 for m in MODELS})


def test_a_drive_needs_the_highest_least_model_of_its_groups_and_fails_where_a_group_has_none():
    ok = pd.DataFrame([sstar_row(2.0, "weight", "weight"), sstar_row(4.0, "nonequipartition", "nonequipartition")])
    r = cgv.needs(ok, "bath", K)
    assert r["word"] == SUPPORTED and "needs nonequipartition" in r["detail"]
    bad = pd.DataFrame([sstar_row(2.0, "weight", "weight"), sstar_row(4.0, "", "")])
    assert cgv.needs(bad, "bath", K)["word"] == CONTRADICTED
    only_enskog = pd.DataFrame([sstar_row(4.0, "enskog", "")])
    r = cgv.needs(only_enskog, "bath", K)
    assert r["word"] == SUPPORTED and "of the library's four: none" in r["detail"]
    assert cgv.needs(ok, "vibrated", K)["word"] == UNTESTABLE


# ------------------------------------------------------------------ the committed section
def test_every_committed_row_of_the_section_is_what_the_committed_tables_give():
    claims = (ROOT / "figures" / "claims.md").read_text(encoding="utf-8")
    path = ROOT / "figures" / "dem_gravity.csv"
    if cgv.HEADING not in claims or not path.exists():
        pytest.skip("the section is not in the committed claims table")
    lines = cgv.section({"dem_gravity": pd.read_csv(path), "dem_gravity_sstar": pd.read_csv(
        ROOT / "figures" / "dem_gravity_sstar.csv")}, {"dem_gravity_se": K}, QUOTES)
    for line in lines:
        if line.startswith("| <a id="):
            assert line in claims, line[:80]


def test_a_drive_is_not_resolved_while_the_point_nearest_a_groups_s_star_has_one_seed():
    sstar = pd.DataFrame([sstar_row(2.0, "weight", "weight"), sstar_row(4.0, "nonequipartition", "nonequipartition")])
    points = [point(phi=p, s=s, seeds=n) for p in (2.0, 4.0) for s, n in ((0.1, 1), (0.16, 3), (1.0, 1))]
    r = cgv.needs(sstar, "bath", K, table(*points))
    assert r["word"] == SUPPORTED  # s* = 0.15: its nearest point, s = 0.16, has the three seeds
    thin = [dict(q, seeds=1) if q["phi"] == 4.0 and q["s"] == 0.16 else q for q in points]
    r = cgv.needs(sstar, "bath", K, table(*thin))
    assert r["word"] == NOT_RESOLVED and "1 of 2 groups" in r["detail"] and "needs nonequipartition" in r["detail"]


def test_a_3d_group_on_its_one_planned_seed_counts_but_a_2d_group_on_one_seed_does_not():
    # the 3D stage runs one seed per point (block SE): its group is judged on it; the same group in
    # 2D, where the sweep runs three seeds at the s nearest s*, leaves the drive not resolved
    sstar = pd.DataFrame([dict(sstar_row(2.0, "weight", "weight"), D=3)])
    points = [point(D=3, phi=2.0, s=s, seeds=1) for s in (0.16, 1.0)]
    assert cgv.needs(sstar, "bath", K, table(*points))["word"] == SUPPORTED
    flat = pd.DataFrame([sstar_row(2.0, "weight", "weight")])
    assert cgv.needs(flat, "bath", K, table(*[dict(q, D=2) for q in points]))["word"] == NOT_RESOLVED
