"""The figure check (`make check-figures`, workflow/scripts/common/figure_diff.py) on small
synthetic figures: each kind of change gets its named status and its numbers, and bad input
(a missing or corrupt file, a changed header) is a status, never a traceback."""

import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest
from PIL import Image

import check_figures
from common import figure_diff as fd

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


def test_ignored_columns_are_not_compared(pair):
    committed, new = pair
    write_figure(new, table=TABLE.assign(u_s=TABLE["u_s"] * 2))
    check = fd.compare_figure("fig", committed, new, fd.Tolerance(ignore_columns=("u_s",)))
    assert (check.status, check.passed) == (fd.IDENTICAL, True)
    assert "not compared: u_s" in check.files[".csv"].detail


def test_a_changed_pixel_with_identical_numbers_is_pixels_only_with_a_difference_image(pair):
    committed, new = pair
    pixels = np.full((8, 10, 4), 255, np.uint8)
    pixels[3, 4] = (255, 200, 255, 255)
    write_figure(new, pixels=pixels)
    check = fd.compare_figure("fig", committed, new)
    png = check.files[".png"]
    assert (check.status, check.passed) == (fd.PIXELS_ONLY, False)
    assert (png.changed_pixels, png.total_pixels, png.max_channel_diff) == (1, 80, 55)
    assert png.diff_image.shape == (8, 10, 4) and tuple(png.diff_image[3, 4]) == (230, 0, 0, 255)
    assert tuple(png.diff_image[0, 0])[:3] != (230, 0, 0)


def test_images_of_different_sizes_count_the_extra_pixels_as_changed(pair):
    committed, new = pair
    write_figure(new, pixels=np.full((8, 12, 4), 255, np.uint8))
    png = fd.compare_png(committed / "fig.png", new / "fig.png")
    assert (png.status, png.changed_pixels, png.detail) == (fd.CHANGED, 16, "size 10x8 -> 12x8")


def test_ignored_images_are_shown_but_do_not_fail_a_figure_of_timings(pair):
    committed, new = pair
    pixels = np.zeros((8, 10, 4), np.uint8)
    write_figure(new, pixels=pixels, pdf=b"%PDF-1.4 other timings\n")
    check = fd.compare_figure("fig", committed, new, fd.Tolerance(ignore_images=True))
    assert (check.status, check.passed) == (fd.IDENTICAL, True)
    assert check.files[".png"].changed_pixels == 80 and check.notes


def test_a_changed_pdf_alone_is_reported_apart_from_the_png(pair):
    committed, new = pair
    (new / "fig.pdf").write_bytes(b"%PDF-1.4 other lines\n")
    check = fd.compare_figure("fig", committed, new)
    assert (check.status, check.files[".pdf"].status, check.files[".png"].status) == (fd.PDF_ONLY, fd.CHANGED, fd.IDENTICAL)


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
    assert fd.tolerances_from({"speed_accuracy": {"ignore_columns": ["seconds"], "ignore_images": True}}) == {
        "speed_accuracy": fd.Tolerance(ignore_columns=("seconds",), ignore_images=True)}
    with pytest.raises(ValueError, match="unknown key 'rtl'"):
        fd.tolerances_from({"fig": {"rtl": 1e-9}})
    with pytest.raises(ValueError, match="rtol = -1"):
        fd.tolerances_from({"fig": {"rtol": -1}})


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
