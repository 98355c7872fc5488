# Tolerances of `make check-figures` (workflow/scripts/check_figures.py), one block per
# figure; a figure not listed must be identical to the committed one. Keys:
#   atol, rtol:      a CSV value passes when |new - committed| <= atol + rtol * |committed|
#   ignore_columns:  CSV columns not compared
#   ignore_images:   true: the PNG and PDF are compared and shown but never fail the figure

speed_accuracy:
  # measured timings (workflow/scripts/speed_accuracy_measure.py) and the Pareto front
  # drawn from them move with every run; the errors, failures and scenes must not
  ignore_columns: [seconds, pareto]
  ignore_images: true

weight:
  # u_s, z and phi_w (closed forms and a brentq root with fixed tolerances) rebuild to the
  # same bits from the same inputs: identical, like every figure not listed
  atol: 0.0
  rtol: 0.0
