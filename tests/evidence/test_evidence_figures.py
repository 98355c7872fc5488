"""The committed evidence figures' CSVs: tidy, full scene first, 17 significant digits, and
every row recomputes from its own scene with the library (figures/ as built by `all`)."""
import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from brazilnut import SCENE_KEYS, Scene, height, settling_velocity, temperature_ratio



@pytest.fixture(scope="module")
def figures(root):
    return root / "figures"


def read(path):
    if not path.exists():
        pytest.skip(f"{path} not built")
    return pd.read_csv(path)  # pandas >= 3 parses 17-digit floats exactly


def scene(rows):
    return Scene(D=int(rows["D"].iloc[0]), **{k: rows[k].to_numpy(float) for k in SCENE_KEYS[1:]})


@pytest.mark.parametrize("name", ["observation_threshold", "sensitivity", "model_error"])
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


def test_claims_table_has_every_claim_with_a_verdict(figures, root):
    import yaml
    path = figures / "claims.md"
    if not path.exists():
        pytest.skip("claims.md not built")
    text = path.read_text()
    facts = yaml.safe_load((root / "data" / "paper_claims.yaml").read_text())["facts"]
    main, _, dem = text.partition("\n## Against the DEM\n")

    def numbered(part):
        return [line for line in part.splitlines() if line.startswith("| ") and line.split("|")[1].strip().isdigit()]

    rows = numbered(main) + numbered(dem)
    assert len(numbered(main)) >= 8 and all("**" in row for row in rows)
    config = yaml.safe_load((root / "config" / "config.yaml").read_text())
    assert len(numbered(dem)) == (5 if "dem_validation" in config else 0)
    # every claim of data/paper_claims.yaml is the words of a row, and every row's words are a claim
    words = [row.split("|")[2] for row in rows]
    for fact in facts:
        assert any(" ".join(fact["quote"].split()) in w for w in words), fact["id"]
    assert all(any(" ".join(f["quote"].split()) in w for f in facts) for w in words)
    assert "IMPOSSIBLE: negative effective density" in text
