# Software of every rule under `snakemake --sdm conda`: the versions of requirements.lock
# (keep the two in step). Without --sdm conda the rules run in the active environment (.venv).
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - numpy=2.4.6
  - scipy=1.17.1
  - pandas=3.1.2
  - matplotlib-base=3.11.2
  - pyyaml=6.0.4
  - jsonschema=4.26.0
  - mpmath=1.4.1
  - pip
  - pip:
      # The library itself. conda runs pip next to the environment file and Snakemake
      # deploys it as .snakemake/conda/<hash>.yaml: from either place ../.. is the
      # directory the workflow runs in (the repository root).
      - -e ../..
