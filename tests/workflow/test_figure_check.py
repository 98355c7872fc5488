"""The figure check (`make check-figures`, workflow/scripts/common/figure_check/, its
tolerances.py too) on small synthetic figures: each kind of change gets its named status and
its numbers, each kind of tolerance (docs/figure-checks.md) passes what it should and fails
what it should, and bad input (a missing or corrupt file, a changed header, a bad rule) is a
status or a message, never a traceback. The proofs on the real figures are in
test_figure_check_proofs.py."""

import csv
import math
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest
from PIL import Image

import check_figures
from common import figure_check as fd

TABLE = pd.DataFrame({"D": [2, 2, 2], "field": ["exact", "exact", "linearised"],
                      "phi": [1.0, 2.0, 4.0], "u_s": [0.0, 0.25, 1.5]})


def write_figure(folder, name="fig", table=TABLE, pixels=None, pdf=b"%PDF-1.4 lines and text\n"):
    folder.mkdir(parents=True, exist_ok=True)
    table.to_csv(folder / f"{name}.csv", index=False, float_format="%.17g", lineterminator="\n")
    if pixels is None:
        pixels = np.full((8, 10, 4), 255, np.uint8)
    Image.fromarray(pixels, "RGBA").save(folder / f"{name}.png")
    (folder / f"{name}.pdf").write_bytes(pdf)
    return folder


@pytest.fixture
def pair(tmp_path):
    """A committed figure and an identical new build of it."""
    return write_figure(tmp_path / "committed"), write_figure(tmp_path / "new")


def test_identical_builds_are_identical_with_zero_differences(pair):
    check = fd.compare_figure("fig", *pair)
    assert (check.status, check.passed) == (fd.IDENTICAL, True)
    assert fd.compare_png(pair[0] / "fig.png", pair[1] / "fig.png").changed_pixels == 0
    assert "0" in fd.render_table([check]) and "all 1 figures identical" in fd.render_table([check])


def test_a_perturbed_csv_value_is_numbers_changed_with_its_absolute_and_relative_difference(pair):
    committed, new = pair
    table = TABLE.copy()
    table.loc[2, "u_s"] = 1.5 * (1 + 1e-9)
    write_figure(new, table=table)
    check = fd.compare_figure("fig", committed, new)
    assert (check.status, check.passed) == (fd.NUMBERS_CHANGED, False)
    (column,) = check.files[".csv"].columns
    assert column.name == "u_s" and column.changed_rows == 1
    assert column.max_abs == pytest.approx(1.5e-9, rel=1e-6) and column.max_rel == pytest.approx(1e-9, rel=1e-6)
    assert "u_s" in fd.render_table([check]) and "numbers changed" in fd.render_html([check])


def test_a_value_moving_off_zero_has_infinite_relative_difference(pair):
    committed, new = pair
    table = TABLE.copy()
    table.loc[0, "u_s"] = 1e-300
    write_figure(new, table=table)
    (column,) = fd.compare_csv(committed / "fig.csv", new / "fig.csv").columns
    assert column.max_abs == 1e-300 and column.max_rel == np.inf


def test_a_change_within_the_figures_tolerance_passes_and_beyond_it_fails(pair):
    committed, new = pair
    table = TABLE.copy()
    table.loc[2, "u_s"] = 1.5 * (1 + 1e-9)
    write_figure(new, table=table)
    loose = fd.compare_figure("fig", committed, new, fd.Tolerance(rtol=1e-8))
    tight = fd.compare_figure("fig", committed, new, fd.Tolerance(rtol=1e-10))
    assert (loose.status, loose.passed) == (fd.WITHIN_TOLERANCE, True)
    assert (tight.status, tight.passed) == (fd.NUMBERS_CHANGED, False)


def test_a_changed_text_value_counts_its_rows(pair):
    committed, new = pair
    table = TABLE.copy()
    table.loc[0, "field"] = "linearised"
    write_figure(new, table=table)
    check = fd.compare_figure("fig", committed, new, fd.Tolerance(rtol=1.0))  # no tolerance for text
    (column,) = check.files[".csv"].columns
    assert (check.status, column.name, column.changed_rows, column.max_abs) == (fd.NUMBERS_CHANGED, "field", 1, None)


def test_an_empty_text_cell_equals_an_empty_text_cell_and_a_filled_one_does_not():
    old = pd.DataFrame({"least": ["weight", None, "archimedes"], "x": [1.0, 2.0, 3.0]})
    assert fd.judge_column("least", old, old.copy(), fd.Tolerance(rtol=1e-8)) is None
    filled = old.assign(least=["weight", "enskog", "archimedes"])
    assert fd.judge_column("least", old, filled, fd.Tolerance(rtol=1e-8)).changed_rows == 1


def test_a_shown_column_is_reported_with_its_size_but_not_compared(pair):
    committed, new = pair
    write_figure(new, table=TABLE.assign(u_s=TABLE["u_s"] * 2, field=["a", "b", "c"]))
    shown = fd.ColumnRule("shown", why="timings")
    check = fd.compare_figure("fig", committed, new, fd.Tolerance(columns={"u_s": shown, "field": shown}))
    assert (check.status, check.passed) == (fd.WITHIN_TOLERANCE, True)
    columns = {c.name: c for c in check.files[".csv"].columns}
    assert columns["u_s"].max_rel == 1.0 and columns["u_s"].changed_rows == 2 and columns["field"].changed_rows == 3
    assert "shown, not compared" in check.files[".csv"].detail


def test_a_changed_pixel_with_identical_numbers_is_pixels_changed_with_a_difference_image(pair):
    committed, new = pair
    pixels = np.full((8, 10, 4), 255, np.uint8)
    pixels[3, 4] = (255, 200, 255, 255)
    write_figure(new, pixels=pixels)
    check = fd.compare_figure("fig", committed, new)
    png = check.files[".png"]
    assert (check.status, check.passed) == (fd.PIXELS_CHANGED, False)
    assert (png.changed_pixels, png.total_pixels, png.max_channel_diff) == (1, 80, 55)
    assert png.diff_image.shape == (8, 10, 4) and tuple(png.diff_image[3, 4]) == (230, 0, 0, 255)
    assert tuple(png.diff_image[0, 0])[:3] != (230, 0, 0)


def test_images_of_different_sizes_count_the_extra_pixels_as_changed(pair):
    committed, new = pair
    write_figure(new, pixels=np.full((8, 12, 4), 255, np.uint8))
    png = fd.compare_png(committed / "fig.png", new / "fig.png")
    assert (png.status, png.changed_pixels, png.detail) == (fd.CHANGED, 16, "size 10x8 -> 12x8")


def test_the_rms_is_matplotlibs_root_mean_square_over_the_colour_channels(pair):
    committed, new = pair
    pixels = np.full((8, 10, 4), 255, np.uint8)
    pixels[0, :4, :3] = 195  # four pixels 60 darker in R, G and B: RMS = 60 sqrt(4 / 80)
    write_figure(new, pixels=pixels)
    png = fd.compare_png(committed / "fig.png", new / "fig.png")
    assert png.rms == pytest.approx(60 * math.sqrt(4 / 80), rel=1e-12)
    assert fd.compare_figure("fig", committed, new, fd.Tolerance(png_rms=14.0)).status == fd.WITHIN_TOLERANCE
    assert fd.compare_figure("fig", committed, new, fd.Tolerance(png_rms=13.0)).status == fd.PIXELS_CHANGED
    assert not list(new.glob("*failed-diff*"))  # matplotlib's own difference image stays out of the build


def test_a_png_of_another_size_is_beyond_any_rms_tolerance(pair):
    committed, new = pair
    write_figure(new, pixels=np.full((8, 12, 4), 255, np.uint8))
    check = fd.compare_figure("fig", committed, new, fd.Tolerance(png_rms=255.0))
    assert (check.status, check.passed) == (fd.PIXELS_CHANGED, False)


def test_a_png_that_draws_a_column_changed_within_tolerance_is_shown_not_compared(pair):
    committed, new = pair
    write_figure(new, table=TABLE.assign(u_s=TABLE["u_s"] * 1.5), pixels=np.zeros((8, 10, 4), np.uint8),
                 pdf=b"%PDF-1.4 other timings\n")
    timings = fd.Tolerance(columns={"u_s": fd.ColumnRule("shown", why="timings")}, png_shown_when_changed=("u_s",))
    check = fd.compare_figure("fig", committed, new, timings)
    assert (check.status, check.passed) == (fd.WITHIN_TOLERANCE, True)
    assert check.files[".png"].changed_pixels == 80 and "shown, not compared" in "; ".join(check.notes)
    write_figure(new, pixels=np.zeros((8, 10, 4), np.uint8))  # u_s as committed: the PNG is compared again
    assert fd.compare_figure("fig", committed, new, timings).status == fd.PIXELS_CHANGED


def test_a_changed_pdf_alone_is_shown_and_passes(pair):
    committed, new = pair
    (new / "fig.pdf").write_bytes(b"%PDF-1.4 other lines\n")
    check = fd.compare_figure("fig", committed, new)
    assert (check.status, check.files[".pdf"].status, check.files[".png"].status) == (fd.PDF_ONLY, fd.CHANGED, fd.IDENTICAL)
    assert check.passed and check.worst() == "pdf differs (shown, not compared)"


def test_a_changed_column_set_is_columns_changed_naming_them(pair):
    committed, new = pair
    write_figure(new, table=TABLE.rename(columns={"u_s": "u"}))
    check = fd.compare_figure("fig", committed, new)
    assert (check.status, check.passed) == (fd.COLUMNS_CHANGED, False)
    assert check.files[".csv"].detail == "added u; removed u_s"


def test_a_changed_row_count_is_rows_changed(pair):
    committed, new = pair
    write_figure(new, table=TABLE.iloc[:2])
    check = fd.compare_figure("fig", committed, new)
    assert (check.status, check.files[".csv"].detail) == (fd.ROWS_CHANGED, "3 rows -> 2")


def test_the_same_values_written_differently_is_format_changed(pair):
    committed, new = pair
    TABLE.to_csv(new / "fig.csv", index=False, float_format="%.3f")
    assert fd.compare_figure("fig", committed, new).status == fd.FORMAT_CHANGED


def test_a_figure_that_is_not_committed_is_missing(pair, tmp_path):
    committed, new = pair
    write_figure(new, name="new_figure")
    checks = {c.name: c for c in fd.compare_figures(committed, new)}
    assert (checks["new_figure"].status, checks["new_figure"].passed) == (fd.MISSING, False)
    assert checks["fig"].status == fd.IDENTICAL


def test_a_committed_file_missing_is_missing(pair):
    committed, new = pair
    (committed / "fig.pdf").unlink()
    check = fd.compare_figure("fig", committed, new)
    assert (check.status, check.files[".pdf"].detail) == (fd.MISSING, "no committed fig.pdf")


def test_a_figure_the_pipeline_no_longer_builds_is_not_built(pair):
    committed, new = pair
    write_figure(committed, name="old_figure")
    checks = fd.compare_figures(committed, new)
    assert [(c.name, c.status, c.passed) for c in checks] == [("old_figure", fd.NOT_BUILT, False),
                                                              ("fig", fd.IDENTICAL, True)]
    assert fd.compare_figure("nowhere", committed, new).status == fd.NOT_BUILT


@pytest.mark.parametrize("side", ["committed", "new"])
@pytest.mark.parametrize("content", [b"", b"not a png", b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR truncated"])
def test_a_corrupt_png_is_corrupt_not_a_traceback(pair, side, content):
    committed, new = pair
    ({"committed": committed, "new": new}[side] / "fig.png").write_bytes(content)
    check = fd.compare_figure("fig", committed, new)
    assert (check.status, check.passed) == (fd.CORRUPT, False)
    assert check.files[".png"].detail.startswith(f"{side} PNG unreadable")
    assert "corrupt" in fd.render_html([check]) and "corrupt" in fd.render_table([check])


def test_an_empty_csv_is_corrupt(pair):
    committed, new = pair
    (new / "fig.csv").write_text("")
    assert fd.compare_figure("fig", committed, new).status == fd.CORRUPT


def test_a_changed_text_figure_counts_its_lines(pair):
    committed, new = pair
    (committed / "claims.md").write_text("| claim | verdict |\n| a | supported |\n")
    (new / "claims.md").write_text("| claim | verdict |\n| a | contradicted |\n")
    check = fd.compare_figure("claims", committed, new)
    assert (check.status, check.files[".md"].detail) == (fd.TEXT_CHANGED, "2 line(s) added or removed")
    assert "+| a | contradicted |" in check.files[".md"].excerpt and "changed lines" in fd.render_html([check])


def test_failing_figures_come_first_and_the_html_report_has_one_row_each(pair):
    committed, new = pair
    for name in ("a_same", "z_moved"):
        write_figure(committed, name=name)
        write_figure(new, name=name, table=TABLE.assign(phi=TABLE["phi"] + (name == "z_moved")))
    checks = fd.compare_figures(committed, new)
    assert [c.name for c in checks] == ["z_moved", "a_same", "fig"]
    page = fd.render_html(checks, {"z_moved": {"baseline": "committed/z_moved.png", "new": "new/z_moved.png",
                                               "diff": "diff/z_moved.png"}})
    assert page.count("<tr id=") == 3 and "diff/z_moved.png" in page and "1 of 3 figures changed" in page
    assert "committed = new" not in page
    assert "committed = new" in fd.render_html(checks, {"a_same": {"same": "committed/a_same.png"}})


def test_tolerances_from_the_config_name_a_bad_key_or_value():
    why = "a reason"
    config = {"defaults": {"numbers": {"rtol": 1e-12, "why": why}, "png": {"rms": 0.5, "why": why}},
              "fig": {"columns": {"d": {"scale": 2.0, "why": why}}}}
    tolerances = fd.tolerances_from(config)
    assert tolerances.of("fig").rule("d") == fd.ColumnRule("number", 1e-12, 2e-12, why=why)
    assert tolerances.of("unnamed") == fd.Tolerance(rtol=1e-12, png_rms=0.5)  # a figure not named: the defaults
    bad = [({"fig": {"columns": {"d": {"rtl": 1e-9, "why": why}}}}, "unknown key 'rtl'"),
           ({"fig": {"numbers": {"rtol": -1, "why": why}}}, "rtol = -1"),
           ({"fig": {"columns": {"d": {"rtol": 1e-9}}}}, "needs its reason"),
           ({"fig": {"columns": {"d": {"kind": "fuzzy", "why": why}}}}, "kind = 'fuzzy'"),
           ({"fig": {"columns": {"s": {"kind": "status", "error": "e", "why": why}}}}, "no rule of kind error"),
           ({"fig": {"columns": {"e": {"kind": "error", "factor": 0.5, "why": why}}}}, "factor = 0.5"),
           ({"fig": {"png": {"rms": 1.0}}}, "needs its reason"),
           ({"fig": {"png": {"shown_when_changed": "status", "why": why}}}, "a list of column names"),
           ({"fig": {"columns": {"d": {"floor": 1e-8, "why": why}}}}, "floor belongs to the error column"),
           ({"fig": {"numbers": {"rtol": "1e-12", "why": why}}}, "is not a number"),
           ({"defaults": {"numbers": {"rtol": 1e-12, "why": why}}}, "needs png")]
    for mapping, message in bad:
        with pytest.raises(ValueError, match=message):
            fd.tolerances_from(mapping)


def test_the_committed_tolerances_name_only_figures_and_columns_that_exist():
    tolerances = fd.load(check_figures.ROOT / "config" / "figure_check.yaml")
    figures = check_figures.ROOT / "figures"
    assert tolerances.default.rtol == 1e-12 and tolerances.default.png_rms > 0
    for name, tolerance in tolerances.figures.items():
        header = list(pd.read_csv(figures / f"{name}.csv", nrows=0).columns)
        assert set(tolerance.columns) <= set(header), name
        assert set(tolerance.png_shown_when_changed) <= set(tolerance.columns), name


# ---- each kind of column rule (figure_check/tolerances.py) on a table of method errors ----------

WHY = "test"
ERRORS = pd.DataFrame({"method": ["solver", "solver", "closed-form", "solver"],
                       "status": ["ok", "inaccurate", "ok", "failed"],
                       "rel_error": [5e-9, 2e-8, 1e-15, np.nan],
                       "value": [1.0 + 5e-9, 2.0 * (1 + 2e-8), 3.0, np.nan]})
MAP = fd.Tolerance(rtol=1e-12, columns={
    "rel_error": fd.ColumnRule("error", factor=10.0, floor=fd.Floor(0.0, "method", (("solver", 1e-8),
                                                                                     ("closed-form", 1e-12))), why=WHY),
    "value": fd.ColumnRule("approximate", error="rel_error", why=WHY),
    "status": fd.ColumnRule("status", error="rel_error", why=WHY)})


def judged(changes, tolerance=MAP):
    """Each changed column of ERRORS with `changes` applied ({column: {row: value}})."""
    new = ERRORS.copy()
    for column, rows in changes.items():
        for row, value in rows.items():
            new.loc[row, column] = value
    return {name: fd.judge_column(name, ERRORS, new, tolerance) for name in ERRORS.columns
            if fd.judge_column(name, ERRORS, new, tolerance)}


def test_errors_within_the_factor_or_below_the_floor_agree_and_beyond_it_do_not():
    assert judged({"rel_error": {0: 1.2e-8, 1: 1.9e-7}})["rel_error"].within  # 2.4 and 9.5 times
    assert judged({"rel_error": {0: 1e-12}})["rel_error"].within  # both below the solver's floor 1e-8
    beyond = judged({"rel_error": {1: 2.1e-7, 2: 1e-11}})["rel_error"]  # 10.5 times; 10 times the floor 1e-12
    assert (beyond.beyond_rows, beyond.max_factor) == (1, pytest.approx(10.5))
    assert judged({"rel_error": {3: 1e-3}})["rel_error"].beyond_rows == 1  # a failure now has an error


def test_a_status_rounding_carried_across_its_threshold_is_within_and_a_real_change_is_not():
    flip = judged({"status": {0: "inaccurate", 1: "ok"}, "rel_error": {0: 2.0e-8, 1: 8.1e-9}})
    assert flip["status"].within and flip["status"].changed_rows == 2 and flip["rel_error"].within
    worse = judged({"status": {0: "inaccurate"}, "rel_error": {0: 1e-6}})  # 100 times the floor
    assert worse["status"].beyond_rows == 1 and worse["rel_error"].beyond_rows == 1
    recovered = judged({"status": {3: "ok"}, "rel_error": {3: 1e-9}})  # no error to weigh the failure by
    assert recovered["status"].beyond_rows == 1


def test_a_methods_value_is_good_to_its_own_error_and_a_closed_forms_to_its_floor():
    assert judged({"value": {0: 1.0 + 5e-8}})["value"].within  # 10 times the floor 1e-8 of its error 5e-9
    assert judged({"value": {0: 1.0 + 2e-7}})["value"].beyond_rows == 1
    assert judged({"value": {2: 3.0 * (1 + 5e-12)}})["value"].within  # 10 times the closed form's floor 1e-12
    assert judged({"value": {2: 3.0 * (1 + 5e-11)}})["value"].beyond_rows == 1
    assert judged({"value": {3: 1.0}})["value"].beyond_rows == 1  # a failure (NaN) now has a value


def test_a_floor_on_the_scale_passes_rounding_near_zero_that_a_relative_tolerance_fails():
    old = pd.DataFrame({"d": [3e-7, -1e-4, 0.5]})
    new = old + 2.2e-16  # rounding of a ratio near 1, minus 1
    strict = fd.judge_column("d", old, new, fd.Tolerance(rtol=1e-12))
    floored = fd.judge_column("d", old, new, fd.Tolerance(columns={"d": fd.ColumnRule("number", 1e-12, 1e-12)}))
    assert strict.beyond_rows == 2 and floored.within and floored.of_tolerance == pytest.approx(2.2e-4, rel=0.1)
    assert fd.judge_column("d", old, old + 1e-11, fd.Tolerance(columns={"d": fd.ColumnRule("number", 1e-12, 1e-12)})
                           ).beyond_rows == 3


def test_a_text_column_with_empty_cells_is_unchanged_when_read_twice_and_changed_when_a_cell_is(tmp_path):
    # a CSV's empty cell reads back as missing; the same file read twice has not changed
    path = tmp_path / "t.csv"
    path.write_text("point,fit\na,\nb,\"2, 4\"\n")
    old, new = pd.read_csv(path), pd.read_csv(path)
    assert fd.judge_column("fit", old, new, fd.Tolerance()) is None
    moved = new.copy()
    moved.loc[1, "fit"] = "2, 6"
    diff = fd.judge_column("fit", old, moved, fd.Tolerance())
    assert diff.changed_rows == 1 and not diff.within
    filled = new.copy()
    filled.loc[0, "fit"] = "4, 6"  # an empty cell given a value is a change too
    assert fd.judge_column("fit", old, filled, fd.Tolerance()).changed_rows == 1


def test_the_summary_has_one_row_per_figure_with_status_verdict_and_worst_difference(pair, tmp_path):
    committed, new = pair
    write_figure(committed, name="moved")
    write_figure(new, name="moved", table=TABLE.assign(phi=TABLE["phi"] * (1 + 1e-9)))
    checks = fd.compare_figures(committed, new, fd.Tolerances(fd.Tolerance(rtol=1e-12)))
    path = check_figures.write_summary(checks, tmp_path / "summary.csv")
    rows = list(csv.DictReader(path.open()))
    assert [list(r) for r in rows][0] == ["figure", "status", "beyond_tolerance", "worst"]
    assert [(r["figure"], r["status"], r["beyond_tolerance"]) for r in rows] == [
        ("fig", fd.IDENTICAL, "false"), ("moved", fd.NUMBERS_CHANGED, "true")]
    assert rows[0]["worst"] == "none" and rows[1]["worst"].startswith("phi: max abs 4e-09, max rel 1e-09")


def test_the_difference_image_is_written_as_a_png(pair, tmp_path):
    committed, new = pair
    write_figure(new, pixels=np.zeros((8, 10, 4), np.uint8))
    png = fd.compare_png(committed / "fig.png", new / "fig.png")
    fd.write_png(png.diff_image, tmp_path / "diff.png")
    assert np.asarray(Image.open(tmp_path / "diff.png"))[0, 0].tolist() == [230, 0, 0, 255]
    shutil.rmtree(new)
    assert fd.compare_png(committed / "fig.png", new / "fig.png").status == fd.NOT_BUILT


def test_the_scratch_copy_leaves_out_figures_and_outputs_but_keeps_uncommitted_changes(tmp_path):
    repo = tmp_path / "repo"
    for name in ("Snakefile", "config/config.yaml", "figures/fig.csv", "results/r.csv", "new_script.py"):
        (repo / name).parent.mkdir(parents=True, exist_ok=True)
        (repo / name).write_text(name)
    (repo / ".gitignore").write_text("results/\n")
    subprocess.run(["git", "init", "-q"], cwd=repo, check=True)
    subprocess.run(["git", "add", "Snakefile", "config", "figures", ".gitignore"], cwd=repo, check=True)
    assert check_figures.tree_files(repo) == [".gitignore", "Snakefile", "config/config.yaml", "new_script.py"]


def test_update_copies_changed_figures_and_removes_those_no_longer_built(pair):
    committed, new = pair
    write_figure(new, table=TABLE.assign(u_s=TABLE["u_s"] + 1))
    write_figure(committed, name="old_figure")
    check_figures.update(fd.compare_figures(committed, new), committed, new)
    assert [c.status for c in fd.compare_figures(committed, new)] == [fd.IDENTICAL]


def test_the_docs_tabulate_every_committed_rule():
    """docs/figure-checks.md's table of tolerances has one row per rule of config/figure_check.yaml,
    its rule column as the loader reads the file (so the page cannot go stale unnoticed)."""
    tolerances = fd.load(check_figures.ROOT / "config" / "figure_check.yaml")
    default = tolerances.default
    rules = [("every figure", "every numeric column", fd.ColumnRule("number", default.rtol, default.atol).summary()),
             ("every figure", "PNG", default.png_summary())]
    for name, tolerance in tolerances.figures.items():
        if (tolerance.rtol, tolerance.atol) != (default.rtol, default.atol):
            rules.append((name, "every numeric column", tolerance.rule("").summary()))
        rules += [(name, column, rule.summary()) for column, rule in tolerance.columns.items()]
        rules += [(f"{name}.md", column, rule.summary()) for column, rule in (tolerance.md_columns or {}).items()]
        if (tolerance.png_rms, tolerance.png_shown_when_changed) != (default.png_rms, default.png_shown_when_changed):
            rules.append((name, "PNG", tolerance.png_summary()))
    page = (check_figures.ROOT / "docs" / "figure-checks.md").read_text()
    table = page.split("| figure | column | rule | why |\n| --- | --- | --- | --- |\n", 1)[1].split("\n\n", 1)[0]
    tabulated = [tuple(cell.strip() for cell in line.strip("|").split("|")[:3]) for line in table.splitlines()]
    assert tabulated == rules


def test_a_bad_tolerance_file_exits_2_before_building_and_names_the_rule(tmp_path, capsys):
    bad = tmp_path / "figure_check.yaml"
    bad.write_text("fig2_tau:\n  columns:\n    tau: {rtol: 1.0e-9}\n")
    assert check_figures.main(["--tolerances", str(bad), "--out", str(tmp_path / "out")]) == 2
    assert "fig2_tau column tau: every tolerance needs its reason" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


# ---- the committed rules' worst cases: what another CPU does passes, a real change does not ----

COMMITTED = fd.load(check_figures.ROOT / "config" / "figure_check.yaml")


def _map(rows):
    """A stability map of (method, status, rel_error) rows, with the columns its rules read."""
    return pd.DataFrame([{"method": m, "field": "exact", "D": 2, "status": s, "rel_error": e,
                          "value": 1.0} for m, s, e in rows])


def test_a_status_flip_within_the_methods_measured_spread_of_the_threshold_is_noise():
    map_rules = COMMITTED.of("stability_map")
    old = _map([("shooting", "inaccurate", 1.1e-7), ("bvp", "ok", 9e-9)])
    new = _map([("shooting", "ok", 1.6e-9), ("bvp", "inaccurate", 3e-8)])  # as seen between two CPUs
    status = fd.judge_column("status", old, new, map_rules)
    assert status.changed_rows == 2 and status.within and status.noise.tolist() == [True, True]
    assert fd.judge_column("rel_error", old, new, map_rules).within  # 69 and 3.3 times: within the spreads


def test_a_status_flip_of_the_closed_form_or_far_from_the_threshold_is_reported():
    map_rules = COMMITTED.of("stability_map")
    # the closed form's error is rounding, far below 1e-8: a flip means the verdict's rule changed
    closed = fd.judge_column("status", _map([("closed-form", "ok", 4e-14)]),
                             _map([("closed-form", "inaccurate", 4e-14)]), map_rules)
    assert closed.beyond_rows == 1
    # bvp's errors on both builds more than its factor (26) from 1e-8: a change, though the
    # errors themselves moved by less than the factor
    far = fd.judge_column("status", _map([("bvp", "ok", 3e-10)]), _map([("bvp", "inaccurate", 3e-7)]), map_rules)
    assert far.beyond_rows == 1
    # shooting, whose spread is the largest (71 measured, factor 145): 1e-8 / 200 is outside it
    outside = fd.judge_column("status", _map([("shooting", "ok", 5e-11)]), _map([("shooting", "inaccurate", 2e-8)]),
                              map_rules)
    assert outside.beyond_rows == 1
    # a failure has no error to weigh: never noise
    failed = fd.judge_column("status", _map([("shooting", "failed", np.nan)]), _map([("shooting", "ok", 9e-9)]),
                             map_rules)
    assert failed.beyond_rows == 1


def test_each_methods_error_may_move_by_its_own_factor_and_no_further():
    map_rules = COMMITTED.of("stability_map")
    rel = map_rules.rule("rel_error")
    for method, factor in rel.factor.values:
        old = _map([(method, "inaccurate", 1e-5)])
        assert fd.judge_column("rel_error", old, old.assign(rel_error=1e-5 * factor * 0.99), map_rules).within, method
        assert fd.judge_column("rel_error", old, old.assign(rel_error=1e-5 * factor * 1.01), map_rules).beyond_rows == 1


def _markdown(rows, prose="Generated from the CSV."):
    return "\n".join(["# A table", "", prose, "", "| method | field | D | ok | inaccurate | failed | largest relative error |",
                      "|---|---|---|---|---|---|---|"] + [f"| {' | '.join(map(str, r))} |" for r in rows]) + "\n"


def test_a_count_moves_by_the_csvs_noise_flips_and_a_printed_error_by_its_factor(tmp_path):
    old_csv = _map([("shooting", "inaccurate", 1.1e-7), ("shooting", "ok", 1e-9), ("bvp", "ok", 1e-9)])
    new_csv = _map([("shooting", "ok", 1.6e-9), ("shooting", "ok", 1e-9), ("bvp", "ok", 1e-9)])
    tolerance = COMMITTED.of("stability_map")
    for side, table, md in (("old", old_csv, [("bvp", "exact", 2, 1, 0, 0, "1.0e-09"), ("shooting", "exact", 2, 1, 1, 0, "1.1e-07")]),
                            ("new", new_csv, [("bvp", "exact", 2, 1, 0, 0, "1.0e-09"), ("shooting", "exact", 2, 2, 0, 0, "1.6e-09")])):
        (tmp_path / side).mkdir()
        table.to_csv(tmp_path / side / "stability_map.csv", index=False)
        (tmp_path / side / "stability_map.md").write_text(_markdown(md))
    check = fd.compare_figure("stability_map", tmp_path / "old", tmp_path / "new", tolerance)
    assert check.passed and check.files[".md"].status == fd.WITHIN_TOLERANCE, check.summary()
    # the same counts moved with no flip in the CSV behind them: a change
    (tmp_path / "new" / "stability_map.csv").write_bytes((tmp_path / "old" / "stability_map.csv").read_bytes())
    check = fd.compare_figure("stability_map", tmp_path / "old", tmp_path / "new", tolerance)
    assert not check.passed and check.status == fd.TEXT_CHANGED
    # and the prose around the table must not change
    (tmp_path / "new" / "stability_map.md").write_text(_markdown([("bvp", "exact", 2, 1, 0, 0, "1.0e-09"),
                                                                  ("shooting", "exact", 2, 1, 1, 0, "1.1e-07")], "Other words."))
    assert fd.compare_figure("stability_map", tmp_path / "old", tmp_path / "new", tolerance).status == fd.TEXT_CHANGED


def test_a_worst_scene_that_ties_is_judged_by_its_error_not_its_name(tmp_path):
    tolerance = COMMITTED.of("speed_accuracy")
    row = "| tau | closed-form-naive | - | {e} | 0 | 36 | {at} |"
    head = ["Generated.", "", "| quantity | method | setting | worst relative error | failures | scenes | worst at |",
            "|---|---|---|---|---|---|---|"]
    for side, e, at in (("old", "1.6e-15", "D=3 phi=16"), ("new", "1.3e-15", "D=2 phi=16"), ("far", "1.3e-10", "D=2 phi=16")):
        (tmp_path / side).mkdir()
        (tmp_path / side / "speed_accuracy.md").write_text("\n".join(head + [row.format(e=e, at=at)]) + "\n")
    assert fd.compare_figure("speed_accuracy", tmp_path / "old", tmp_path / "new", tolerance).passed
    assert not fd.compare_figure("speed_accuracy", tmp_path / "old", tmp_path / "far", tolerance).passed


def test_the_figure_check_refuses_a_cpu_it_cannot_emulate_before_building(tmp_path, capsys):
    assert check_figures.main(["--cpu", "v5", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "CPU = 'v5'" in err[0] and not (tmp_path / "out").exists()


def test_a_dispatch_target_this_numpy_does_not_know_is_refused_by_name():
    from common.figure_check import cpu as cpu_emulation

    targets = cpu_emulation.numpy_targets()
    with pytest.raises(ValueError, match="'AVX512F' is not one of this numpy's dispatch targets"):
        cpu_emulation.check_names(["AVX512F"], targets["dispatch"])
    for names in cpu_emulation.PROFILES.values():  # the profiles' names are this numpy's (x86-64)
        if targets["dispatch"] and targets["dispatch"][0].startswith("X86"):
            cpu_emulation.check_names(names, targets["dispatch"])


def test_the_baseline_build_really_runs_without_numpys_dispatch_targets():
    from common.figure_check import cpu as cpu_emulation

    env, words = cpu_emulation.environment("baseline")
    after = cpu_emulation.numpy_targets(env=env)
    assert not any(after["features"].get(t) for t in after["dispatch"]) and "dispatch targets left on: none" in words
    assert env.get("OPENBLAS_CORETYPE") == __import__("os").environ.get("OPENBLAS_CORETYPE")  # left as the machine sets it


def test_a_table_in_a_subdirectory_of_figures_is_a_figure_compared_and_updated(pair):
    committed, new = pair
    for side, text in ((committed, "| a |\n|---|\n| 1 |\n"), (new, "| a |\n|---|\n| 2 |\n")):
        (side / "claims").mkdir(exist_ok=True)
        (side / "claims" / "points-1.md").write_text(text)
        (side / "claims" / ".snakemake_timestamp").write_text("")
    checks = {c.name: c for c in fd.compare_figures(committed, new)}
    assert "claims/.snakemake_timestamp" not in checks
    assert checks["claims/points-1"].status == fd.TEXT_CHANGED
    check_figures.update(list(checks.values()), committed, new)
    assert (committed / "claims" / "points-1.md").read_text() == (new / "claims" / "points-1.md").read_text()
