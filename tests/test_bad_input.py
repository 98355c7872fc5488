"""Invalid input raises ValueError naming the parameter, its value and the allowed range."""
import math
import re

import numpy as np
import pytest

import brazilnut as bn
from brazilnut import SCENE_KEYS
from brazilnut.threshold import apparent_threshold, detection_time

VALID = dict(D=2, e=0.83, nu=0.34, phi=4.0, N=5000.0, r0_ratio=2.0, r_F=0.1, rho=2.7, T0=30e6, g=100.0)


# how an allowed range may be written (interval or inequalities), per parameter
RANGE = {
    "D": r"\{\s*2\s*,\s*3\s*\}|2 or 3|\[2,\s*3\]",
    "e": r"\(0,\s*1\]|0\s*<\s*e\s*(<=|≤)\s*1",
    "nu": r"\(0,|0\s*<\s*nu",
    "r0_ratio": r"\(1,|1\s*<\s*r0_ratio|r0_ratio\s*>\s*1",
    "positive": r"\(0,|0\s*<|>\s*0|positive",
}


def _raises(value_tokens, range_patterns, **overrides):
    """Scene(**VALID | overrides) raises ValueError; its message names the (single) overridden
    parameter as a word, shows the offending value (one of value_tokens) and matches every
    allowed-range pattern (regex)."""
    (name,) = [k for k in overrides if k != "D" or len(overrides) == 1] or ["D"]
    kw = {**VALID, **overrides}
    with pytest.raises(ValueError) as info:
        bn.Scene(**kw)
    msg = str(info.value)
    assert re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_])", msg), f"{name!r} not named in: {msg}"
    assert any(tok in msg for tok in value_tokens), f"value {value_tokens} not shown in: {msg}"
    for pat in range_patterns:
        assert re.search(pat, msg), f"allowed range ({pat}) missing from: {msg}"
    return msg


@pytest.mark.parametrize("D", [1, 4, 2.5, 0, -3])
def test_dimension_outside_two_and_three_is_rejected(D):
    _raises([repr(D), str(D)], [RANGE["D"]], D=D)


@pytest.mark.parametrize("e", [0.0, 1.5, -0.1, 1.0000000000000002])
def test_restitution_coefficient_outside_zero_one_is_rejected(e):
    _raises([repr(e), str(e)], [RANGE["e"]], e=e)


@pytest.mark.parametrize("D,nu", [(2, 0.0), (3, 0.0), (2, 0.97), (3, 0.97), (3, 0.8), (2, -0.1), (2, 0.9069), (3, 0.7405)])
def test_packing_fraction_outside_zero_to_close_packing_is_rejected(D, nu):
    # close packing: 2D pi/(2 sqrt 3) = 0.9069, 3D pi/(3 sqrt 2) = 0.7405
    close = math.pi / (2 * math.sqrt(3)) if D == 2 else math.pi / (3 * math.sqrt(2))
    _raises([repr(nu), str(nu)], [RANGE["nu"], re.escape(f"{close:.4f}"[:5])], D=D, nu=nu)


def test_packing_fraction_valid_in_2d_but_beyond_close_packing_in_3d():
    bn.Scene(**{**VALID, "D": 2, "nu": 0.8})
    bn.Scene(**{**VALID, "D": 2, "nu": 0.9068})
    bn.Scene(**{**VALID, "D": 3, "nu": 0.7404})
    with pytest.raises(ValueError, match="nu"):
        bn.Scene(**{**VALID, "D": 3, "nu": 0.8})


@pytest.mark.parametrize("name", ["phi", "N", "r_F", "rho", "T0", "g"])
@pytest.mark.parametrize("value", [0.0, -1.0, math.inf, -math.inf, math.nan])
def test_positive_parameters_must_be_finite_and_positive(name, value):
    _raises([repr(value), str(value)], [RANGE["positive"]], **{name: value})


@pytest.mark.parametrize("value", [1.0, 0.5, 0.0, -2.0, math.inf, math.nan])
def test_outer_radius_must_exceed_intruder_radius(value):
    _raises([repr(value), str(value)], [RANGE["r0_ratio"]], r0_ratio=value)


@pytest.mark.parametrize("name", [key for key in SCENE_KEYS if key != "D"])
@pytest.mark.parametrize("value", ["high", None])
def test_non_numeric_parameters_are_rejected(name, value):
    # still a ValueError (not TypeError) naming the parameter, the value and what is allowed
    _raises([repr(value)], [RANGE.get(name, RANGE["positive"])], **{name: value})


def test_non_numeric_dimension_is_rejected():
    _raises(["'3'"], [RANGE["D"]], D="3")


@pytest.mark.parametrize("name,bad", [("e", 1.5), ("nu", 0.95), ("phi", -2.0), ("N", 0.0), ("r0_ratio", 1.0),
                                      ("g", math.nan), ("T0", math.inf)])
def test_array_with_one_bad_element_is_rejected(name, bad):
    good = VALID[name]
    arr = np.array([good, good, bad, good])
    _raises([repr(bad), str(bad)], [RANGE.get(name, RANGE["positive"])], **{name: arr})


def test_expansion_form_must_be_printed_or_corrected():
    with pytest.raises(ValueError) as info:
        bn.expansion_C(2, 0.34, form="bogus")
    msg = str(info.value)
    assert "bogus" in msg and "printed" in msg and "corrected" in msg, msg


@pytest.mark.parametrize("call", [
    lambda s: bn.temperature_ratio(s, field="bogus"),
    lambda s: bn.temperature_difference(s, field="bogus"),
    lambda s: bn.temperature_profiles(s, 0.0, field="bogus"),
    lambda s: bn.settling_velocity(s, field="bogus"),
    lambda s: bn.rise_velocity(s, 1.0, field="bogus"),
    lambda s: bn.height(s, 1.0, field="bogus"),
], ids=["ratio", "difference", "profiles", "settling", "rise", "height"])
def test_field_must_be_linearised_or_exact(call):
    with pytest.raises(ValueError) as info:
        call(bn.Scene(**VALID))
    msg = str(info.value)
    assert "bogus" in msg and "linearised" in msg and "exact" in msg, msg


@pytest.mark.parametrize("call", [
    lambda s: bn.settling_velocity(s, expansion="bogus"),
    lambda s: bn.rise_velocity(s, 1.0, expansion="bogus"),
    lambda s: bn.height(s, 1.0, expansion="bogus"),
], ids=["settling", "rise", "height"])
def test_expansion_must_be_printed_or_corrected(call):
    with pytest.raises(ValueError) as info:
        call(bn.Scene(**VALID))
    msg = str(info.value)
    assert "bogus" in msg and "printed" in msg and "corrected" in msg, msg


@pytest.mark.parametrize("call", [
    lambda s: bn.settling_velocity(s, weight="heavy"),
    lambda s: bn.rise_velocity(s, 1.0, weight="heavy"),
    lambda s: bn.height(s, 1.0, weight="heavy"),
    lambda s: apparent_threshold(s, 60.0, 1.0, weight="heavy"),
    lambda s: detection_time(s, 1.0, weight="heavy"),
], ids=["settling", "rise", "height", "apparent_threshold", "detection_time"])
def test_weight_must_be_omitted_or_included(call):
    with pytest.raises(ValueError) as info:
        call(bn.Scene(**VALID))
    msg = str(info.value)
    assert "weight" in msg and "heavy" in msg and "omitted" in msg and "included" in msg, msg
