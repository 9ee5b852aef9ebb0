"""Shared fixtures: a copy of the workflow in a temporary directory, run on a tiny config."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
TINY = "config/test/tiny.yaml"
# The pipeline's own outputs (the report is tested by the report's tests).
TARGETS = ["results/manifest.json", "results/tables/validation.csv"]
COPY = ["Snakefile", "workflow", "config", "solver", "profiles", "reports", "matplotlibrc"]
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", "report.html", ".snakemake", "results")


def make_workdir(dst: Path) -> Path:
    """Copy what a run needs (sources and config, no results) into `dst`."""
    dst.mkdir(parents=True, exist_ok=True)
    for name in COPY:
        src = REPO / name
        if src.is_dir():
            shutil.copytree(src, dst / name, ignore=IGNORE, symlinks=False)
        elif src.exists():
            shutil.copy2(src, dst / name)
    return dst


def snakemake(workdir: Path, *args: str, config: str | None = TINY, targets=TARGETS,
              timeout: float = 600, **kwargs) -> subprocess.CompletedProcess:
    """Run Snakemake in `workdir` (its profiles/default applies) and capture the output."""
    cmd = [sys.executable, "-m", "snakemake", *targets, "--cores", "2", *args]
    if config:
        cmd += ["--replace-workflow-config", "--configfile", config]
    return subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                          **kwargs)


def tables(workdir: Path) -> dict[str, bytes]:
    """results/tables/*.csv by name, as bytes."""
    return {p.name: p.read_bytes() for p in sorted((workdir / "results/tables").glob("*.csv"))}


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory) -> Path:
    """One complete run of the tiny config, shared by the tests that only read it."""
    workdir = make_workdir(tmp_path_factory.mktemp("tiny"))
    proc = snakemake(workdir)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return workdir


@pytest.fixture
def tiny_copy(tiny_run, tmp_path) -> Path:
    """A private copy of the completed tiny run (results and Snakemake metadata kept)."""
    dst = tmp_path / "run"
    shutil.copytree(tiny_run, dst, symlinks=False)
    return dst
