# brazilnut: every figure of Trujillo & Herrmann, Physica A 330 (2003) 519, from
# config/config.yaml. `snakemake --cores all` builds them all, `... paper` the paper's five.
# Stages: workflow/rules/evaluate.smk (results/*.csv), plot.smk (figures/*), and the optional
# methods.smk and evidence.smk. Adding a figure: docs/workflow.md, *Adding a figure*.

from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"


check_config(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/evaluate.smk"
include: "workflow/rules/plot.smk"


report: "workflow/report/workflow.rst"


PAPER = ["fig1_profiles", "fig2_tau", "fig3_velocity", "fig4_height", "fig5_settling"]
OTHER = []  # figures beyond the paper's: `all` builds them, `paper` does not
EXTRA = []  # other files `all` builds

# Optional stages, each switched on by its block in the config (the scenes are there,
# the stage's own settings in its rules file) and adding its figures to `all`.
# Methods (docs/methods.md): speed/accuracy chart and stability map.
if "methods" in config:

    include: "workflow/rules/methods.smk"

    OTHER += ["speed_accuracy", "stability_map"]
    EXTRA += ["figures/speed_accuracy.md", "figures/stability_map.md"]

    if "ladder_stability" in config["methods"]:  # the model ladder's solvers (docs/library.md)

        include: "workflow/rules/ladder_stability.smk"

        OTHER += ["model_ladder_stability"]
        EXTRA += ["figures/model_ladder_stability.md"]

# Evidence (docs/evidence.md): what the replication says about the claims.
if "evidence" in config:

    include: "workflow/rules/evidence.smk"

    OTHER += ["observation_threshold", "sensitivity", "model_error", "weight"]
    EXTRA += ["figures/claims.md", "figures/findings.md"]

# The DEM stage, enabled by its block `dem:` in the config. `snakemake dem` runs LAMMPS and
# publishes into data/dem/; `all` only draws the committed data there.
if "dem" in config:

    include: "workflow/rules/dem_common.smk"
    include: "workflow/rules/dem.smk"
    include: "workflow/rules/dem_plot.smk"

    OTHER += ["dem_rise", "dem_fields", "dem_cost"]
    EXTRA += [f"figures/dem_{table}.md" for table in ("summary", "convergence", "cost", "scan")]

# The paper's own scene in the DEM, enabled by its block `dem_scene:`. `snakemake dem_scene`
# runs LAMMPS and publishes into data/dem/scene/; `all` only draws the committed data there.
if "dem_scene" in config:

    include: "workflow/rules/dem_scene_common.smk"
    include: "workflow/rules/dem_scene.smk"
    include: "workflow/rules/model_ladder.smk"

    OTHER += ["dem_scene"]
    EXTRA += ["figures/dem_scene_points.md", "figures/dem_scene_cost.md"]
    # the ladder of models against the scene (docs/model-ladder.md); its CSVs come from evaluate_*
    EXTRA += ["figures/model_ladder.png", "figures/model_ladder.pdf", "figures/model_ladder.csv",
              "figures/model_ladder_balance.csv", "figures/model_ladder_points.md"]

# The homogeneous cooling state in the DEM, enabled by its block `dem_cooling:`. `snakemake
# dem_cooling` runs LAMMPS and publishes into data/dem/cooling/; `all` only tabulates it.
if "dem_cooling" in config:

    include: "workflow/rules/dem_cooling_common.smk"
    include: "workflow/rules/dem_cooling.smk"

    EXTRA += ["figures/cooling.csv", "figures/cooling.md"]

# The drag on the intruder in the DEM, enabled by its block `dem_drag:` (boxes of the scene: it needs
# the block dem_scene: too). `make dem-drag` runs LAMMPS and publishes into data/dem/drag/; `all`
# only draws the committed data there.
if "dem_drag" in config:
    if "dem_scene" not in config:
        print("Config error: dem_drag needs the block dem_scene: as well (its boxes are the scene's).", file=sys.stderr)
        sys.exit(1)

    include: "workflow/rules/dem_drag_common.smk"
    include: "workflow/rules/dem_drag.smk"

    OTHER += ["dem_drag"]
    EXTRA += ["figures/dem_drag_points.md", "figures/dem_drag_cost.md"]
# The bed under gravity in the DEM, enabled by its block `dem_gravity:`. `snakemake dem_gravity`
# runs LAMMPS and publishes into data/dem/gravity/; `all` only tabulates what is committed there.
if "dem_gravity" in config:

    include: "workflow/rules/dem_gravity_common.smk"
    include: "workflow/rules/dem_gravity.smk"

    if Path("data/dem/gravity/runs.csv").exists():
        EXTRA += [f"figures/dem_gravity_{table}.md" for table in ("cost", "measured", "measured_sstar", "releases",
                                                                   "friction", "convergence")]
        EXTRA += ["figures/dem_gravity_measured.csv", "figures/dem_gravity_measured_sstar.csv",
                  "figures/dem_gravity_convergence.csv"]
        # the models of the intruder under gravity against it (docs/dem-gravity.md, "What the run shows")
        include: "workflow/rules/gravity_models.smk"

        EXTRA += ["figures/dem_gravity.png", "figures/dem_gravity.pdf", "figures/dem_gravity.csv",
                  "figures/dem_gravity_sstar.csv", "figures/dem_gravity_points.md", "figures/dem_gravity_sstar.md",
                  "figures/dem_gravity_friction.csv"]

# The model against the DEM: needs the DEM's committed data and the claims table.
if "dem_validation" in config:
    if "dem" not in config or "evidence" not in config:
        print("Config error: dem_validation needs the blocks dem: and evidence: as well.", file=sys.stderr)
        sys.exit(1)

    include: "workflow/rules/dem_validation.smk"

    OTHER += ["dem_validation"]


localrules:
    paper,
    all,


rule paper:
    input:
        expand("figures/{figure}.{ext}", figure=PAPER, ext=["png", "pdf", "csv"]),


rule all:
    default_target: True
    input:
        rules.paper.input,
        expand("figures/{figure}.{ext}", figure=OTHER, ext=["png", "pdf", "csv"]),
        EXTRA,
