"""The claims table, figures/claims.md: its verdict words (verdicts.py), its rows and the table
"At a glance" (glance.py), and one module per section, in CLAIMS_SECTIONS' order
(workflow/rules/evidence.smk): paper.py, consistency.py, sensitivity.py, weight.py, dem.py,
dem_scene.py, model_ladder.py, dem_drag.py, dem_gravity.py."""
