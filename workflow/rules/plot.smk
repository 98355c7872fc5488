# Plot stage: results/<figure>.csv -> figures/<figure>.png, .pdf and .csv (the plotted data,
# one row per point with the full scene). A plot job's params carry the figure's whole
# scene: the figure CSV records all ten keys, so editing any of them redraws it.


rule plot_fig1_profiles:
    input:
        data="results/fig1_profiles.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/fig1_profiles.png", caption="../report/fig1_profiles.rst", category="Paper figures"),
        pdf="figures/fig1_profiles.pdf",
        csv=report("figures/fig1_profiles.csv", caption="../report/data.rst", category="Plotted data"),
    params:
        scene=config["fig1_profiles"]["scene"],
    log:
        "logs/plot/fig1_profiles.log",
    conda:
        ENV
    script:
        "../scripts/plot_fig1_profiles.py"


rule plot_fig2_tau:
    input:
        data="results/fig2_tau.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/fig2_tau.png", caption="../report/fig2_tau.rst", category="Paper figures"),
        pdf="figures/fig2_tau.pdf",
        csv=report("figures/fig2_tau.csv", caption="../report/data.rst", category="Plotted data"),
    params:
        scene=config["fig2_tau"]["scene"],
    log:
        "logs/plot/fig2_tau.log",
    conda:
        ENV
    script:
        "../scripts/plot_fig2_tau.py"


rule plot_fig3_velocity:
    input:
        data="results/fig3_velocity.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/fig3_velocity.png", caption="../report/fig3_velocity.rst", category="Paper figures"),
        pdf="figures/fig3_velocity.pdf",
        csv=report("figures/fig3_velocity.csv", caption="../report/data.rst", category="Plotted data"),
    params:
        scene=config["fig3_velocity"]["scene"],
    log:
        "logs/plot/fig3_velocity.log",
    conda:
        ENV
    script:
        "../scripts/plot_fig3_velocity.py"


rule plot_fig4_height:
    input:
        data="results/fig4_height.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
        points="data/cooke1996_points.csv",  # Cooke et al.'s heights (Fig. 4 inset), overlaid when it has rows (data/README.md)
        points_schema="data/schemas/cooke1996_points.schema.json",
        overlay=EXPERIMENTAL_OVERLAY,
        loader=EXPERIMENTAL_DATA,
    output:
        png=report("figures/fig4_height.png", caption="../report/fig4_height.rst", category="Paper figures"),
        pdf="figures/fig4_height.pdf",
        csv=report("figures/fig4_height.csv", caption="../report/data.rst", category="Plotted data"),
    params:
        scene=config["fig4_height"]["scene"],
        n_points=lambda w, input: len(Path(input.points).read_text().strip().splitlines()) - 1,
    log:
        "logs/plot/fig4_height.log",
    conda:
        ENV
    script:
        "../scripts/plot_fig4_height.py"


rule plot_fig5_settling:
    input:
        data="results/fig5_settling.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
        points="data/duran1994_points.csv",  # Duran et al.'s points, overlaid when it has rows (data/README.md)
        points_schema="data/schemas/duran1994_points.schema.json",
        overlay=EXPERIMENTAL_OVERLAY,
        loader=EXPERIMENTAL_DATA,
    output:
        png=report("figures/fig5_settling.png", caption="../report/fig5_settling.rst", category="Paper figures"),
        pdf="figures/fig5_settling.pdf",
        csv=report("figures/fig5_settling.csv", caption="../report/data.rst", category="Plotted data"),
    params:
        scene=config["fig5_settling"]["scene"],
        n_points=lambda w, input: len(Path(input.points).read_text().strip().splitlines()) - 1,
        phi_c=config["fig5_settling"]["phi_c"],
    log:
        "logs/plot/fig5_settling.log",
    conda:
        ENV
    script:
        "../scripts/plot_fig5_settling.py"
