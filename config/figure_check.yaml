# Tolerances of `make check-figures` and of the tests that check the committed figures
# (workflow/scripts/common/figure_check/tolerances.py reads this; docs/figure-checks.md explains it).
# They separate machine noise (rounding that differs between CPUs and their numpy, scipy and
# OpenBLAS code paths) from a change: every rule carries its reason, `why:`.
#
# `defaults:` applies to every figure; a figure not named below gets exactly the defaults.
# A figure's block (all keys optional; a new figure needs one only where a column is not
# a closed form's value):
#   <figure>:
#     numbers: {rtol: ..., atol: ..., why: ...}   # every numeric column without a rule of its own
#     columns:
#       <column>: {kind: ..., ..., why: ...}      # kinds below
#     png: {rms: ..., shown_when_changed: [<column>, ...], why: ...}
# Column kinds (default: number):
#   number       |new - old| <= atol + rtol |old|; `scale: s` sets atol = rtol s (values that
#                cross zero, or differences of numbers of size s); rtol defaults to `numbers`
#   error        a relative error: errors below `floor` count as the floor, then new and old
#                agree within `factor`; floor: a number, or {by: <column>, values: {...}}
#   approximate  a method's value, good to `factor` times its own error (column `error`)
#   status       a verdict: a change counts only where its `error` column moved beyond its factor;
#                with `threshold`, unless both errors lie within that factor of the threshold
#   shown        reported with its size, not compared
# `floor` and `factor` of an error column: a number, or {by: <column>, values: {<value>: ...}}.
# A figure's Markdown tables (figures/<figure>.md) are compared byte for byte unless its block
# has `md: {columns: {<table header>: rule}, why: ...}`: then the prose must be identical and each
# table column is judged like a CSV's; kind `count` (of: <status column>) lets a count of rows
# move by the CSV's noise flips of that status among the rows the table row stands for.
# The spreads between CPUs quoted below are measured by workflow/scripts/measure_cpu_spread.py
# over three builds: the committed figures/ (an AVX-512 machine: numpy's own AVX-512 exp, log,
# sin), an AMD EPYC without AVX-512 (numpy's AVX2 path, the C library's scalar functions), and the
# same machine with `make check-figures CPU=baseline` (no dispatch target: SSE4.2 only).
# Text columns without a rule must not change. PDFs are always shown, never compared.

defaults:
  numbers:
    rtol: 1.0e-12
    atol: 0.0
    why: >
      the closed forms' values: rounding moves them by a few ulps between CPUs (up to 2e-15
      relative seen between an AMD EPYC without AVX-512 and the machine that built
      figures/), and the closed form's own error against 50-digit mpmath stays below 1e-13
      (figures/stability_map.csv, closed-form rows); a physical change moves them far more
      (one part in a million of g moves u by 1e-6). 1e-12 is 500 times the rounding seen
      and a millionth of that change.
  png:
    rms: 0.5
    why: >
      matplotlib.testing.compare.compare_images' RMS (0-255 scale). model_error re-plotted
      from values moved by 4 to 4096 ulps (up to 1e-12) changed 25-59 contour pixels with
      an RMS of 0.12-0.23 (the pixels of figs. 1-5, sensitivity and observation_threshold did not move); one glyph of an axis
      label changed gives 1.0, one character of a title 4.6, fig5_settling's e from 0.85
      to 0.8 gives 24.

model_error:
  columns:
    rel_diff:
      scale: 1.0
      why: >
        tau_linearised / tau_exact - 1: a ratio near 1 minus 1, so rounding of the ratio
        (1e-16) is absolute and relative to a value as small as 3e-7 it is 3e-10 (seen
        between two CPUs); the floor is 1e-12 on the ratio's scale 1.
    u_s_rel_diff:
      scale: 1.0
      why: >
        u_s_linearised / u_s_exact - 1, a difference of nearly equal numbers that crosses
        zero: the same floor on the ratio's scale 1.

observation_threshold:
  columns:
    phi_apparent:
      why: >
        a root found by brentq to xtol = 1e-13 phi and rtol = 4 eps (brazilnut.threshold):
        two machines' roots lie within 2e-13 of each other, inside the default 1e-12.
    phi:
      why: the scene's phi here is the apparent threshold (phi_apparent), a brentq root.

dem_validation:
  columns:
    phi_app_model:
      why: the model's apparent threshold at each run's scene, a brentq root as in observation_threshold.

speed_accuracy:
  columns:
    seconds:
      kind: shown
      why: measured timings move with every run and every machine.
    pareto:
      kind: shown
      why: the Pareto front is drawn from the timings.
    worst_at:
      kind: shown
      why: >
        names the scene where a method's error is largest; where errors are rounding (the
        closed forms' ~1e-15) or nearly tie, which scene wins depends on rounding. Its error
        (rel_error) is compared instead: a tie is judged by its value, not its name.
    rel_error:
      kind: error
      factor: 10
      floor: 1.0e-12
      why: >
        the worst error of each method at its setting against 50-digit mpmath: a solver's
        error at its tolerance, or rounding (closed forms) amplified by cancellation (the
        naive forms). Between the three builds (AVX-512, AVX2, baseline) the worst errors
        above the floor moved by at most a factor 1.003 (Radau); errors below 1e-12 are the
        closed forms' precision and agree. A factor 10 is 3000 times that spread and still
        sees a solver's tolerance changed by a decade.
  png:
    shown_when_changed: [seconds]
    why: its x axis is the measured timings, so its pixels move with every run; shown, never compared.
  md:
    columns:
      worst relative error:
        kind: error
        factor: 10
        floor: 1.0e-12
        why: the CSV's rel_error, printed to two digits; the same rule.
      worst at:
        kind: shown
        why: the CSV's worst_at; ties within the printed digits name another scene on another CPU.
    why: >
      the table of figures/speed_accuracy.csv's errors: the prose and every other column
      (methods, settings, failures, scene counts) must not change.

stability_map:
  columns:
    rel_error:
      kind: error
      # twice each method's largest spread measured between the three builds (above the floor)
      factor:
        by: method
        values:
          closed-form: 2              # measured 1.0: the closed form's error is rounding, far below 1e-8
          closed-form-naive: 55       # measured 27.1
          shooting: 145               # measured 71.4
          bvp: 26                     # measured 12.8
          finite-difference: 66       # measured 33.0
      floor:
        by: method
        values:
          closed-form: 1.0e-12        # rounding only
          closed-form-naive: 1.0e-12  # rounding, amplified by cancellation above the floor
          shooting: 1.0e-12           # its rtol
          bvp: 1.0e-8                 # its tol
          finite-difference: 1.0e-8   # rounding ~ n^2 eps = 2e-9 at n = 4000
      why: >
        each method's relative error against 50-digit mpmath at its setting
        (workflow/rules/methods.smk). An ill-conditioned method's error is rounding amplified,
        and rounding is what differs between CPUs: between the AVX-512 build and the others
        shooting's errors moved by up to 71 times (1.1e-7 became 1.6e-9), finite differences'
        by 33, the naive closed form's by 27, bvp's by 13 (the AVX2 and baseline builds agreed
        exactly). Below the method's own accuracy (the floor) errors are equal. The factor is
        twice the spread measured, per method: a setting that moves a method's errors by more
        is a change (the closed form, whose error is rounding far below the threshold, keeps
        a factor 2).
    value:
      kind: approximate
      error: rel_error
      atol: 2.2250738585072014e-308
      why: >
        Delta T by a numerical method is good only to its own error: it may move by the
        method's factor times that error (or its floor), relative; below float64's normal
        range (2.2e-308) a value has no relative precision, and the map's verdict treats all
        such values alike.
    status:
      kind: status
      error: rel_error
      threshold: 1.0e-8
      why: >
        ok / inaccurate / failed from the error against the 1e-8 threshold: rounding carries
        errors near it across (8 cells flipped between the AVX-512 and AVX2 builds, one with
        its error moved 71 times, 1.1e-7 to 1.6e-9). A flip is noise only where both errors lie
        within the method's factor (twice its measured spread) of 1e-8; a flip of the closed
        form, or of a point whose error on either build lies further from the threshold, or of
        a failure (no error), is a change.
  png:
    shown_when_changed: [status]
    why: each cell's colour and each panel's counts are the statuses, judged row by row above.
  md:
    columns:
      ok:
        kind: count
        of: status
        why: the points of a (method, field, D) that are ok move by the CSV's status flips judged noise there.
      inaccurate:
        kind: count
        of: status
        why: as ok.
      failed:
        kind: count
        of: status
        why: as ok (a flip from or to failed is never noise, so this count only moves with a change).
      largest relative error:
        kind: error
        factor:
          by: method
          values: {closed-form: 2, closed-form-naive: 55, shooting: 145, bvp: 26, finite-difference: 66}
        floor:
          by: method
          values: {closed-form: 1.0e-12, closed-form-naive: 1.0e-12, shooting: 1.0e-12, bvp: 1.0e-8, finite-difference: 1.0e-8}
        why: the largest of the CSV's rel_error over the (method, field, D), printed to two digits; the same rule.
    why: >
      the counts and largest errors of figures/stability_map.csv: the prose and the rows'
      methods, fields and dimensions must not change.

weight:
  columns:
    u_s:
      scale: 1.0
      why: >
        with the weight, u_s = (alpha Delta T - (1 - nu)) g tau_r: a difference of terms of
        size (1 - nu) g tau_r (at most about 0.2 cm/s at these scenes), which crosses zero at
        phi_w; next to phi_w its rounding is absolute on that scale, not relative to u_s.
    z:
      scale: 10.0
      why: >
        z(t) = u_s tau_r (t/tau_r - 1 + exp(-t/tau_r)) carries u_s's difference of terms; the
        largest |z| of the figure is below 10 cm, the scale of its absolute rounding.
    phi_w:
      why: >
        a root found by brentq to xtol = 1e-13 phi and rtol = 4 eps (brazilnut.threshold):
        two machines' roots lie within 2e-13 of each other, inside the default 1e-12.

dem_scene:
  columns:
    lambda_F_fit:
      rtol: 1.0e-9
      why: >
        the least-squares decay rate of the model's T2(r) fitted to a measured profile, as the
        root of chi^2's analytic derivative by brentq to 1e-14 relative
        (common/confront/scene.py, fit_lambda). Rounding moves it by at most 1e-11 relative (profiles
        moved by 4e-16 relative, the nearly flat e = 1 profiles the worst; 4e-14 elsewhere); 1e-9
        is a hundred times that and ten million times below the fit's standard error over seeds
        (about 1e-2 relative). scipy's least_squares, used before, stopped within its xtol of
        1e-8 and moved by 5.6e-6 between two CPUs.
    lambda_F_fit_err:
      rtol: 1.0e-9
      why: the standard error over seeds of the fits above (a spread of about 1e-2 relative), good to 1e-11 / 1e-2.

dem_drag:
  columns:
    linearity_sigma:
      scale: 1.0
      why: >
        (zeta at the largest force - zeta at the smallest) / their combined SE, a difference of two
        drags that agree where the drag is linear: rounding of the drags (1e-16 relative) is absolute
        on it, 1e-16 zeta / SE ~ 1e-15; 1e-12 absolute (scale 1, in SE) is a thousand times that.
    check_sigma:
      scale: 1.0
      why: >
        the r0 = 6 r_I point measured minus the r0 -> inf fit's prediction, in their combined SE: a
        difference of nearly equal numbers (the reason as for linearity_sigma).

cooling:
  numbers:
    rtol: 1.0e-8
    why: >
      Haff's fit of committed T(t) series: a likelihood maximised by scipy.optimize.minimize_scalar
      (bounded, xatol 1e-3 in log10 of the noise ratio) whose path depends on rounding; inputs moved
      by one ulp move zeta and its error by up to 3e-11 relative (seen over all 78 runs, three
      draws each), so 1e-8 is 300 times that and 1e5 times below the seeds' own error (>= 1e-3).
  columns:
    zeta_stiff_minus_this:
      scale: 1000.0
      why: >
        a difference of two rates of up to ~1400/s, whose rounding (3e-11 of each) is absolute:
        atol = 1e-8 x 1000/s.
    share_of_stiff:
      scale: 1.0
      why: that difference over the stiffer rate, a number near 0 whose rounding is absolute.

model_ladder:
  numbers:
    rtol: 1.0e-7
    why: >
      the ladder's levels density, surface and inelastic are solved by Chebyshev collocation
      whose degree is raised until the field is resolved to 1e-8 relative (brazilnut.ladder);
      where a CPU's rounding lands that test on the other side, the degree and the values move
      by up to 1e-8. 1e-7 is ten times that, and ten thousand times below the DEM's errors it is
      judged against (about 1e-3 relative). Profiles moved by 4e-16 relative moved no value by
      more than 1.1e-15 here.
  columns:
    chi2_T1:
      rtol: 1.0e-5
      why: >
        chi^2/dof of a model profile against the DEM's, whose bins have errors of 1 % to 0.1 % of
        T: a model moved by 1e-8 relative moves each residual by up to 1e-8 T / err, 1e-5 of a
        residual of one SE; rounding alone moved it by 3e-13 relative.
    chi2_T2:
      rtol: 1.0e-5
      why: as chi2_T1, for the case-2 profile (6.7e-14 seen from rounding alone).
    deficit_model:
      scale: 1.0
      why: 1 - <nu1>/<nu2> (or C <T1 - T2>/T0), a difference of numbers near 1 that crosses zero
    lambda_F_fit_model:
      scale: 1.0
      why: >
        the least-squares decay rate of the model's own T2(r) (common/confront/scene.py fit_decay,
        a root to 1e-14): it follows the model's values (1e-7 here); a flat profile (e = 1) gives 0,
        so the floor is on the scale of 1/cm.
    cost_ms:
      kind: shown
      why: measured timings move with every run and every machine.
  png:
    shown_when_changed: [cost_ms]
    why: its panels (g, h) draw each level's cost, which moves with every run; shown, never compared.

model_ladder_balance:
  numbers:
    rtol: 1.0e-8
    why: >
      the kinetic coefficients in closed form at the DEM's measured profiles, with errors and
      interior summaries propagated through the bins' covariance (linear algebra, whose
      kernels differ between CPUs): profiles moved by 4e-16 relative moved the chi^2 by up to
      2.5e-10 and the errors by 1.3e-10 relative; 1e-8 is forty times that and far below the
      measurements' own errors (percent).

dem_gravity:
  numbers:
    rtol: 1.0e-8
    why: >
      the models at the DEM's measured gas (common/confront/gravity_scene.py): the hydrostatic models'
      z_rel integrates exp over the gas's bins, the vibrated drive's T_I/T is a brentq root to
      1e-14, and the enskog force differentiates chi_IF by a central difference of step 1e-6 nu,
      which turns rounding of 1e-16 into 1e-10 relative; 1e-8 is a hundred times that and a million
      times below the DEM's errors the numbers are judged against (1e-2 relative and more). The
      DEM's own columns are copied from figures/dem_gravity_measured.csv bit for bit.
  columns:
    z_rel_d_archimedes:
      scale: 100.0
      why: >
        <z_I> - <z_F> of the model in grain diameters, a difference of two heights of ~10-50 d that
        can cross zero: its rounding is absolute on the heights' scale (100 d, the ceiling's), so the
        floor is 1e-8 x 100 = 1e-6 d, a hundred thousand times below the DEM's smallest SE (0.14 d).
    z_rel_d_nonequipartition:
      scale: 100.0
      why: as z_rel_d_archimedes.
    z_rel_d_enskog:
      scale: 100.0
      why: as z_rel_d_archimedes.
    excess:
      scale: 1.0
      why: >
        the measured share of the weight the gas carries less Archimedes' share (each ~1), a
        difference that crosses zero: absolute on the scale 1.
    excess_enskog:
      scale: 1.0
      why: as excess, less the enskog model's share.
    thermal_corrected:
      scale: 1.0
      why: >
        (a + nu)/s - nu/s, the corrected C's thermal term as a difference of two force ratios of
        order 1: absolute on the scale 1.
    u_s_weight:
      scale: 1.0
      why: >
        a model's mean velocity over the release window [cm/s], a net force over a friction that
        can cross zero between the window's heights: absolute on the velocities' scale (1 cm/s).
    u_s_archimedes:
      scale: 1.0
      why: as u_s_weight.
    u_s_nonequipartition:
      scale: 1.0
      why: as u_s_weight.
    u_s_enskog:
      scale: 1.0
      why: as u_s_weight.

dem_gravity_sstar:
  numbers:
    rtol: 1.0e-8
    why: >
      each model's s* in the DEM's measured gas: the root in s of its z_rel by brentq to 1e-10
      relative (common/confront/gravity_scene.py, S_STAR_XTOL), whose iterations a CPU's rounding can
      end one step apart (up to the xtol), with the enskog force's 1e-10 relative rounding
      (dem_gravity); 1e-8 is a hundred times both and far below the DEM's s* errors (~10 %). The
      DEM's s* and its error are figures/dem_gravity_measured_sstar.csv's, copied.
