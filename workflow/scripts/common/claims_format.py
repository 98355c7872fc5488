"""How figures/claims.md writes things: the verdict words, numbers, cells and table rows.

Every section of the claims table (common/claims_paper.py, common/claims_dem.py) formats
through these, so that a number reads the same in every section and a test of the format
tests all of them.
"""

import math

import numpy as np

SUPPORTED, CONTRADICTED, UNTESTABLE = "supported", "contradicted", "not testable here"


def fmt(x, digits=4):
    """A number for the table: 4 significant digits, nan/inf spelled out."""
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x != 0 and not 1e-3 <= abs(x) < 1e5:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}"


def pm(x, se):
    """'x ± se' (3 and 2 significant digits), or x alone where there is no standard error."""
    return f"{fmt(x, 3)} ± {fmt(se, 2)}" if np.isfinite(se) else fmt(x, 3)


def phi_list(values):
    """'φ = 1, 1.5, 2', or 'none'."""
    values = list(values)
    return "none" if not values else "φ = " + ", ".join(fmt(p, 3) for p in values)


def cell(lines):
    """Lines as one Markdown table cell."""
    return "<br>".join(str(l).replace("|", "\\|") for l in lines)


def quoted(quote):
    """A claim in the paper's words, with where it stands: “...” (Sec. ...)."""
    return f"“{quote['quote']}” ({quote['section']})"


def table_header(*names):
    """A Markdown table's header and rule lines."""
    return [table_row(*names), "|" + "---|" * len(names)]


def table_row(*cells):
    """One Markdown table row of already formatted cells."""
    return "| " + " | ".join(str(c) for c in cells) + " |"
