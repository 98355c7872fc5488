"""Pipeline speed against its floor (docs/workflow.md, *Benchmark*): prints ratios, asserts nothing.

    .venv/bin/python benchmarks/pipeline_startup.py [--repeats 3]

Measured side by side, interleaved, in one run, medians of --repeats:
  startup  Snakemake's own start-up: an up-to-date one-rule workflow, `snakemake --cores 2`
  python   one Python start that imports numpy, scipy, pandas and matplotlib and saves an
           empty figure (what every job of the pipeline at least costs)
  cold     `snakemake --cores 2 --forceall paper` on a copy of this workflow
  warm     `snakemake --cores 2 paper` on the same copy, up to date
  dummy    (for reference) a workflow of as many jobs, each that one Python start, run
           through Snakemake's `script:` as the pipeline's are: the floor plus Snakemake's
           own cost per job
floor = startup + (jobs / 2) * python, the jobs spread over two cores. Targets:
cold / floor <= 1.5 and warm / startup <= 1.2.
"""

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WORKFLOW_FILES = ["Snakefile", "matplotlibrc", "workflow", "config", "profiles", "data"]
BIN = Path(sys.executable).parent
ENV = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
ONE_JOB = ("import numpy, scipy, pandas, matplotlib; matplotlib.use('agg'); "
           "import matplotlib.pyplot as plt; plt.figure().savefig({!r})")


def seconds(command, cwd):
    start = time.perf_counter()
    subprocess.run(command, cwd=cwd, env=ENV, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    repeats = parser.parse_args().repeats
    snakemake = [sys.executable, "-m", "snakemake", "--cores", "2"]
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        trivial = scratch / "trivial"
        trivial.mkdir()
        (trivial / "Snakefile").write_text('rule one:\n    output: "done.txt"\n    shell: "touch {output}"\n')
        subprocess.run(snakemake, cwd=trivial, env=ENV, check=True, capture_output=True)
        dummy = scratch / "dummy"
        dummy.mkdir()
        (dummy / "floor.py").write_text(ONE_JOB.format("x").replace("'x'", "snakemake.output[0]"))
        tree = scratch / "tree"
        tree.mkdir()
        for name in WORKFLOW_FILES:
            source = ROOT / name
            if source.is_dir():
                shutil.copytree(source, tree / name)
            elif source.exists():
                shutil.copy2(source, tree / name)
        dry = subprocess.run([*snakemake, "-n", "--forceall", "paper"], cwd=tree, env=ENV,
                             check=True, capture_output=True, text=True)
        jobs = int((dry.stdout + dry.stderr).split("\ntotal", 1)[1].split()[0]) - 1  # the `paper` target runs nothing

        (dummy / "Snakefile").write_text(
            f'rule all:\n    input: expand("out/{{i}}.png", i=range({jobs}))\n'
            'rule one:\n    output: "out/{i}.png"\n    script: "floor.py"\n')

        times = {"startup": [], "python": [], "cold": [], "warm": [], "dummy": []}
        for _ in range(repeats):
            times["startup"].append(seconds(snakemake, trivial))
            times["python"].append(seconds([sys.executable, "-c", ONE_JOB.format(str(scratch / "empty.png"))], scratch))
            times["cold"].append(seconds([*snakemake, "--forceall", "paper"], tree))
            times["warm"].append(seconds([*snakemake, "paper"], tree))
            times["dummy"].append(seconds([*snakemake, "--forceall"], dummy))

    t = {name: statistics.median(values) for name, values in times.items()}
    floor = t["startup"] + jobs / 2 * t["python"]
    print(f"Snakemake start-up          {t['startup']:7.2f} s")
    print(f"one Python job (imports)    {t['python']:7.2f} s")
    print(f"jobs of `paper`             {jobs:7d}")
    print(f"floor = start-up + jobs/2 * job {floor:7.2f} s")
    print(f"cold --forceall paper       {t['cold']:7.2f} s   ratio to floor     {t['cold'] / floor:5.2f}  (target <= 1.5)")
    print(f"dummy: {jobs} floor jobs    {t['dummy']:7.2f} s   ratio to floor     {t['dummy'] / floor:5.2f}  (Snakemake's per-job cost)")
    print(f"up-to-date paper            {t['warm']:7.2f} s   ratio to start-up  {t['warm'] / t['startup']:5.2f}  (target <= 1.2)")


if __name__ == "__main__":
    main()
