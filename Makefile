# `make` builds every figure; `make test` runs every test. Both create .venv on first use
# (pinned versions from requirements.lock, then this package in editable mode).
# `make check-figures` rebuilds every figure in figure-check/build/ and reports which moved
# beyond their tolerance (config/figure_check.yaml) against the committed figures/
# (figure-check/index.html and summary.csv); the script exits 1 when one did, and make then
# exits 2 (docs/figure-checks.md). `make check-figures CPU=v3` or `CPU=baseline` builds as a CPU
# without AVX-512, or with numpy's baseline only, would (report in figure-check/cpu-<name>/).
# `make update-figures` accepts them (copies them over figures/).

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
# Newer than the lock and pyproject.toml while .venv is up to date: nothing to reinstall.
STAMP := $(VENV)/.installed

.PHONY: all test lock dem dem-scene dem-cooling dem-drag dem-gravity check-figures update-figures
all: $(STAMP)
	$(BIN)/snakemake --cores all

# The DEM sweep (LAMMPS; its engine time: figures/dem_cost.md): reruns only the runs it lacks,
# publishes data/dem/.
dem: $(STAMP)
	$(BIN)/snakemake --cores all --keep-going dem

# The paper's scene in the DEM (LAMMPS; its engine time: figures/dem_scene_cost.md): stage by stage, each published into
# data/dem/scene/ when done; reruns only the runs it lacks (resumes where it stopped).
dem-scene: $(STAMP)
	for stage in 1 2 3; do \
	  $(BIN)/snakemake --cores all --keep-going results/dem_scene/published_stage$$stage || exit 1; done

# The homogeneous cooling state in the DEM (LAMMPS on one core; its engine time: figures/cooling.md): reruns only the runs
# data/dem/cooling/ lacks, one at a time, and publishes them there.
dem-cooling: $(STAMP)
	$(BIN)/snakemake --cores 1 --keep-going dem_cooling

# The drag on the intruder in the DEM (LAMMPS, about two core-hours on one core): stage by stage,
# each published into data/dem/drag/ when done; reruns only the runs it lacks (resumes).
dem-drag: $(STAMP)
	for stage in 1 2 3; do \
	  $(BIN)/snakemake --cores 1 --keep-going results/dem_drag/published_stage$$stage || exit 1; done

# The bed under gravity in the DEM (LAMMPS, hours on one core): stage by stage, each published
# into data/dem/gravity/ when done; reruns only the runs it lacks (resumes where it stopped).
GRAVITY_STAGES ?= 1 2 3 4 5 6 7
dem-gravity: $(STAMP)
	for stage in $(GRAVITY_STAGES); do \
	  $(BIN)/snakemake --cores 1 --keep-going results/dem_gravity/published_stage$$stage || exit 1; done

test: $(STAMP)
	$(BIN)/python -m pytest tests -q

CPU ?= native
check-figures: $(STAMP)
	$(BIN)/python workflow/scripts/check_figures.py --cpu $(CPU)

update-figures: $(STAMP)
	$(BIN)/python workflow/scripts/check_figures.py --update

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps -e .
	touch $@

# Rewrite the lock from the current .venv (after installing or upgrading something in it).
lock:
	{ sed -n '1,2p' requirements.lock; $(BIN)/python -m pip freeze --all --exclude-editable \
	  | grep -v -i -e '^pip==' -e '^brazilnut' -e '^#'; } > requirements.lock.new
	mv requirements.lock.new requirements.lock
