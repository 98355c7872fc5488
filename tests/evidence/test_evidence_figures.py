"""The committed evidence figures' CSVs: tidy, full scene first, 17 significant digits, and
every row recomputes from its own scene with the library (figures/ as built by `all`)."""
import re

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from brazilnut import SCENE_KEYS, Scene, height, settling_velocity, temperature_ratio
from brazilnut.threshold import weight_threshold



@pytest.fixture(scope="module")
def figures(root):
    return root / "figures"


def read(path):
    if not path.exists():
        pytest.skip(f"{path} not built")
    return pd.read_csv(path)  # pandas >= 3 parses 17-digit floats exactly


def scene(rows):
    return Scene(D=int(rows["D"].iloc[0]), **{k: rows[k].to_numpy(float) for k in SCENE_KEYS[1:]})


@pytest.mark.parametrize("name", ["observation_threshold", "sensitivity", "model_error", "weight"])
def test_csv_starts_with_the_full_scene_and_has_17_digit_floats(figures, name):
    path = figures / f"{name}.csv"
    table = read(path)
    assert list(table.columns[:10]) == list(SCENE_KEYS)
    text = path.read_text().splitlines()[1]
    assert any(len(cell.replace(".", "").replace("-", "").lstrip("0").split("e")[0]) == 17 for cell in text.split(","))


def test_observation_threshold_rows_recompute_from_their_scene(figures):
    table = read(figures / "observation_threshold.csv")
    assert {"observation_s", "phi_apparent", "bounded", "found", "detection_cm", "field", "expansion"} <= set(table)
    assert (table["observation_s"] == 3600.0).any(), "Duran et al.'s one hour is on the time grid"
    inner = table[table["found"] & ~table["bounded"]]
    for (field, form), rows in inner.groupby(["field", "expansion"]):
        z = height(scene(rows), rows["observation_s"].to_numpy(), field, form)
        assert_allclose(z, rows["detection_cm"], rtol=1e-9)
    bounded = table[table["bounded"]]
    assert (bounded["phi_apparent"] == 1).all()
    for (field, form), rows in bounded.groupby(["field", "expansion"]):
        assert np.all(height(scene(rows), rows["observation_s"].to_numpy(), field, form) >= rows["detection_cm"])
    assert table.loc[~table["found"], "phi_apparent"].isna().all()


def test_sensitivity_rows_recompute_from_their_scene(figures):
    table = read(figures / "sensitivity.csv")
    assert set(table["varied"]) == {"r0_ratio", "N"}
    for (field, form), rows in table.groupby(["field", "expansion"]):
        assert_allclose(settling_velocity(scene(rows), field, form), rows["u_s"], rtol=1e-12)


def test_model_error_rows_recompute_from_their_scene(figures):
    table = read(figures / "model_error.csv")
    for D, rows in table.groupby("D"):
        s = scene(rows)
        assert_allclose(temperature_ratio(s, "linearised"), rows["tau_linearised"], rtol=1e-12)
        assert_allclose(temperature_ratio(s, "exact"), rows["tau_exact"], rtol=1e-12)
        assert_allclose(rows["tau_linearised"] / rows["tau_exact"] - 1, rows["rel_diff"], rtol=1e-12, atol=1e-15)


def test_weight_rows_recompute_from_their_scene(figures):
    table = read(figures / "weight.csv")
    assert set(table["weight"]) == {"omitted", "included"} and set(table["curve"]) == {"settling", "height"}
    settling, heights = table[table["curve"] == "settling"], table[table["curve"] == "height"]
    assert settling[["t", "z"]].isna().all().all()
    for (name, field, form, weight), rows in settling.groupby(["scene_name", "field", "expansion", "weight"]):
        # rtol 1e-14: the same library calls; only the last bits of the Bessel functions may move between CPUs
        assert_allclose(settling_velocity(scene(rows), field, form, weight), rows["u_s"], rtol=1e-14)
        phi_w = rows["phi_w"].unique()
        assert len(phi_w) == 1 or np.isnan(phi_w).all(), "one phi_w per curve"
        if weight == "omitted":
            assert np.isnan(phi_w).all()
            continue
        first = rows.iloc[0]
        one = Scene(D=int(first["D"]), **{k: float(first[k]) for k in SCENE_KEYS[1:]})
        w = weight_threshold(one, field, form, rows["phi"].min(), rows["phi"].max())
        if np.isnan(phi_w[0]):
            assert not w.found or w.bounded
        else:  # the root, to the contract's 1e-10, and u_s changes sign there
            assert_allclose(phi_w[0], w.phi, rtol=1e-10)
            u = rows.sort_values("phi")["u_s"].to_numpy()
            assert u[0] < 0 < u[-1]
    for (phi, field, form), rows in heights.groupby(["phi", "field", "expansion"]):
        assert (rows["weight"] == "included").all()
        assert_allclose(height(scene(rows), rows["t"].to_numpy(), field, form, "included"), rows["z"], rtol=1e-14)
        curve = settling[(settling["scene_name"] == rows["scene_name"].iloc[0]) & (settling["field"] == field)
                         & (settling["expansion"] == form) & (settling["weight"] == "included")]
        assert np.array_equal(rows["phi_w"].unique(), curve["phi_w"].unique(), equal_nan=True)


def test_weight_omitted_rows_are_fig5_settling(figures):
    # the same scene and library call as Fig. 5: the same bits
    weight, fig5 = read(figures / "weight.csv"), read(figures / "fig5_settling.csv")
    keys = list(SCENE_KEYS) + ["field", "expansion"]
    omitted = weight[(weight["weight"] == "omitted") & (weight["scene_name"] == "fig5_2d")]
    both = omitted.merge(fig5, on=keys, suffixes=("", "_fig5"))
    assert len(both) == len(fig5) == len(omitted)
    assert (both["u_s"] == both["u_s_fig5"]).all()


def test_claims_table_has_every_claim_with_a_verdict(figures, root):
    import yaml
    path = figures / "claims.md"
    if not path.exists():
        pytest.skip("claims.md not built")
    text = path.read_text()
    facts = yaml.safe_load((root / "data" / "paper_claims.yaml").read_text())["facts"]
    # the document's sections by heading
    parts = text.split("\n## ")
    sections = {p.split("\n", 1)[0]: p for p in parts[1:]}
    main = sections.get("The paper's claims", "")
    weight = sections.get("With the intruder's weight", "")
    dem = sections.get("Against the DEM", "")
    scene = sections.get("The paper's scene in the DEM", "")
    drag = sections.get("The drag in the DEM", "")

    def numbered(part):
        return [line for line in part.splitlines()
                if line.startswith("| ") and re.fullmatch(r'(<a id="[^"]+"></a>)?\d+', line.split("|")[1].strip())]

    rows = numbered(main) + numbered(dem) + numbered(weight) + numbered(scene) + numbered(drag)
    assert len(numbered(main)) >= 8 and len(numbered(weight)) >= 3 and all("**" in row for row in rows)
    config = yaml.safe_load((root / "config" / "config.yaml").read_text())
    assert len(numbered(dem)) == (5 if "dem_validation" in config else 0)
    assert len(numbered(scene)) >= (6 if "dem_scene" in config else 0)
    assert len(numbered(drag)) == (5 if "dem_drag" in config else 0)
    # every claim of data/paper_claims.yaml is the words of a row, and every row's words are a claim
    words = [row.split("|")[2] for row in rows]
    for fact in facts:
        assert any(" ".join(fact["quote"].split()) in w for w in words), fact["id"]
    assert all(any(" ".join(f["quote"].split()) in w for f in facts) for w in words)
    assert "**impossible**: a negative effective density" in text
