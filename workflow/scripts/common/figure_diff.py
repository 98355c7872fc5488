"""What changed between two builds of the figures: the comparison behind `make check-figures`
and behind the test that the committed figures equal a fresh build (one implementation).

A figure is every file figures/<name>.* (a CSV, a PNG, a PDF; figures/claims.md is a figure
of its own). Each file is compared with its baseline (the committed one):

- CSV: the same columns and rows, then per column the largest absolute and relative
  difference (numeric columns) or the count of changed rows (text columns); 0 is identical.
- PNG: the count of changed pixels and the largest channel difference (0-255), and a
  difference image: the baseline faded to grey with every changed pixel in red.
- PDF and any other file: identical bytes or not (the builds are deterministic).

The files' results combine into one status per figure (STATUSES), which passes or fails
against the figure's Tolerance. pytest-mpl's summary (baseline, result and difference image
side by side) is the model of the HTML report; this one also reports the numbers.
Matplotlib's own matplotlib.testing.compare gives an RMS per image, which says neither how
many pixels moved nor which numbers did, hence this module.
"""

from __future__ import annotations

import dataclasses
import difflib
import html
import io
import math
from pathlib import Path

import numpy as np
import pandas as pd
from PIL import Image

# One status per figure, most serious first (the report sorts by it).
MISSING = "missing"  # the pipeline builds it, but no committed file
NOT_BUILT = "not built"  # committed, but the pipeline no longer builds it
CORRUPT = "corrupt"  # a CSV or PNG that cannot be read
COLUMNS_CHANGED = "columns changed"  # the CSV's header differs
ROWS_CHANGED = "rows changed"  # the CSV's number of rows differs
NUMBERS_CHANGED = "numbers changed"  # the CSV's values moved beyond the tolerance
TEXT_CHANGED = "text changed"  # a text figure (claims.md) differs
FORMAT_CHANGED = "format changed"  # the CSV's bytes differ, its values do not
PIXELS_ONLY = "pixels only"  # the CSV is identical, the PNG is not
PDF_ONLY = "pdf only"  # the CSV and PNG are identical, the PDF is not
WITHIN_TOLERANCE = "within tolerance"  # the CSV's values moved, by no more than the tolerance
IDENTICAL = "identical"
STATUSES = (MISSING, NOT_BUILT, CORRUPT, COLUMNS_CHANGED, ROWS_CHANGED, NUMBERS_CHANGED, TEXT_CHANGED,
            FORMAT_CHANGED, PIXELS_ONLY, PDF_ONLY, WITHIN_TOLERANCE, IDENTICAL)
PASSING = (WITHIN_TOLERANCE, IDENTICAL)

# The status of one file: IDENTICAL, CHANGED, MISSING, NOT_BUILT, CORRUPT, or for a CSV
# COLUMNS_CHANGED, ROWS_CHANGED, FORMAT_CHANGED, WITHIN_TOLERANCE, NUMBERS_CHANGED.
CHANGED = "changed"


@dataclasses.dataclass(frozen=True)
class Tolerance:
    """How far a figure may move and still pass. The defaults demand identical files.

    atol, rtol: a CSV value passes when |new - baseline| <= atol + rtol * |baseline|.
    ignore_columns: CSV columns not compared (timings, and what is derived from them).
    ignore_images: the PNG and PDF are compared and shown but never fail the figure (for a
      chart of timings, whose pixels move with every run).
    """

    atol: float = 0.0
    rtol: float = 0.0
    ignore_columns: tuple[str, ...] = ()
    ignore_images: bool = False


def tolerances_from(mapping: dict | None) -> dict[str, Tolerance]:
    """{figure: Tolerance} from the mapping of config/figure_check.yaml (figure -> keys of Tolerance)."""
    fields = {f.name for f in dataclasses.fields(Tolerance)}
    out = {}
    for figure, keys in (mapping or {}).items():
        unknown = sorted(set(keys or {}) - fields)
        if unknown:
            raise ValueError(f"figure check tolerance of {figure}: unknown key {unknown[0]!r} "
                             f"(allowed: {', '.join(sorted(fields))})")
        keys = dict(keys or {})
        for key in ("atol", "rtol"):
            if key in keys and not (isinstance(keys[key], (int, float)) and keys[key] >= 0):
                raise ValueError(f"figure check tolerance of {figure}: {key} = {keys[key]!r} "
                                 f"is not a number >= 0")
        keys["ignore_columns"] = tuple(keys.get("ignore_columns", ()))
        out[figure] = Tolerance(**keys)
    return out


@dataclasses.dataclass
class FileDiff:
    """A file compared with its baseline; detail says what differs, in words."""

    status: str
    detail: str = ""
    excerpt: str = ""  # for a text file: the first changed lines, as a unified diff


@dataclasses.dataclass
class ColumnDiff:
    """One CSV column: the largest absolute and relative difference (None for a text column)
    and how many rows changed."""

    name: str
    changed_rows: int
    max_abs: float | None = None
    max_rel: float | None = None
    within: bool = False  # within the tolerance (never for a text column)


@dataclasses.dataclass
class CsvDiff(FileDiff):
    columns: list[ColumnDiff] = dataclasses.field(default_factory=list)  # the changed ones only

    def worst(self) -> ColumnDiff | None:
        """The column with the largest relative difference (text columns count as infinite)."""
        key = lambda c: math.inf if c.max_rel is None else c.max_rel
        return max(self.columns, key=key, default=None)


@dataclasses.dataclass
class PngDiff(FileDiff):
    changed_pixels: int = 0
    total_pixels: int = 0
    max_channel_diff: int = 0  # the largest |new - baseline| over R, G, B, A (0-255)
    diff_image: np.ndarray | None = dataclasses.field(default=None, repr=False)  # RGBA uint8


def _presence(baseline: Path, new: Path) -> FileDiff | None:
    """MISSING or NOT_BUILT when one side is absent; None when both exist."""
    if not Path(baseline).is_file() and not Path(new).is_file():
        return FileDiff(NOT_BUILT, "neither the committed nor the new file exists")
    if not Path(baseline).is_file():
        return FileDiff(MISSING, f"no committed {Path(baseline).name}")
    if not Path(new).is_file():
        return FileDiff(NOT_BUILT, f"the pipeline did not build {Path(new).name}")
    return None


def _read_csv(path: Path) -> pd.DataFrame | str:
    """The table, or why it cannot be read."""
    try:
        return pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError, ValueError) as error:
        return f"{Path(path).name}: {str(error).splitlines()[0] if str(error) else type(error).__name__}"


def _differences(old: np.ndarray, new: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """|new - old| and |new - old| / |old| elementwise; 0 where equal (NaN == NaN, inf == inf),
    inf where one is NaN or where old is 0 and new is not."""
    same = (old == new) | (np.isnan(old) & np.isnan(new))
    with np.errstate(all="ignore"):
        absolute = np.where(same, 0.0, np.abs(new - old))
        absolute = np.where(np.isnan(absolute), math.inf, absolute)
        relative = np.where(same, 0.0, absolute / np.abs(old))
        relative = np.where(np.isnan(relative), math.inf, relative)
    return absolute, relative


def compare_csv(baseline: Path, new: Path, tolerance: Tolerance = Tolerance()) -> CsvDiff:
    """The new CSV against the committed one: header, row count, then every value."""
    absent = _presence(baseline, new)
    if absent:
        return CsvDiff(absent.status, absent.detail)
    if Path(baseline).read_bytes() == Path(new).read_bytes():
        return CsvDiff(IDENTICAL)
    old_table, new_table = _read_csv(baseline), _read_csv(new)
    for side, table in (("committed", old_table), ("new", new_table)):
        if isinstance(table, str):
            return CsvDiff(CORRUPT, f"{side} CSV unreadable: {table}")
    ignored = [c for c in tolerance.ignore_columns if c in old_table.columns or c in new_table.columns]
    old_table = old_table.drop(columns=ignored, errors="ignore")
    new_table = new_table.drop(columns=ignored, errors="ignore")
    old_columns, new_columns = list(old_table.columns), list(new_table.columns)
    if old_columns != new_columns:
        added = [c for c in new_columns if c not in old_columns]
        removed = [c for c in old_columns if c not in new_columns]
        words = ([f"added {', '.join(added)}"] if added else []) + ([f"removed {', '.join(removed)}"] if removed else [])
        return CsvDiff(COLUMNS_CHANGED, "; ".join(words) or "columns reordered")
    if len(old_table) != len(new_table):
        return CsvDiff(ROWS_CHANGED, f"{len(old_table)} rows -> {len(new_table)}")
    columns = []
    for name in old_columns:
        a, b = old_table[name], new_table[name]
        if pd.api.types.is_numeric_dtype(a) and pd.api.types.is_numeric_dtype(b):
            a, b = a.to_numpy(float), b.to_numpy(float)
            absolute, relative = _differences(a, b)
            changed = int(np.count_nonzero(absolute))
            if changed:
                with np.errstate(all="ignore"):
                    within = bool(np.all(absolute <= tolerance.atol + tolerance.rtol * np.abs(a)))
                columns.append(ColumnDiff(name, changed, float(absolute.max()), float(relative.max()), within))
        else:
            changed = int((a.astype(str).to_numpy() != b.astype(str).to_numpy()).sum())
            if changed:
                columns.append(ColumnDiff(name, changed))
    note = f"not compared: {', '.join(ignored)}" if ignored else ""
    if not columns:
        return CsvDiff(IDENTICAL if ignored else FORMAT_CHANGED,
                       note or "the same values written differently")
    status = WITHIN_TOLERANCE if all(c.within for c in columns) else NUMBERS_CHANGED
    worst = max(columns, key=lambda c: math.inf if c.max_rel is None else c.max_rel)
    words = f"{len(columns)} column(s) changed, worst {worst.name}: {describe_column(worst)}"
    return CsvDiff(status, "; ".join(filter(None, [words, note])), columns=columns)


def describe_column(column: ColumnDiff) -> str:
    if column.max_abs is None:
        return f"{column.changed_rows} row(s) of text differ"
    return f"max abs {column.max_abs:.3g}, max rel {column.max_rel:.3g} ({column.changed_rows} row(s))"


def _read_png(path: Path) -> np.ndarray | str:
    """The image as an RGBA uint8 array, or why it cannot be read."""
    try:
        with Image.open(path) as image:
            image.load()
            return np.asarray(image.convert("RGBA"))
    except (OSError, SyntaxError, ValueError, Image.DecompressionBombError) as error:
        return f"{Path(path).name}: {error}"


def difference_image(old: np.ndarray, changed: np.ndarray) -> np.ndarray:
    """The baseline faded to light grey on white, every changed pixel in red (RGBA uint8)."""
    rgb = old[..., :3].astype(float)
    alpha = old[..., 3:4].astype(float) / 255.0
    grey = (rgb * alpha + 255.0 * (1.0 - alpha)).mean(axis=2)
    faded = 255.0 - 0.25 * (255.0 - grey)
    out = np.empty(old.shape[:2] + (4,), np.uint8)
    out[..., 0] = out[..., 1] = out[..., 2] = faded.astype(np.uint8)
    out[..., 3] = 255
    out[changed] = (230, 0, 0, 255)
    return out


def compare_png(baseline: Path, new: Path) -> PngDiff:
    """Pixel by pixel: how many pixels changed, by how much at most, and where (diff_image).
    Images of different sizes are compared on the larger canvas, padded with transparency."""
    absent = _presence(baseline, new)
    if absent:
        return PngDiff(absent.status, absent.detail)
    old, fresh = _read_png(baseline), _read_png(new)
    for side, image in (("committed", old), ("new", fresh)):
        if isinstance(image, str):
            return PngDiff(CORRUPT, f"{side} PNG unreadable: {image}")
    detail = ""
    if old.shape != fresh.shape:
        detail = f"size {old.shape[1]}x{old.shape[0]} -> {fresh.shape[1]}x{fresh.shape[0]}"
        shape = (max(old.shape[0], fresh.shape[0]), max(old.shape[1], fresh.shape[1]), 4)
        old, fresh = (np.pad(a, [(0, shape[0] - a.shape[0]), (0, shape[1] - a.shape[1]), (0, 0)])
                      for a in (old, fresh))
    delta = np.abs(old.astype(np.int16) - fresh.astype(np.int16))
    changed = delta.max(axis=2) > 0
    count = int(changed.sum())
    if not count and Path(baseline).read_bytes() != Path(new).read_bytes():
        detail = "the same pixels, different bytes"
    result = PngDiff(CHANGED if count else IDENTICAL, detail, changed_pixels=count, total_pixels=changed.size,
                     max_channel_diff=int(delta.max()))
    if count:
        result.diff_image = difference_image(old, changed)
        result.detail = detail or f"{count} of {changed.size} pixels changed, max channel diff {result.max_channel_diff}"
    return result


def compare_bytes(baseline: Path, new: Path) -> FileDiff:
    """Identical bytes or not: the PDF (deterministic builds) and any file without its own comparison."""
    absent = _presence(baseline, new)
    if absent:
        return absent
    old, fresh = Path(baseline).read_bytes(), Path(new).read_bytes()
    if old == fresh:
        return FileDiff(IDENTICAL)
    if Path(new).suffix in (".md", ".txt", ".csv", ".tex", ".html"):
        lines = list(difflib.unified_diff(old.decode(errors="replace").splitlines(),
                                          fresh.decode(errors="replace").splitlines(),
                                          "committed", "new", lineterm="", n=0))
        changed = sum(1 for line in lines[2:] if line[:1] in "+-")
        return FileDiff(CHANGED, f"{changed} line(s) added or removed", "\n".join(lines[:EXCERPT_LINES]))
    return FileDiff(CHANGED, f"{len(old)} bytes -> {len(fresh)}")


compare_pdf = compare_bytes
EXCERPT_LINES = 40  # of a text file's unified diff, in the report


@dataclasses.dataclass
class FigureCheck:
    """One figure: its status, whether that passes its tolerance, and each file's comparison."""

    name: str
    status: str
    passed: bool
    files: dict[str, FileDiff]  # suffix (".csv", ".png", ".pdf", ".md", ...) -> its comparison
    notes: list[str] = dataclasses.field(default_factory=list)

    def summary(self) -> str:
        """One line: the status and what each file says."""
        words = [f"{suffix[1:]}: {diff.status}" + (f" ({diff.detail})" if diff.detail else "")
                 for suffix, diff in self.files.items() if diff.status != IDENTICAL or diff.detail]
        return f"{self.name}: {self.status}" + (" - " + "; ".join(words) if words else "") + (
            " [" + "; ".join(self.notes) + "]" if self.notes else "")


def compare_file(baseline: Path, new: Path, tolerance: Tolerance = Tolerance()) -> FileDiff:
    suffix = Path(new).suffix
    if suffix == ".csv":
        return compare_csv(baseline, new, tolerance)
    if suffix == ".png":
        return compare_png(baseline, new)
    return compare_bytes(baseline, new)


def figure_status(files: dict[str, FileDiff], tolerance: Tolerance = Tolerance()) -> tuple[str, list[str]]:
    """The figure's status from its files' comparisons, and notes on what did not count."""
    statuses = {suffix: diff.status for suffix, diff in files.items()}
    for status in (MISSING, NOT_BUILT, CORRUPT):
        if status in statuses.values():
            return status, []
    csv = statuses.get(".csv")
    if csv in (COLUMNS_CHANGED, ROWS_CHANGED, NUMBERS_CHANGED):
        return csv, []
    others = [s for s in files if s not in (".csv", ".png", ".pdf")]
    if any(statuses[s] != IDENTICAL for s in others):
        return TEXT_CHANGED, []
    if csv == FORMAT_CHANGED:
        return FORMAT_CHANGED, []
    image_changes = [s for s in (".png", ".pdf") if statuses.get(s, IDENTICAL) != IDENTICAL]
    if csv == WITHIN_TOLERANCE:
        return WITHIN_TOLERANCE, [f"{s[1:]} differs (within the figure's tolerance)" for s in image_changes]
    if image_changes and tolerance.ignore_images:
        return IDENTICAL, [f"{', '.join(s[1:] for s in image_changes)} differ(s): not compared (timings)"]
    if ".png" in image_changes:
        return PIXELS_ONLY, []
    if ".pdf" in image_changes:
        return PDF_ONLY, []
    return IDENTICAL, []


def compare_figure(name: str, baseline_dir: Path, new_dir: Path, tolerance: Tolerance = Tolerance()) -> FigureCheck:
    """Every file <name>.* of either directory compared with its namesake."""
    suffixes = sorted({p.suffix for d in (baseline_dir, new_dir) for p in Path(d).glob(f"{name}.*")
                       if p.is_file() and p.stem == name},
                      key=lambda s: ({".csv": 0, ".png": 1, ".pdf": 2}.get(s, 3), s))
    if not suffixes:  # neither side has it: the pipeline does not build it and nothing is committed
        files = {"": FileDiff(NOT_BUILT, f"no file {name}.* in either directory")}
    else:
        files = {s: compare_file(Path(baseline_dir) / f"{name}{s}", Path(new_dir) / f"{name}{s}", tolerance)
                 for s in suffixes}
    status, notes = figure_status(files, tolerance)
    return FigureCheck(name, status, status in PASSING, files, notes)


def figure_names(*directories: Path) -> list[str]:
    """Every figure (file stem) in any of the directories, hidden files aside."""
    return sorted({p.stem for d in directories if Path(d).is_dir() for p in Path(d).iterdir()
                   if p.is_file() and not p.name.startswith(".")})


def compare_figures(baseline_dir: Path, new_dir: Path, tolerances: dict[str, Tolerance] | None = None) -> list[FigureCheck]:
    """Every figure of either directory, the failing ones first (most serious status first)."""
    tolerances = tolerances or {}
    checks = [compare_figure(name, baseline_dir, new_dir, tolerances.get(name, Tolerance()))
              for name in figure_names(baseline_dir, new_dir)]
    return sorted(checks, key=lambda c: (c.passed, STATUSES.index(c.status), c.name))


# ---- reports ---------------------------------------------------------------------------

def _csv_cell(diff: FileDiff | None) -> str:
    if diff is None:
        return "-"
    if isinstance(diff, CsvDiff) and diff.columns:
        worst = diff.worst()
        more = f" (+{len(diff.columns) - 1} col)" if len(diff.columns) > 1 else ""
        if worst.max_abs is None:
            return f"{worst.name}: {worst.changed_rows} rows{more}"
        return f"{worst.name}: abs {worst.max_abs:.3g} rel {worst.max_rel:.3g}{more}"
    if diff.status == IDENTICAL:
        return "0"
    return diff.status


def _png_cell(diff: FileDiff | None) -> str:
    if diff is None:
        return "-"
    if isinstance(diff, PngDiff) and diff.status in (IDENTICAL, CHANGED):
        return f"{diff.changed_pixels} px, max {diff.max_channel_diff}" if diff.changed_pixels else "0"
    return diff.status


def _pdf_cell(diff: FileDiff | None) -> str:
    if diff is None:
        return "-"
    return {IDENTICAL: "identical", CHANGED: "differs"}.get(diff.status, diff.status)


def render_table(checks: list[FigureCheck]) -> str:
    """The report as a plain-text table for the terminal, with a closing verdict."""
    header = ("figure", "status", "CSV: worst column", "PNG: changed", "PDF", "other")
    rows = [(c.name, c.status + ("" if c.passed else " *"), _csv_cell(c.files.get(".csv")),
             _png_cell(c.files.get(".png")), _pdf_cell(c.files.get(".pdf")),
             ", ".join(f"{s[1:] or 'files'}: {_pdf_cell(d)}" for s, d in c.files.items()
                       if s not in (".csv", ".png", ".pdf")) or "-") for c in checks]
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    line = lambda r: "  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip()
    out = [line(header), line(["-" * w for w in widths]), *map(line, rows)]
    for c in checks:
        if not c.passed or c.notes:
            out.append("  " + c.summary())
    failed = [c.name for c in checks if not c.passed]
    out.append(f"{len(failed)} of {len(checks)} figures changed beyond their tolerance (*)"
               + (": " + ", ".join(failed) if failed else "") if failed
               else f"all {len(checks)} figures identical or within their tolerance")
    return "\n".join(out)


_STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; margin-bottom: .2em; }
p.verdict { font-size: 1.1em; }
table.figures { border-collapse: collapse; width: 100%; }
table.figures > tbody > tr > td, table.figures > thead > tr > th {
  border-top: 1px solid #ccc; padding: .5em; vertical-align: top; text-align: left; }
.status { font-weight: bold; padding: .15em .5em; border-radius: .3em; white-space: nowrap; }
.fail { background: #fdd; color: #900; } .pass { background: #dfd; color: #060; }
table.numbers { border-collapse: collapse; font-size: .85em; margin-top: .3em; }
table.numbers td, table.numbers th { border: 1px solid #ddd; padding: .1em .4em; text-align: right; }
.images { display: flex; gap: .5em; }
.images figure { margin: 0; flex: 1 1 0; min-width: 0; max-width: 420px; }
.images figcaption { font-size: .8em; color: #555; }
.images img { width: 100%; border: 1px solid #ccc; }
.thumb figure { flex: 0 0 140px; }
td.numbers { width: 30%; } td.images-cell { width: 55%; }
pre { font-size: .75em; white-space: pre-wrap; max-width: 60em; }
small { color: #555; }
"""


def _numbers_html(check: FigureCheck) -> str:
    parts = []
    for suffix, diff in check.files.items():
        text = f"<b>{html.escape(suffix[1:] or 'files')}</b>: {html.escape(diff.status)}"
        if diff.detail:
            text += f" <small>({html.escape(diff.detail)})</small>"
        parts.append(f"<div>{text}</div>")
        if diff.excerpt:
            parts.append(f"<details><summary>changed lines</summary><pre>{html.escape(diff.excerpt)}</pre></details>")
        if isinstance(diff, CsvDiff) and diff.columns:
            rows = "".join(
                f"<tr><td style='text-align:left'>{html.escape(c.name)}</td>"
                f"<td>{'-' if c.max_abs is None else f'{c.max_abs:.3g}'}</td>"
                f"<td>{'-' if c.max_rel is None else f'{c.max_rel:.3g}'}</td><td>{c.changed_rows}</td></tr>"
                for c in diff.columns)
            parts.append("<table class='numbers'><tr><th>column</th><th>max abs</th><th>max rel</th>"
                         f"<th>rows changed</th></tr>{rows}</table>")
    parts += [f"<div><small>{html.escape(n)}</small></div>" for n in check.notes]
    return "".join(parts)


def _images_html(images: dict[str, str]) -> str:
    if not images:
        return ""
    if set(images) == {"same"}:
        return (f"<div class='images thumb'><figure><img src='{html.escape(images['same'])}' alt=''>"
                "<figcaption>committed = new</figcaption></figure></div>")
    captions = {"baseline": "committed", "new": "new", "diff": "difference (changed pixels red)"}
    return "<div class='images'>" + "".join(
        f"<figure><a href='{html.escape(src)}'><img src='{html.escape(src)}' alt='{key}'></a>"
        f"<figcaption>{captions.get(key, key)}</figcaption></figure>"
        for key, src in images.items()) + "</div>"


def render_html(checks: list[FigureCheck], images: dict[str, dict[str, str]] | None = None,
                title: str = "Figure check") -> str:
    """The report page: a verdict, then one row per figure with its status, its numbers and
    its images; images maps a figure to {"baseline"|"new"|"diff": relative URL}, or to
    {"same": URL} when the committed and new PNG are identical."""
    images = images or {}
    failed = [c for c in checks if not c.passed]
    verdict = (f"{len(failed)} of {len(checks)} figures changed beyond their tolerance: "
               + ", ".join(c.name for c in failed)) if failed else (
        f"All {len(checks)} figures are identical to the committed ones or within their tolerance.")
    rows = "".join(
        f"<tr id='{html.escape(c.name)}'><td><b>{html.escape(c.name)}</b></td>"
        f"<td><span class='status {'pass' if c.passed else 'fail'}'>{html.escape(c.status)}</span></td>"
        f"<td class='numbers'>{_numbers_html(c)}</td>"
        f"<td class='images-cell'>{_images_html(images.get(c.name, {}))}</td></tr>"
        for c in checks)
    buffer = io.StringIO()
    buffer.write(f"<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
                 f"<style>{_STYLE}</style></head><body>\n<h1>{html.escape(title)}</h1>\n"
                 f"<p class='verdict'>{html.escape(verdict)}</p>\n"
                 "<p><small>Committed figures/ against a fresh build of every figure. CSV: the largest "
                 "absolute and relative difference per changed column (0: identical); PNG: changed "
                 "pixels and the largest channel difference (0-255); PDF: identical bytes or not. "
                 "<code>make update-figures</code> accepts the new figures.</small></p>\n"
                 "<table class='figures'><thead><tr><th>figure</th><th>status</th><th>numbers</th>"
                 f"<th>images</th></tr></thead><tbody>{rows}</tbody></table>\n</body></html>\n")
    return buffer.getvalue()


def write_png(image: np.ndarray, path: Path) -> None:
    """Save an RGBA uint8 array (a difference image) without metadata."""
    Image.fromarray(image, "RGBA").save(path, optimize=True)
