"""Bad configs stop the run at parse time with one sentence naming the key, its value and
the allowed range: no traceback, nothing written. And the schema's ranges are Scene's."""

import math

import jsonschema
import pytest
import yaml

from brazilnut import SCENE_KEYS, Scene
from workflow_helpers import PAPER, ROOT, copy_workflow, snakemake

SCHEMA = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


@pytest.fixture
def tree(tmp_path):
    return copy_workflow(tmp_path / "tree")


def assert_stops_cleanly(tree, done, *expected):
    assert done.returncode != 0
    lines = [line for line in done.stderr.splitlines() if line.startswith("Config error")]
    assert len(lines) == 1, done.stderr
    for text in expected:
        assert text in lines[0], lines[0]
    assert "Traceback" not in done.stderr + done.stdout and "File \"" not in done.stderr
    # nothing written: no outputs, no job logs; only Snakemake's own run log under .snakemake/log
    assert not {"results", "figures", "logs"} & {p.name for p in tree.iterdir()}
    assert {p.name for p in (tree / ".snakemake").glob("*")} <= {"log"}


BAD = [  # (--config override, text the message must contain)
    ("fig3_velocity={scene: {e: 1.5}}", ["fig3_velocity.scene.e", "1.5", "0 < e <= 1"]),
    ("fig3_velocity={scene: {nu: 0.97}}", ["fig3_velocity.scene.nu", "0.97", "0 < nu < close packing", "0.9068996821171089"]),
    ("fig2_tau={scene: {nu: 0.8}}", ["fig2_tau.scene.nu", "0.8", "0.7404804896930609 for D = 3"]),
    ("fig3_velocity={scene: {phi: -2}}", ["fig3_velocity.scene.phi", "-2", "0 < phi < inf"]),
    ("fig4_height={scene: {phi: [2.0, -2.0]}}", ["fig4_height.scene.phi[1]", "-2.0", "0 < phi < inf"]),
    ("fig3_velocity={scene: {e: high}}", ["fig3_velocity.scene.e", "'high'", "not a number", "0 < e <= 1"]),
    ("fig5_settling={scene: {N: 0}}", ["fig5_settling.scene.N", "= 0 ", "0 < N < inf"]),
    ("fig5_settling={scene: {T0: .inf}}", ["fig5_settling.scene.T0", "inf", "0 < T0 < inf"]),
    ("fig5_settling={scene: {g: .nan}}", ["fig5_settling.scene.g", "nan", "not a number"]),
    ("fig3_velocity={scene: {D: 4}}", ["fig3_velocity.scene.D", "4", "2 or 3"]),
    ("fig3_velocity={scene: {r0_ratio: 1}}", ["r0_ratio", "1 < r0_ratio < inf"]),
    ("fig3_velocity={scene: {gravity: 9.8}}", ["unknown key 'gravity'", "D, e, nu, phi, N, r0_ratio, r_F, rho, T0, g"]),
    ("fig3_velocity={field: [linear]}", ["fig3_velocity.field[0]", "'linear'", "linearised, exact"]),
    ("nu=0.97", ["unknown key 'nu'", "--config 'fig3_velocity={scene: {nu: ...}}'"]),
    ("evidence={weight: {height: {scene: fig9}}}", ["evidence.weight.height.scene", "'fig9'", "fig5_2d, fig3_2d, fig3_3d"]),
    ("evidence={weight: {scenes: {fig5_2d: {e: 0}}}}", ["evidence.weight.scenes.fig5_2d.e", "0 < e <= 1"]),
]


@pytest.mark.parametrize("override, expected", BAD, ids=[b[0] for b in BAD])
def test_bad_value_from_the_command_line_stops_with_one_message(tree, override, expected):
    assert_stops_cleanly(tree, snakemake(tree, "--cores", "1", "--config", override, check=False), *expected)


def test_bad_value_from_a_configfile_stops_with_one_message(tree):
    (tree / "mine.yaml").write_text("fig4_height:\n  scene:\n    e: 1.5\n")
    done = snakemake(tree, "--cores", "1", "--configfile", "mine.yaml", check=False)
    assert_stops_cleanly(tree, done, "fig4_height.scene.e = 1.5", "0 < e <= 1")


def test_a_float_yaml_reads_as_text_is_named_with_a_hint(tree):
    (tree / "mine.yaml").write_text("fig4_height:\n  scene:\n    T0: 30e6\n")
    done = snakemake(tree, "--cores", "1", "--configfile", "mine.yaml", check=False)
    assert_stops_cleanly(tree, done, "fig4_height.scene.T0 = '30e6'", "write e.g. 30.0e+6")


@pytest.mark.parametrize("key", ["g", "phi", "D"])
def test_missing_key_stops_with_one_message(tree, key):
    config = yaml.safe_load((tree / "config" / "config.yaml").read_text())
    del config["fig3_velocity"]["scene"][key]
    (tree / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    done = snakemake(tree, "--cores", "1", check=False)
    assert_stops_cleanly(tree, done, f"fig3_velocity.scene has no key '{key}'")


def test_good_override_from_the_command_line_is_read_as_a_number(tree):
    done = snakemake(tree, "-n", "--cores", "1", "paper", "--config", "fig4_height={scene: {g: 200}}")
    assert "Config error" not in done.stderr


def test_committed_config_states_all_ten_keys_of_every_scene():
    jsonschema.validate(CONFIG, SCHEMA)
    scenes = {name: block["scene"] for name, block in CONFIG.items() if "scene" in block}
    # the evidence and methods stages keep theirs one level down
    for stage in ("evidence", "methods"):
        scenes.update({f"{stage}.{name}": block["scene"] for name, block in CONFIG.get(stage, {}).items()
                       if isinstance(block, dict) and "scene" in block})
    # the weight figure keeps several, by name
    scenes.update({f"evidence.weight.{name}": scene for name, scene in CONFIG["evidence"]["weight"]["scenes"].items()})
    assert {"methods.speed_accuracy", "methods.stability_map", "evidence.weight.fig5_2d"} <= set(scenes)
    assert set(PAPER) <= set(scenes)
    for figure, scene in scenes.items():
        assert list(scene) == list(SCENE_KEYS), figure


# The schema's ranges are the ones Scene enforces: probe each key at and around its bounds.
TINY = 5e-324
PROBES = {
    "e": [-1.0, 0.0, TINY, 0.5, 1.0, math.nextafter(1.0, 2.0), 1.5, math.inf, math.nan],
    "nu": [0.0, TINY, 0.34, math.nextafter(math.pi / (2 * math.sqrt(3)), 0), math.pi / (2 * math.sqrt(3)),
           math.nextafter(math.pi / (3 * math.sqrt(2)), 0), math.pi / (3 * math.sqrt(2)), 0.97, math.nan],
    "r0_ratio": [0.5, 1.0, math.nextafter(1.0, 2.0), 2.0, 1e300, math.inf, math.nan],
    **{key: [-2.0, 0.0, TINY, 1.0, 1e300, math.inf, -math.inf, math.nan] for key in ["phi", "N", "r_F", "rho", "T0", "g"]},
}


def schema_accepts(scene):
    config = {name: dict(block) for name, block in CONFIG.items()}
    config["fig3_velocity"] = dict(CONFIG["fig3_velocity"], scene=scene)
    return jsonschema.Draft202012Validator(SCHEMA).is_valid(config)


def scene_accepts(scene):
    try:
        Scene(**scene)
    except ValueError:
        return False
    return True


@pytest.mark.parametrize("D", [2, 3])
@pytest.mark.parametrize("key", list(PROBES))
def test_schema_ranges_are_the_ranges_scene_enforces(key, D):
    base = dict(CONFIG["fig3_velocity"]["scene"], D=D, phi=4.0)
    for value in PROBES[key]:
        scene = dict(base, **{key: value})
        assert schema_accepts(scene) == scene_accepts(scene), (key, D, value)
        as_list = dict(scene, **{key: [base[key], value]})
        assert schema_accepts(as_list) == scene_accepts(scene), (key, D, value, "in a list")


def test_schema_close_packing_bounds_are_scenes():
    from brazilnut.scene import CLOSE_PACKING

    text = (ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text()
    assert repr(CLOSE_PACKING[2]) in text and f"{CLOSE_PACKING[3]:.16f}" in text
