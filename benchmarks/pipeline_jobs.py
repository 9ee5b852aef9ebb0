"""Where a from-clean run of the default pipeline spends its CPU, job by job (not a test).

Runs `snakemake --cores 2 all` from clean in a temporary copy of this tree, with a
`sitecustomize` hook on PYTHONPATH that makes every Python process (Snakemake itself and each
job's script) append its own wall and CPU time to a log when it exits. Prints, per job script:
jobs, CPU in all and per job; then what a job costs before it computes anything (the
interpreter, numpy, the solver and Snakemake's script preamble, and matplotlib's import for a
figure job), measured the same way, times the number of jobs. The run is CPU-bound on the
machine's cores, so its wall time is about the CPU time over the cores plus the DAG build.

    .venv/bin/python benchmarks/pipeline_jobs.py
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ITEMS = ("Snakefile", "workflow", "config", "solver", "profiles", "reports", "matplotlibrc")
FIGURE_SCRIPTS = {"plot_study", "plot_variant", "sensitivity_figures", "placement_figures",
                  "aero_figures", "measurement_figures"}

# Appended at exit by every Python process started with PYTHONPATH=<hook folder>: process
# start (s since boot), wall and CPU (user + system, s) of the process itself, its argv[0].
HOOK = '''\
import atexit, os, sys


def _record():
    try:
        with open("/proc/self/stat") as f:
            start = int(f.read().rsplit(")", 1)[1].split()[19]) / os.sysconf("SC_CLK_TCK")
        with open("/proc/uptime") as f:
            now = float(f.read().split()[0])
        t = os.times()
        with open(os.environ["PIPELINE_JOBS_LOG"], "a") as out:
            out.write(f"{start:.3f}\\t{now - start:.3f}\\t{t.user + t.system:.3f}\\t"
                      f"{(sys.argv or [''])[0]}\\n")
    except Exception:
        pass


atexit.register(_record)
'''


def copy_tree(dest: Path) -> None:
    for item in ITEMS:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, dest / item, symlinks=False,
                            ignore=shutil.ignore_patterns("__pycache__", "report.html"))
        elif src.exists():
            shutil.copy2(src, dest / item)


def script_of(argv0: str) -> str:
    """The job script of a process (Snakemake names its copy tmpXXXX.<script>.py)."""
    m = re.search(r"\.(\w+)\.py$", Path(argv0).name)
    return m.group(1) if m else "snakemake (main process)"


def cpu_of(code: str, python: str, runs: int = 5) -> float:
    """The least CPU time (s) of `python -c code` over `runs` runs, OpenBLAS on one thread as
    in a job."""
    best = float("inf")
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    for _ in range(runs):
        before = os.times()
        subprocess.run([python, "-c", code], check=True, env=env, cwd=ROOT)
        after = os.times()
        best = min(best, (after.children_user - before.children_user)
                   + (after.children_system - before.children_system))
    return best


def main() -> None:
    python = str(ROOT / ".venv/bin/python")
    snakemake = str(ROOT / ".venv/bin/snakemake")
    with tempfile.TemporaryDirectory(prefix="pipeline-jobs.") as tmp:
        work, hook, log = Path(tmp) / "tree", Path(tmp) / "hook", Path(tmp) / "jobs.tsv"
        work.mkdir()
        hook.mkdir()
        copy_tree(work)
        (hook / "sitecustomize.py").write_text(HOOK)
        env = dict(os.environ, PYTHONPATH=str(hook), PIPELINE_JOBS_LOG=str(log))
        t0 = time.perf_counter()
        proc = subprocess.run([snakemake, "--cores", "2", "--quiet", "all"], cwd=work, env=env,
                              capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if proc.returncode != 0:
            sys.exit(proc.stdout[-3000:] + proc.stderr[-3000:])
        rows = [line.split("\t") for line in log.read_text().splitlines()]

    per = defaultdict(lambda: [0, 0.0])
    for _start, _wall, cpu, argv0 in rows:
        entry = per[script_of(argv0)]
        entry[0] += 1
        entry[1] += float(cpu)
    total = sum(cpu for _, cpu in per.values())
    jobs = sum(n for name, (n, _) in per.items() if name != "snakemake (main process)")
    figure_jobs = sum(n for name, (n, _) in per.items() if name in FIGURE_SCRIPTS)
    print(f"default pipeline from clean, {os.cpu_count()} cores: {wall:.2f} s wall, "
          f"{jobs} jobs, {total:.1f} CPU-s in the Python processes")
    print(f"{'script':28s} {'jobs':>5s} {'CPU-s':>7s} {'per job':>8s} {'share':>6s}")
    for name, (n, cpu) in sorted(per.items(), key=lambda kv: -kv[1][1]):
        print(f"{name:28s} {n:5d} {cpu:7.2f} {cpu / n:8.3f} {cpu / total:6.1%}")

    preamble = "import numpy, solver; from snakemake import script"
    start = cpu_of(preamble, python)
    mpl = cpu_of(preamble + "; import matplotlib.pyplot", python) - start
    print(f"start-up of a job before it computes (interpreter, numpy, solver, Snakemake's "
          f"preamble): {start:.3f} CPU-s, x {jobs} jobs = {start * jobs:.1f} CPU-s "
          f"({start * jobs / total:.0%})")
    print(f"matplotlib's import in a figure job: {mpl:.3f} CPU-s, x {figure_jobs} jobs = "
          f"{mpl * figure_jobs:.1f} CPU-s ({mpl * figure_jobs / total:.0%})")


if __name__ == "__main__":
    main()
