"""Recovery: a local run killed mid-way, rerun as the README says, gives byte-identical results.
(The same on Slurm, a job killed with scancel: tests/test_slurm.py.)"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import TINY, make_workdir, snakemake, tables

pytestmark = pytest.mark.slow


def test_interrupted_run_recovers_to_identical_results(tiny_run, tmp_path):
    """Kill the whole run mid-way, follow the README's recovery, compare with a clean run."""
    wd = make_workdir(tmp_path / "wd")
    cmd = [sys.executable, "-m", "snakemake", "results/manifest.json",
           "results/tables/validation.csv", "--cores", "2", "--replace-workflow-config",
           "--configfile", TINY]
    proc = subprocess.Popen(cmd, cwd=wd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    maps = wd / "results/maps"
    deadline = time.time() + 120
    while time.time() < deadline and len(list(maps.glob("*.csv"))) < 3:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the run and every job it started
    proc.wait()
    assert not (wd / "results/tables/validation.csv").exists(), "run finished before the kill"

    # README, "After an interrupted run": run again; if the directory is locked, unlock once.
    again = snakemake(wd)
    if again.returncode != 0 and "locked" in again.stdout + again.stderr:
        unlock = snakemake(wd, "--unlock")
        assert unlock.returncode == 0, unlock.stderr
        again = snakemake(wd)
    assert again.returncode == 0, again.stdout + again.stderr
    # Two runs from clean (one of them interrupted) give byte-identical tables and manifest.
    assert tables(wd) == tables(tiny_run)
    for name in ("results/manifest.json", "results/lines/grand_king.json",
                 "results/maps/gtr-ev.csv"):
        assert (wd / name).read_bytes() == (tiny_run / name).read_bytes(), name
