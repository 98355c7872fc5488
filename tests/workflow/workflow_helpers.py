"""Helpers of the workflow tests: the pipeline copied into a temporary directory and run
there with this interpreter's Snakemake, so the repository's results/ and figures/ are
never touched. (A module of its own: test modules import it; two conftest.py files in
tests/ would shadow each other under one module name.)"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# What a checkout needs to run the workflow (figures/ and results/ are what it makes).
WORKFLOW_FILES = ["Snakefile", "matplotlibrc", "workflow", "config", "profiles", "data"]
PAPER = ["fig1_profiles", "fig2_tau", "fig3_velocity", "fig4_height", "fig5_settling"]


def copy_workflow(dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    for name in WORKFLOW_FILES:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, dest / name, ignore=shutil.ignore_patterns("__pycache__"))
        elif source.exists():
            shutil.copy2(source, dest / name)
    return dest


def snakemake(tree: Path, *args, check=True, env=None):
    """Run Snakemake in tree (in the environment env, default this process's); returns the
    CompletedProcess (stdout and stderr as text)."""
    env = dict(os.environ if env is None else env)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env.pop("SNAKEMAKE_PROFILE", None)
    done = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=tree, env=env,
                          capture_output=True, text=True, timeout=600)
    if check and done.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{done.stdout}\n{done.stderr}")
    return done


def planned_jobs(done) -> dict:
    """{rule: count} from the 'Job stats' table of a dry run ({} when nothing is to be done)."""
    text = done.stdout + done.stderr
    if "Job stats:" not in text:
        return {}
    table = text.split("Job stats:", 1)[1].split("total", 1)[0]
    return {rule: int(count) for rule, count in re.findall(r"^(\w+)\s+(\d+)\s*$", table, re.M)}


def set_block(tree: Path, name: str, change) -> None:
    """Rewrite the copy's top-level config block `name` by change(block) in place (a --configfile
    would merge into it, not replace it); the other blocks and their comments stay as they are."""
    import yaml

    path = tree / "config" / "config.yaml"
    text = path.read_text()
    start = text.index(f"\n{name}:") + 1
    after = re.search(r"^[A-Za-z_]\w*:", text[start + len(name) + 1:], re.M)
    end = start + len(name) + 1 + after.start() if after else len(text)
    block = yaml.safe_load(text)[name]
    change(block)
    path.write_text(text[:start] + yaml.safe_dump({name: block}, sort_keys=False) + "\n" + text[end:])
