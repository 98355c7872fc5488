# Methods stage: the closed form against the naive transcription and the numerical
# solvers of brazilnut.numerics, as a speed/accuracy chart and a stability map
# (docs/methods.md). Included by the Snakefile when the config has its block `methods:`.
#
#   mpmath reference (cached; never calls the library), rules reference_X:
#       results/reference/speed_accuracy_tau.csv, speed_accuracy_z.csv   (chart scenes)
#       results/reference/stability_map_D{D}.csv                        (map scenes)
#   measurement (calls the library), rules measure_X:
#       results/speed_accuracy.csv                                      (timings: not byte-stable)
#       results/stability_map_D{D}.csv
#   figures, rules plot_X: figures/speed_accuracy.{png,pdf,csv}, figures/stability_map.{png,pdf,csv}
#   their numbers, rules tabulate_X: figures/speed_accuracy.md, figures/stability_map.md (docs/methods.md)
#
# The scenes (and the map's grid) are in config/config.yaml under `methods:`, checked by
# the schema like every scene; the methods' own settings (what is swept, repeats, caps)
# live here. Every value reaches its job as params, so editing one reruns exactly the
# jobs that read it. Budget: both figures in < 3 minutes on two cores.

METHODS_CONFIG = config["methods"]

SPEED = {
    # the fixed set of scenes the chart's worst relative error is taken over (config)
    "scene": METHODS_CONFIG["speed_accuracy"]["scene"],
    "field": METHODS_CONFIG["speed_accuracy"]["field"],
    # z(t) at t = tau_r * 10^k: short times (where z cancels) to long (z ~ u_s t)
    "log10_t_over_tau_r": [-4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0],
    "tau": {  # method -> keyword -> values swept (closed forms take none)
        "closed-form": {},
        "closed-form-naive": {},
        "bvp": {"tol": [1e-3, 1e-5, 1e-8]},
        "shooting": {"rtol": [1e-4, 1e-7, 1e-10]},
        "finite-difference": {"n": [100, 1000, 10000]},
    },
    "z": {
        "closed-form": {},
        "closed-form-naive": {},
        "integrators": ["RK45", "DOP853", "LSODA", "Radau"],
        "rtol": [1e-4, 1e-7, 1e-10],
    },
    "repeats": {"vectorised": 15, "iterative": 3, "ivp": 5},  # median of repeats
    "batch": 10000,  # scenes per vectorised call of the closed forms (the scene set, tiled)
}

STABILITY = {
    # the map's scene and its logarithmic (1 - e, phi) grid (config), for each D of the scene
    "scene": METHODS_CONFIG["stability_map"]["scene"],
    "field": METHODS_CONFIG["stability_map"]["field"],
    "one_minus_e": METHODS_CONFIG["stability_map"]["grid"]["one_minus_e"],
    "phi": METHODS_CONFIG["stability_map"]["grid"]["phi"],
    "ok_rtol": 1e-8,  # `ok` means a relative error <= ok_rtol against the reference
    "methods": {  # the tightest setting of each iterative method; work capped, never hangs
        "closed-form": {},
        "closed-form-naive": {},
        "bvp": {"tol": 1e-8, "max_nodes": 5000},
        "shooting": {"rtol": 1e-12, "maxiter": 20},
        "finite-difference": {"n": 4000, "maxiter": 30},
    },
}

METHODS_DIMS = [int(D) for D in (STABILITY["scene"]["D"] if isinstance(STABILITY["scene"]["D"], list)
                                  else [STABILITY["scene"]["D"]])]


rule reference_speed_accuracy:
    """tau and z of the chart's scenes at 50 digits (mpmath): cached, re-plotting never recomputes it."""
    input:
        tables=TABLES,
        model=REFERENCE_MODEL,
    output:
        tau="results/reference/speed_accuracy_tau.csv",
        z="results/reference/speed_accuracy_z.csv",
    params:
        scene=SPEED["scene"],
        field=SPEED["field"],
        log10_t=SPEED["log10_t_over_tau_r"],
    log:
        "logs/reference/speed_accuracy.log",
    conda:
        ENV
    script:
        "../scripts/reference_speed_accuracy.py"


rule reference_stability_map:
    """Delta T on the stability map's grid for one D at 50 digits (mpmath): cached."""
    input:
        tables=TABLES,
        model=REFERENCE_MODEL,
    output:
        "results/reference/stability_map_D{D}.csv",
    wildcard_constraints:
        D="2|3",
    params:
        scene=lambda w: dict(STABILITY["scene"], D=int(w.D)),
        field=STABILITY["field"],
        one_minus_e=STABILITY["one_minus_e"],
        phi=STABILITY["phi"],
    log:
        "logs/reference/stability_map_D{D}.log",
    conda:
        ENV
    script:
        "../scripts/reference_stability_map.py"


rule measure_speed_accuracy:
    """Seconds per scene and worst relative error of every method and setting (timings vary)."""
    input:
        LIBRARY,
        tables=TABLES,
        tau="results/reference/speed_accuracy_tau.csv",
        z="results/reference/speed_accuracy_z.csv",
    output:
        "results/speed_accuracy.csv",
    params:
        tau=SPEED["tau"],
        z=SPEED["z"],
        repeats=SPEED["repeats"],
        batch=SPEED["batch"],
    threads: 1024  # capped at --cores: the job runs alone while it times (workflow.cores breaks --report)
    log:
        "logs/measure/speed_accuracy.log",
    conda:
        ENV
    script:
        "../scripts/measure_speed_accuracy.py"


rule measure_stability_map:
    """Every method at every point of one D's grid: status ok / inaccurate / failed."""
    input:
        LIBRARY,
        tables=TABLES,
        status=METHOD_STATUS,
        reference="results/reference/stability_map_D{D}.csv",
    output:
        "results/stability_map_D{D}.csv",
    wildcard_constraints:
        D="2|3",
    params:
        methods=STABILITY["methods"],
        ok_rtol=STABILITY["ok_rtol"],
    log:
        "logs/measure/stability_map_D{D}.log",
    conda:
        ENV
    script:
        "../scripts/measure_stability_map.py"


rule plot_speed_accuracy:
    input:
        data="results/speed_accuracy.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/speed_accuracy.png", caption="../report/speed_accuracy.rst", category="Methods"),
        pdf="figures/speed_accuracy.pdf",
        csv=report("figures/speed_accuracy.csv", caption="../report/speed_accuracy.rst", category="Methods"),
    log:
        "logs/plot/speed_accuracy.log",
    conda:
        ENV
    script:
        "../scripts/plot_speed_accuracy.py"


rule plot_stability_map:
    input:
        data=expand("results/stability_map_D{D}.csv", D=METHODS_DIMS),
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/stability_map.png", caption="../report/stability_map.rst", category="Methods"),
        pdf="figures/stability_map.pdf",
        csv=report("figures/stability_map.csv", caption="../report/stability_map.rst", category="Methods"),
    params:
        ok_rtol=STABILITY["ok_rtol"],
        methods=STABILITY["methods"],
    log:
        "logs/plot/stability_map.log",
    conda:
        ENV
    script:
        "../scripts/plot_stability_map.py"


rule tabulate_speed_accuracy:
    """Every method and setting of the chart: worst relative error (the timings stay in the chart)."""
    input:
        chart="figures/speed_accuracy.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/speed_accuracy.md",
    log:
        "logs/tabulate/speed_accuracy.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_speed_accuracy.py"


rule tabulate_stability_map:
    """Points of the map where each method, field and D is ok, inaccurate or failed."""
    input:
        map="figures/stability_map.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/stability_map.md",
    params:
        ok_rtol=STABILITY["ok_rtol"],
    log:
        "logs/tabulate/stability_map.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_stability_map.py"
