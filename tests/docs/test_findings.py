"""The README's "What this replication finds" is the run's: its lines between the markers are
figures/findings.md, which the rule tabulate_findings writes from the claims table's glance
(figures/claims/glance.csv), and every verdict and deciding number in it is a glance row's. The
sentences are built by common/claims/findings.py: a missing row is an error, and a force the DEM
has not measured yet is said to be so."""

import csv
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

from common.claims import findings as cf  # noqa: E402


def glance():
    with open(ROOT / "figures" / "claims" / "glance.csv", encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))


def readme_block():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert cf.BEGIN in text and cf.END in text, "README.md has no findings block"
    start = text.index(cf.BEGIN)
    return text[start:text.index(cf.END) + len(cf.END)]


def test_the_readmes_findings_are_the_generated_block():
    generated = (ROOT / "figures" / "findings.md").read_text(encoding="utf-8").rstrip("\n")
    assert readme_block() == generated, "README.md's findings differ from figures/findings.md: copy the block over"


def test_the_generated_block_is_what_the_committed_glance_gives():
    # figures/findings.md is the function of figures/claims/glance.csv it says it is
    assert "\n".join(cf.findings(glance())) == (ROOT / "figures" / "findings.md").read_text(encoding="utf-8").rstrip("\n")


def test_every_verdict_and_number_in_the_findings_is_a_glance_rows():
    rows = {r["anchor"]: r for r in glance()}
    block = readme_block()
    linked = [a for a in rows if f"(figures/claims.md#{a})" in block]
    assert len(linked) >= 12
    for anchor in linked:
        r = rows[anchor]
        assert f"[**{r['verdict']}**](figures/claims.md#{anchor}) ({r['numbers']})" in block, anchor


def test_the_findings_stay_short():
    lines = [l for l in readme_block().splitlines() if l.strip()]
    assert len(lines) <= 12


def test_a_renumbered_row_stops_the_findings_with_its_anchor():
    rows = [r for r in glance() if r["anchor"] != "the-papers-scene-in-the-dem-1"]
    with pytest.raises(KeyError, match="the-papers-scene-in-the-dem-1"):
        cf.findings(rows)


def test_a_force_not_yet_measured_is_said_to_be_and_one_measured_says_its_rows(monkeypatch):
    rows = {r["anchor"]: r for r in glance()}
    (first, _), (second, _) = cf.FORCE_STAGES
    monkeypatch.setattr(cf, "FORCE_STAGES", [(first, None), (second, None)])
    line = cf.forces(rows)
    assert "not yet measured in the DEM" in line and first in line and second in line
    monkeypatch.setattr(cf, "FORCE_STAGES", [(first, lambda rows: "the buoyancy: measured."), (second, None)])
    line = cf.forces(rows)
    assert "the buoyancy: measured. Not yet measured in the DEM" in line and second in line and first not in line
    monkeypatch.setattr(cf, "FORCE_STAGES", [(first, lambda rows: "one."), (second, lambda rows: "two.")])
    assert cf.forces(rows).endswith("one. Two.")  # every stage's sentence after the first starts a sentence


def test_every_measured_forces_sentence_is_in_the_readme():
    rows = {r["anchor"]: r for r in glance()}
    block = readme_block()
    for force, function in cf.FORCE_STAGES:
        if function is not None:
            sentence = function(rows)
            assert sentence[1:] in block, force  # its first letter may be capitalised after a full stop
            assert force not in block, force
