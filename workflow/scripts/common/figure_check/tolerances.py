"""How far a figure may move between two builds and still count as the same figure: the rules
of config/figure_check.yaml, and the judgement of one CSV column under its rule. The figure
check (figure.py and its comparisons) and the tests that check the committed figures use both;
docs/figure-checks.md explains every rule and why its number is what it is.

A column's rule has one of these kinds:

  number       |new - old| <= atol + rtol |old|. `scale: s` instead of atol gives the floor
               atol = rtol s, for values that cross zero or are differences of numbers of size s.
  error        a relative error. Errors below `floor` (a method's own accuracy) count as the
               floor; old and new agree when the larger is at most `factor` times the smaller.
               `floor` and `factor` may each be one number or one per value of a column
               ({by: method, values: {...}}): an ill-conditioned method's error is rounding
               amplified, and moves between CPUs by its own measured spread.
  approximate  a numerical method's value, good only to its own error (the column `error`, of
               kind error): |new - old| <= atol + factor max(err_old, err_new, floor) |old|.
  status       a verdict drawn from an error: a changed row counts only where its `error`
               column moved by more than that column's factor, or has no finite error. With
               `threshold` (the error at which the verdict changes), a changed row is noise only
               where both errors lie within the error column's factor of the threshold (that
               method's measured spread between CPUs): a flip of a closed form, or of a point whose
               errors are far from the threshold on either build, is a change.
  count        (Markdown tables) a count of rows of the figure's CSV by `of`, a status column:
               it may move by as many rows as that column's noise flips in the CSV, among the
               rows that match the table row on the columns both share.
  shown        reported with its size, never compared.

A numeric column without a rule of its own follows the figure's `numbers` rule (kind number,
by default that of `defaults:`); a text column without one must not change.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

KINDS = ("number", "error", "approximate", "status", "count", "shown")


@dataclasses.dataclass(frozen=True)
class Floor:
    """A per-row number (an error's floor, or its factor): one value, or one per value of the
    column `by` (a value not listed: `value`, 0 for a floor and 1 for a factor)."""

    value: float = 0.0
    by: str | None = None
    values: tuple[tuple[str, float], ...] = ()

    def summary(self) -> str:
        if self.by is None:
            return f"{self.value:g}"
        return f"by {self.by} (" + ", ".join(f"{key} {value:g}" for key, value in self.values) + ")"

    def of(self, table: pd.DataFrame) -> np.ndarray:
        """The floor of every row of table."""
        if self.by is None or self.by not in table:
            return np.full(len(table), self.value)
        lookup = dict(self.values)
        return table[self.by].astype(str).map(lambda key: lookup.get(key, self.value)).to_numpy(float)

    def largest(self) -> float:
        return max([self.value, *(v for _, v in self.values)])


@dataclasses.dataclass(frozen=True)
class ColumnRule:
    """How one CSV column may move (the kinds: this module's docstring). why: the reason."""

    kind: str = "number"
    rtol: float = 0.0
    atol: float = 0.0
    factor: float | Floor = 1.0
    floor: Floor = Floor()
    error: str | None = None
    why: str = ""
    threshold: float | None = None
    of: str | None = None

    def factors(self, table: pd.DataFrame) -> np.ndarray:
        """The factor of every row of table."""
        if isinstance(self.factor, Floor):
            return self.factor.of(table)
        return np.full(len(table), float(self.factor))

    def factor_summary(self) -> str:
        return self.factor.summary() if isinstance(self.factor, Floor) else f"{self.factor:g}"

    def summary(self) -> str:
        """The rule in a few words, as docs/figure-checks.md tabulates it."""
        if self.kind == "shown":
            return "shown, not compared"
        if self.kind == "error":
            return f"error: within a factor {self.factor_summary()} above the floor {self.floor.summary()}"
        if self.kind == "approximate":
            return f"approximate: good to its error ({self.error})" + (f", atol {self.atol:g}" if self.atol else "")
        if self.kind == "status" and self.threshold is not None:
            return (f"status: a change counts unless both {self.error} lie within its factor of "
                    f"the threshold {self.threshold:g}")
        if self.kind == "status":
            return f"status: a change counts where {self.error} moved beyond its factor"
        if self.kind == "count":
            return f"count: may move by the noise flips of {self.of} in the CSV"
        return f"rtol {self.rtol:g}" + (f", atol {self.atol:g}" if self.atol else "")


@dataclasses.dataclass(frozen=True)
class Tolerance:
    """How far one figure may move. The defaults demand identical files (but the PDF, which
    is always shown and never compared: its bytes follow the numbers, which are).

    rtol, atol: the rule of every numeric column not in `columns`.
    columns: column name -> ColumnRule.
    png_rms: the PNG passes when matplotlib's compare_images RMS (0-255) is at most this.
    png_shown_when_changed: columns the PNG draws whose tolerated changes move it visibly
      (a recoloured cell, a timing): where one of them changed, the PNG is shown, not compared.
    """

    rtol: float = 0.0
    atol: float = 0.0
    columns: Mapping[str, ColumnRule] = dataclasses.field(default_factory=dict)
    png_rms: float = 0.0
    png_shown_when_changed: tuple[str, ...] = ()
    md_columns: Mapping[str, ColumnRule] | None = None

    def rule(self, column: str) -> ColumnRule:
        return self.columns.get(column) or ColumnRule("number", self.rtol, self.atol)

    def markdown(self) -> "Tolerance | None":
        """The rules of the figure's Markdown tables (None: the .md must be identical)."""
        if self.md_columns is None:
            return None
        return dataclasses.replace(self, columns=self.md_columns, md_columns=None)

    def png_summary(self) -> str:
        """The PNG's rule in a few words, as docs/figure-checks.md tabulates it."""
        rule = f"RMS <= {self.png_rms:g}"
        if self.png_shown_when_changed:
            rule += f"; shown, not compared, where {', '.join(self.png_shown_when_changed)} changed"
        return rule


@dataclasses.dataclass(frozen=True)
class Tolerances:
    """Every figure's Tolerance; a figure the config does not name gets `default`."""

    default: Tolerance = Tolerance()
    figures: Mapping[str, Tolerance] = dataclasses.field(default_factory=dict)

    def of(self, figure: str) -> Tolerance:
        return self.figures.get(figure, self.default)


# ---- config/figure_check.yaml ------------------------------------------------------------

COLUMN_KEYS = {"kind", "rtol", "atol", "scale", "factor", "floor", "error", "threshold", "of", "why"}
FIGURE_KEYS = {"numbers", "columns", "png", "md"}
MD_KEYS = {"columns", "why"}
PNG_KEYS = {"rms", "shown_when_changed", "why"}


def _number(where: str, key: str, value, low: float = 0.0) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= low or math.isnan(value):
        raise ValueError(f"{where}: {key} = {value!r} is not a number >= {low:g}")
    return float(value)


def _keys(where: str, block, allowed: set[str]) -> dict:
    if not isinstance(block, dict):
        raise ValueError(f"{where}: expected a mapping of {', '.join(sorted(allowed))}, got {block!r}")
    unknown = sorted(set(block) - allowed)
    if unknown:
        raise ValueError(f"{where}: unknown key {unknown[0]!r} (allowed: {', '.join(sorted(allowed))})")
    return block


def _why(where: str, block: dict) -> str:
    why = block.get("why")
    if not isinstance(why, str) or not why.strip():
        raise ValueError(f"{where}: every tolerance needs its reason, `why: ...`")
    return " ".join(why.split())


def _floor(where: str, spec, key: str = "floor", low: float = 0.0) -> Floor:
    """A floor (or, with key="factor", a factor) from its config: a number, or {by, values}."""
    if not isinstance(spec, dict):
        return Floor(_number(where, key, spec, low))
    _keys(f"{where} {key}", spec, {"by", "values"})
    if not isinstance(spec.get("by"), str) or not isinstance(spec.get("values"), dict) or not spec["values"]:
        raise ValueError(f"{where}: {key} by a column is {{by: <column>, values: {{<value>: <{key}>, ...}}}}")
    return Floor(low, spec["by"], tuple((str(k), _number(f"{where} {key}", str(k), v, low))
                                        for k, v in spec["values"].items()))


def column_rule(where: str, block, numbers: ColumnRule) -> ColumnRule:
    """A column's rule from its config block; rtol defaults to the figure's numbers rule."""
    block = _keys(where, block, COLUMN_KEYS)
    kind = block.get("kind", "number")
    if kind not in KINDS:
        raise ValueError(f"{where}: kind = {kind!r} (allowed: {', '.join(KINDS)})")
    rtol = _number(where, "rtol", block.get("rtol", numbers.rtol))
    if "scale" in block and "atol" in block:
        raise ValueError(f"{where}: give atol or scale (atol = rtol * scale), not both")
    atol = (rtol * _number(where, "scale", block["scale"]) if "scale" in block
            else _number(where, "atol", block.get("atol", numbers.atol if kind == "number" else 0.0)))
    factor = block.get("factor", 1.0)
    factor = _floor(where, factor, "factor", 1.0) if isinstance(factor, dict) else _number(where, "factor", factor, low=1.0)
    error = block.get("error")
    if kind in ("approximate", "status") and not isinstance(error, str):
        raise ValueError(f"{where}: a column of kind {kind} names its error column (error: <column>)")
    if kind not in ("approximate", "status") and error is not None:
        raise ValueError(f"{where}: only kinds approximate and status name an error column")
    for key in ("factor", "floor"):
        if key in block and kind != "error":
            raise ValueError(f"{where}: {key} belongs to the error column (kind error)")
    threshold = block.get("threshold")
    if threshold is not None:
        if kind != "status":
            raise ValueError(f"{where}: threshold belongs to a column of kind status")
        threshold = _number(where, "threshold", threshold)
    of = block.get("of")
    if (kind == "count") != isinstance(of, str):
        raise ValueError(f"{where}: a column of kind count, and only it, names its CSV status column (of: <column>)")
    return ColumnRule(kind, rtol, atol, factor, _floor(where, block.get("floor", 0.0)), error, _why(where, block),
                      threshold, of)


def figure_tolerance(where: str, block, default: Tolerance | None = None) -> Tolerance:
    """One figure's Tolerance from its config block, over the defaults."""
    default = default or Tolerance()
    block = _keys(where, block or {}, FIGURE_KEYS)
    numbers = ColumnRule("number", default.rtol, default.atol)
    if "numbers" in block:
        numbers = column_rule(f"{where} numbers", block["numbers"], numbers)
        if numbers.kind != "number":
            raise ValueError(f"{where} numbers: the rule of every other numeric column is of kind number")
    columns = dict(default.columns)
    named = block.get("columns", {})
    if not isinstance(named, dict):
        raise ValueError(f"{where} columns: expected a mapping of column name -> rule, got {named!r}")
    for name, spec in named.items():
        columns[str(name)] = column_rule(f"{where} column {name}", spec, numbers)
    for name, rule in columns.items():
        if rule.kind in ("approximate", "status") and columns.get(rule.error, ColumnRule()).kind != "error":
            raise ValueError(f"{where} column {name}: its error column {rule.error!r} has no rule of kind error")
        if rule.kind == "count":
            raise ValueError(f"{where} column {name}: kind count belongs to a Markdown table (md: columns:)")
    md_columns = None
    if "md" in block:
        md = _keys(f"{where} md", block["md"], MD_KEYS)
        _why(f"{where} md", md)
        if not isinstance(md.get("columns"), dict):
            raise ValueError(f"{where} md: columns is a mapping of table header -> rule")
        md_columns = {str(name): column_rule(f"{where} md column {name}", spec, numbers)
                      for name, spec in md["columns"].items()}
        for name, rule in md_columns.items():
            if rule.kind == "count" and columns.get(rule.of, ColumnRule()).kind != "status":
                raise ValueError(f"{where} md column {name}: its CSV column {rule.of!r} has no rule of kind status")
            if rule.kind in ("approximate", "status"):
                raise ValueError(f"{where} md column {name}: a Markdown table's column is number, error, count or shown")
    png_rms, shown_when = default.png_rms, default.png_shown_when_changed
    if "png" in block:
        png = _keys(f"{where} png", block["png"], PNG_KEYS)
        _why(f"{where} png", png)
        png_rms = _number(f"{where} png", "rms", png.get("rms", png_rms))
        shown_when = png.get("shown_when_changed", shown_when)
        if isinstance(shown_when, str) or not all(isinstance(c, str) for c in shown_when):
            raise ValueError(f"{where} png: shown_when_changed is a list of column names, got {shown_when!r}")
        shown_when = tuple(shown_when)
    return Tolerance(numbers.rtol, numbers.atol, columns, png_rms, shown_when, md_columns)


def tolerances_from(mapping: dict | None) -> Tolerances:
    """Tolerances from the mapping of config/figure_check.yaml: `defaults:` (numbers and png,
    each with its reason) and one block per figure (numbers, columns, png); a figure not
    named gets the defaults. Errors name the figure, the key and what is allowed."""
    mapping = dict(mapping or {})
    defaults = mapping.pop("defaults", None)
    default = Tolerance()
    if defaults is not None:
        _keys("defaults", defaults, {"numbers", "png"})
        for key in ("numbers", "png"):
            if key not in defaults:
                raise ValueError(f"defaults: needs {key}: (with its reason, why: ...)")
        default = figure_tolerance("defaults", defaults)
        if default.columns:
            raise ValueError("defaults: columns belong to a figure's block")
    return Tolerances(default, {str(name): figure_tolerance(str(name), block, default)
                                for name, block in mapping.items()})


def load(path: Path) -> Tolerances:
    """config/figure_check.yaml read and checked (an absent file: identical figures demanded)."""
    import yaml

    path = Path(path)
    return tolerances_from(yaml.safe_load(path.read_text()) if path.is_file() else None)


# ---- one column judged under its rule ----------------------------------------------------

@dataclasses.dataclass
class ColumnDiff:
    """One CSV column that changed: how many rows, how many beyond the tolerance, and how far.

    max_abs, max_rel: the largest absolute and relative difference (None for text).
    max_factor: error columns: the largest ratio of the two errors, each raised to the floor.
    of_tolerance: the largest difference as a fraction of what the rule allows (above 1 is
      beyond it; inf for text that must not change; 0 for a column only shown).
    """

    name: str
    kind: str
    changed_rows: int
    beyond_rows: int = 0
    max_abs: float | None = None
    max_rel: float | None = None
    max_factor: float | None = None
    of_tolerance: float = 0.0
    note: str = ""
    noise: np.ndarray | None = dataclasses.field(default=None, repr=False)  # status: rows changed within

    @property
    def within(self) -> bool:
        return self.beyond_rows == 0


def differences(old: np.ndarray, new: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """|new - old| and |new - old| / |old| elementwise; 0 where equal (NaN == NaN, inf == inf),
    inf where one is NaN or where old is 0 and new is not."""
    same = (old == new) | (np.isnan(old) & np.isnan(new))
    with np.errstate(all="ignore"):
        absolute = np.where(same, 0.0, np.abs(new - old))
        absolute = np.where(np.isnan(absolute), math.inf, absolute)
        relative = np.where(same, 0.0, absolute / np.abs(old))
        relative = np.where(np.isnan(relative), math.inf, relative)
    return absolute, relative


def error_ratio(old: np.ndarray, new: np.ndarray, floor: np.ndarray) -> np.ndarray:
    """Per row, the larger error over the smaller, each raised to the floor first: 1 where
    they agree exactly (NaN and NaN too), inf where only one is NaN or one is 0 and the other not."""
    same = (old == new) | (np.isnan(old) & np.isnan(new))
    a, b = np.maximum(old, floor), np.maximum(new, floor)
    with np.errstate(all="ignore"):
        ratio = np.maximum(a, b) / np.minimum(a, b)
    ratio = np.where(np.isnan(ratio) | (np.minimum(a, b) == 0), math.inf, ratio)
    return np.where(same | ((a == b) & ~np.isnan(a)), 1.0, ratio)


def _factor_share(ratio: float, factor: float) -> float:
    """How much of its allowed factor a ratio of errors uses, in log terms (above 1 is beyond)."""
    if ratio <= 1:
        return 0.0
    return math.inf if factor <= 1 else math.log(ratio) / math.log(factor)


def _fraction(difference: np.ndarray, allowed: np.ndarray) -> float:
    """The largest difference / allowed (0 / 0 is 0, x / 0 is inf)."""
    with np.errstate(all="ignore"):
        share = np.where(difference == 0, 0.0, difference / allowed)
    share = np.where(np.isnan(share), math.inf, share)
    return float(share.max()) if share.size else 0.0


def _numeric(series: pd.Series) -> bool:
    return pd.api.types.is_numeric_dtype(series)


def judge_column(name: str, old_table: pd.DataFrame, new_table: pd.DataFrame,
                 tolerance: Tolerance) -> ColumnDiff | None:
    """The column `name` of two tables with the same columns and rows, judged under its rule;
    None where it did not change at all."""
    rule = tolerance.rule(name)
    a, b = old_table[name], new_table[name]
    if not (_numeric(a) and _numeric(b)):  # text: a status, a label, a rounding-dependent choice
        # an empty cell reads as missing, and pandas' text columns keep it missing (never equal to
        # itself): both sides' empty cells compare as the same empty text
        changed = a.astype(str).fillna("").to_numpy() != b.astype(str).fillna("").to_numpy()
        count = int(changed.sum())
        if not count:
            return None
        if rule.kind == "shown":
            return ColumnDiff(name, "shown", count, note="shown, not compared")
        if rule.kind == "status":
            return _judge_status(name, rule, tolerance, old_table, new_table, changed)
        return ColumnDiff(name, "text", count, count, of_tolerance=math.inf, note="text: must not change")
    old, new = a.to_numpy(float), b.to_numpy(float)
    absolute, relative = differences(old, new)
    changed = absolute != 0
    count = int(changed.sum())
    if not count:
        return None
    diff = ColumnDiff(name, rule.kind, count, max_abs=float(absolute.max()), max_rel=float(relative.max()))
    if rule.kind == "shown":
        diff.note = "shown, not compared"
        return diff
    if rule.kind == "error":
        ratio = error_ratio(old, new, rule.floor.of(old_table))
        factors = rule.factors(old_table)
        diff.max_factor = float(ratio.max())
        diff.beyond_rows = int((ratio > factors).sum())
        diff.of_tolerance = max(_factor_share(float(q), float(f)) for q, f in zip(ratio, factors))
        diff.note = f"agree within a factor {rule.factor_summary()} above their floor"
        return diff
    if rule.kind == "count":  # judged with the CSV's flips: judge_count
        diff.note = f"a count of {rule.of}: judged against the CSV's noise flips"
        return diff
    if rule.kind == "approximate":
        error = tolerance.rule(rule.error)
        e_old, e_new = (t[rule.error].to_numpy(float) for t in (old_table, new_table))
        own = np.fmax(np.fmax(e_old, e_new), error.floor.of(old_table))  # fmax: a NaN error counts as the floor
        with np.errstate(all="ignore"):
            allowed = rule.atol + error.factors(old_table) * own * np.abs(old)
        diff.note = f"good to {error.factor_summary()} times its own error ({rule.error})"
    else:
        with np.errstate(all="ignore"):
            allowed = rule.atol + rule.rtol * np.abs(old)
    diff.beyond_rows = int((changed & ~(absolute <= allowed)).sum())  # NaN allowed (a NaN baseline): beyond
    diff.of_tolerance = _fraction(absolute, allowed)
    return diff


def _judge_status(name: str, rule: ColumnRule, tolerance: Tolerance, old_table: pd.DataFrame,
                  new_table: pd.DataFrame, changed: np.ndarray) -> ColumnDiff:
    """A status column whose rows `changed`: noise where its error column says rounding moved it."""
    error = tolerance.rule(rule.error)
    e_old, e_new = (t[rule.error].to_numpy(float) for t in (old_table, new_table))
    factors = error.factors(old_table)
    finite = np.isfinite(e_old) & np.isfinite(e_new)  # no error to weigh a failure by: a change
    ratio = np.where(finite, error_ratio(e_old, e_new, error.floor.of(old_table)), math.inf)
    moved = float(ratio[changed].max())
    if rule.threshold is None:
        beyond = changed & (ratio > factors)
        note = f"a change counts where {rule.error} moved by more than {error.factor_summary()} times"
        share = max(_factor_share(float(q), float(f)) for q, f in zip(ratio[changed], factors[changed]))
    else:  # noise only where both errors lie within the method's spread of the threshold
        with np.errstate(all="ignore"):
            distance = np.where(finite, np.maximum(np.abs(np.log(e_old / rule.threshold)),
                                                   np.abs(np.log(e_new / rule.threshold))), math.inf)
        distance = np.where(np.isnan(distance), math.inf, distance)
        beyond = changed & ~(distance <= np.log(factors))
        note = (f"a change counts unless both {rule.error} lie within {error.factor_summary()} times "
                f"of the threshold {rule.threshold:g}")
        share = max(float(d / math.log(f)) if f > 1 else math.inf for d, f in zip(distance[changed], factors[changed]))
    return ColumnDiff(name, "status", int(changed.sum()), int(beyond.sum()), max_factor=moved,
                      of_tolerance=share, note=note, noise=changed & ~beyond)


def judge_count(name: str, rule: ColumnRule, old_table: pd.DataFrame, new_table: pd.DataFrame,
                csv_old: pd.DataFrame | None, flips: ColumnDiff | None) -> ColumnDiff | None:
    """A Markdown table's count of CSV rows by a status: each table row may move by as many rows
    as the CSV's noise flips of that status among the CSV rows matching it on the shared columns."""
    old, new = (pd.to_numeric(t[name], errors="coerce").to_numpy(float) for t in (old_table, new_table))
    delta = np.abs(new - old)
    delta = np.where(np.isnan(old) & np.isnan(new), 0.0, np.where(np.isnan(delta), math.inf, delta))
    changed = delta != 0
    if not changed.any():
        return None
    allowed = np.zeros(len(old_table))
    if csv_old is not None and flips is not None and flips.noise is not None:
        keys = [c for c in old_table.columns if c in csv_old.columns and c != rule.of]
        for i, row in old_table.reset_index(drop=True).iterrows():
            match = np.ones(len(csv_old), bool)
            for key in keys:
                match &= _same_cells(csv_old[key], row[key])
            allowed[i] = float((match & flips.noise).sum())
    beyond = changed & (delta > allowed)
    return ColumnDiff(name, "count", int(changed.sum()), int(beyond.sum()), max_abs=float(delta.max()),
                      of_tolerance=_fraction(delta, allowed),
                      note=f"may move by the noise flips of {rule.of} in the CSV")


def _same_cells(column: pd.Series, value) -> np.ndarray:
    """column == value, as numbers where both are (a table's "2" is the CSV's 2), else as text."""
    number = pd.to_numeric(pd.Series([value]), errors="coerce").iloc[0]
    if _numeric(column) and not math.isnan(number):
        return column.to_numpy(float) == number
    return column.astype(str).to_numpy() == str(value)
