"""Two helpers every module of the library uses: refusing a keyword value outside its
choices, and returning a 0-d array as a numpy scalar."""

from __future__ import annotations

import numpy as np


def check_choice(name: str, value, allowed) -> None:
    """Raise ValueError naming the keyword, its value and the allowed choices."""
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"{name} = {value!r} is not one of the allowed values {', '.join(map(repr, allowed))}")


def scalar(x):
    """x as an array, or as a numpy scalar where it has no dimensions (what a scalar scene gives)."""
    x = np.asarray(x)
    return x[()] if x.ndim == 0 else x
