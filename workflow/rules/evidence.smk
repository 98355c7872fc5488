# Evidence stage: what the replication can say about the paper's claims (docs/evidence.md).
# Included by the Snakefile when the config has its block `evidence:`.
#
#   config evidence.<figure> -> rule evaluate_<figure> -> results/<figure>.csv
#                            -> rule plot_<figure> -> figures/<figure>.png|pdf|csv
#       observation_threshold  apparent threshold phi vs observation time (Sec. V's argument)
#       sensitivity            u_s vs phi, r0_ratio and N varied one at a time
#       model_error            linearised vs exact field over (phi, e), D = 2 and 3
#       weight                 u_s vs phi with the intruder's weight omitted and included, phi_w, z(t)
#   figures/*.csv + data/ + library -> rule tabulate_claims -> figures/claims.md (the claims table)
#
# Experimental data and their format: data/README.md (loaded and checked by
# workflow/scripts/common/experiment/data.py). The quotes are checked verbatim against the
# paper's LaTeX by tests/evidence/test_data_loader.py, not here: the claims table must not
# depend on where the repository sits.

EVIDENCE = config["evidence"]
# The experimental data (data/README.md): fixed files of the repository, not parameters.
EVIDENCE_FILES = {
    "duran": "data/duran1994_points.csv",  # Fig. 5 points (Ref. [5]); ships with no rows
    "cooke": "data/cooke1996_points.csv",  # Fig. 4 inset points (Ref. [6]); ships with no rows
    "duran_facts": "data/duran1994_facts.yaml",  # what the paper's text states, quoted
    "cooke_facts": "data/cooke1996_facts.yaml",
    "claims_quotes": "data/paper_claims.yaml",  # the paper's words of each claims-table row
}
# The claims table's sections, in their order (workflow/scripts/tabulate_claims.py imports each
# and calls its section(); a section whose table is not in the run returns nothing).
CLAIMS_SECTIONS = [
    "workflow/scripts/common/claims/paper.py",
    "workflow/scripts/common/claims/consistency.py",
    "workflow/scripts/common/claims/sensitivity.py",
    "workflow/scripts/common/claims/weight.py",
    "workflow/scripts/common/claims/dem.py",
    "workflow/scripts/common/claims/dem_scene.py",
    "workflow/scripts/common/claims/model_ladder.py",
    "workflow/scripts/common/claims/dem_drag.py",
    "workflow/scripts/common/claims/dem_gravity.py",
]
# the section "The intruder under gravity in the DEM": with the block dem_gravity: and its committed runs
GRAVITY_CLAIMS = "dem_gravity" in config and Path("data/dem/gravity/runs.csv").exists()
if EVIDENCE["weight"]["height"]["scene"] not in EVIDENCE["weight"]["scenes"]:
    print(f"Config error: evidence.weight.height.scene = {EVIDENCE['weight']['height']['scene']!r} is not one of "
          f"evidence.weight.scenes ({', '.join(EVIDENCE['weight']['scenes'])}).", file=sys.stderr)
    sys.exit(1)
EVIDENCE_SCHEMAS = [
    "data/schemas/facts.schema.json",
    "data/schemas/duran1994_points.schema.json",
    "data/schemas/cooke1996_points.schema.json",
]


rule evaluate_observation_threshold:
    """Apparent threshold phi: the smallest phi >= 1 with z(t_obs) >= detection height."""
    input:
        LIBRARY,
        tables=TABLES,
    output:
        "results/observation_threshold.csv",
    params:
        block=EVIDENCE["observation_threshold"],
    log:
        "logs/evaluate/observation_threshold.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_observation_threshold.py"


rule evaluate_sensitivity:
    """u_s against phi with r0_ratio, then N, varied one at a time at the Fig. 5 scene."""
    input:
        LIBRARY,
        tables=TABLES,
    output:
        "results/sensitivity.csv",
    params:
        block=EVIDENCE["sensitivity"],
    log:
        "logs/evaluate/sensitivity.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_sensitivity.py"


rule evaluate_model_error:
    """tau and u_s of the linearised against the exact field over (phi, e)."""
    input:
        LIBRARY,
        tables=TABLES,
    output:
        "results/model_error.csv",
    params:
        block=EVIDENCE["model_error"],
    log:
        "logs/evaluate/model_error.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_model_error.py"


rule evaluate_weight:
    """u_s against phi with the intruder's weight omitted and included, phi_w, and z(t) with it."""
    input:
        LIBRARY,
        tables=TABLES,
    output:
        "results/weight.csv",
    params:
        block=EVIDENCE["weight"],
    log:
        "logs/evaluate/weight.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_weight.py"


rule plot_observation_threshold:
    input:
        data="results/observation_threshold.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/observation_threshold.png", caption="../report/observation_threshold.rst", category="Evidence"),
        pdf="figures/observation_threshold.pdf",
        csv=report("figures/observation_threshold.csv", caption="../report/evidence_data.rst", category="Plotted data"),
    params:
        scene=EVIDENCE["observation_threshold"]["scene"],
        phi_c=EVIDENCE["observation_threshold"]["phi_c"],
        duran_observation_s=EVIDENCE["observation_threshold"]["duran_observation_s"],
        detection=EVIDENCE["observation_threshold"]["detection"],
    log:
        "logs/plot/observation_threshold.log",
    conda:
        ENV
    script:
        "../scripts/plot_observation_threshold.py"


rule plot_sensitivity:
    input:
        data="results/sensitivity.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/sensitivity.png", caption="../report/sensitivity.rst", category="Evidence"),
        pdf="figures/sensitivity.pdf",
        csv=report("figures/sensitivity.csv", caption="../report/evidence_data.rst", category="Plotted data"),
    params:
        scene=EVIDENCE["sensitivity"]["scene"],
        vary=EVIDENCE["sensitivity"]["vary"],
    log:
        "logs/plot/sensitivity.log",
    conda:
        ENV
    script:
        "../scripts/plot_sensitivity.py"


rule plot_model_error:
    input:
        data="results/model_error.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/model_error.png", caption="../report/model_error.rst", category="Evidence"),
        pdf="figures/model_error.pdf",
        csv=report("figures/model_error.csv", caption="../report/evidence_data.rst", category="Plotted data"),
    params:
        scene=EVIDENCE["model_error"]["scene"],
        contours=EVIDENCE["model_error"]["contours"],
    log:
        "logs/plot/model_error.log",
    conda:
        ENV
    script:
        "../scripts/plot_model_error.py"


rule plot_weight:
    input:
        data="results/weight.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/weight.png", caption="../report/weight.rst", category="Evidence"),
        pdf="figures/weight.pdf",
        csv=report("figures/weight.csv", caption="../report/evidence_data.rst", category="Plotted data"),
    params:
        scenes=EVIDENCE["weight"]["scenes"],
        height=EVIDENCE["weight"]["height"],
        phi_c=EVIDENCE["observation_threshold"]["phi_c"],
    log:
        "logs/plot/weight.log",
    conda:
        ENV
    script:
        "../scripts/plot_weight.py"


rule tabulate_claims:
    """figures/claims.md from the run's figure CSVs, the data files and the library."""
    input:
        LIBRARY,
        EVIDENCE_SCHEMAS,
        tables=TABLES,
        loader=EXPERIMENTAL_DATA,
        markdown=MARKDOWN,
        verdicts="workflow/scripts/common/claims/verdicts.py",  # the verdict words
        glance="workflow/scripts/common/claims/glance.py",  # the rows, the glance table, the per-point tables
        sections=CLAIMS_SECTIONS,
        fig2_tau="figures/fig2_tau.csv",
        fig4_height="figures/fig4_height.csv",
        fig5_settling="figures/fig5_settling.csv",
        observation_threshold="figures/observation_threshold.csv",
        sensitivity="figures/sensitivity.csv",
        model_error="figures/model_error.csv",
        **EVIDENCE_FILES,
        dem_validation_module="workflow/scripts/common/confront/vibrated.py",
        model_ladder_module="workflow/scripts/common/confront/ladder.py",  # the ladder's statistics, which its section reads
        weight="figures/weight.csv",  # the section "With the intruder's weight"
        # the section "Against the DEM", when the config has the block dem_validation:
        **({"dem_validation": "figures/dem_validation.csv"} if "dem_validation" in config else {}),
        # the section "The paper's scene in the DEM", when the config has the block dem_scene:
        **({"dem_scene": "figures/dem_scene.csv"} if "dem_scene" in config else {}),
        # the section "Which model the scene needs", with the block dem_scene: as well
        **({"model_ladder": "figures/model_ladder.csv", "model_ladder_balance": "figures/model_ladder_balance.csv"}
           if "dem_scene" in config else {}),
        # its row on the dissipation: the homogeneous cooling runs, when the config has the block dem_cooling:
        **({"cooling": "figures/cooling.csv"} if "dem_cooling" in config else {}),
        # the section "The drag in the DEM" and its row of the weight's, when the config has the block dem_drag:
        **({"dem_drag": "figures/dem_drag.csv"} if "dem_drag" in config else {}),
        # the section "The intruder under gravity in the DEM" (common/confront/gravity.py's tables, on
        # gravity_scene.py's models)
        **({"dem_gravity": "figures/dem_gravity.csv", "dem_gravity_sstar": "figures/dem_gravity_sstar.csv",
            "gravity_module": ["workflow/scripts/common/confront/gravity_scene.py",
                               "workflow/scripts/common/confront/gravity.py"]} if GRAVITY_CLAIMS else {}),
    output:
        claims=report("figures/claims.md", caption="../report/claims.rst", category="Evidence"),
        # the per-point tables the rows link, and the glance table for the report's front page
        points=directory("figures/claims"),
    params:
        block={
            **EVIDENCE["claims"],
            "threshold": {
                "phi_c": EVIDENCE["observation_threshold"]["phi_c"],
                "observation_s": EVIDENCE["observation_threshold"]["duran_observation_s"],
            },
            "dem_validation": config.get("dem_validation"),
            "dem_scene_se": config["dem_scene"]["analysis"]["se_criterion"] if "dem_scene" in config else None,
            "dem_drag_se": config["dem_drag"]["analysis"]["se_criterion"] if "dem_drag" in config else None,
            "dem_gravity_se": config["dem_gravity"]["analysis"]["se_criterion"] if GRAVITY_CLAIMS else None,
        },
    log:
        "logs/tabulate/claims.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_claims.py"


rule tabulate_findings:
    """figures/findings.md: the README's "What this replication finds", from the claims' glance."""
    input:
        claims="figures/claims",
        findings="workflow/scripts/common/claims/findings.py",
        tables=TABLES,
    output:
        "figures/findings.md",
    log:
        "logs/tabulate/findings.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_findings.py"
