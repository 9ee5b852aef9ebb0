"""Scale-out and recovery: the cluster executor, an interrupted run, byte-identical reruns."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import TINY, make_workdir, snakemake, tables

pytestmark = pytest.mark.slow


def one_vehicle_config(wd: Path) -> str:
    """The tiny config cut to the comparison of one vehicle (with and without rider)."""
    vehicles = wd / "config/test/one"
    vehicles.mkdir()
    (vehicles / "gtr.yaml").write_text((wd / "config/vehicles/gtr.yaml").read_text())
    text = (wd / TINY).read_text().replace("vehicles_dir: config/test/vehicles",
                                           "vehicles_dir: config/test/one")
    for study in ("perturbation", "powertrain", "posture", "camber", "options"):
        text = text.replace(f"{study}:\n  enabled: true", f"{study}:\n  enabled: false")
    path = wd / "config/test/one.yaml"
    path.write_text(text.replace("base: grand_king", "base: gtr"))
    return "config/test/one.yaml"


def test_cluster_generic_executor_with_a_local_submit_command(tmp_path):
    wd = make_workdir(tmp_path / "wd")
    config = one_vehicle_config(wd)
    # A "scheduler" that starts the job script in the background and prints its process id.
    submit = "bash -c 'nohup bash \"$0\" > /dev/null 2>&1 & echo $!'"
    proc = snakemake(wd, "--executor", "cluster-generic", "--cluster-generic-submit-cmd",
                     submit, "--jobs", "4", "--latency-wait", "10",
                     "--seconds-between-status-checks", "1", config=config,
                     targets=["results/tables/comparison.csv", "results/manifest.json"])
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rows = (wd / "results/tables/comparison.csv").read_text().splitlines()
    assert [r.split(",")[0] for r in rows[1:]] == ["gtr", "gtr-empty"]
    # The same results as a local run: the jobs were self-contained.
    local = make_workdir(tmp_path / "local")
    one_vehicle_config(local)
    proc = snakemake(local, config=config,
                     targets=["results/tables/comparison.csv", "results/manifest.json"])
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for name in ("results/tables/comparison.csv", "results/maps/gtr.csv",
                 "results/lines/gtr-empty.json", "results/manifest.json"):
        assert (wd / name).read_bytes() == (local / name).read_bytes(), name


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
