"""Shared fixtures: a copy of the workflow in a temporary directory, run on a tiny config.
Also the CI rule: where CI=true, a browser or Slurm test that would skip for want of Chromium or
Slurm fails instead (.ci/run installs both), so CI never passes without running them."""

from __future__ import annotations

import contextlib
import fcntl
import importlib.util
import io
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# The workflow's code, by the names it has in a run: `workflow.lib` (the planners) from the root,
# `lib` (the jobs' package, workflow/scripts/lib/) and `_helpers` as a job imports them from its
# script's folder.
for _path in (REPO, REPO / "workflow" / "scripts"):
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))
TINY = "config/test/tiny.yaml"
# The pipeline's own outputs (the report is tested by the report's tests): together they need
# every variant's map (validation.csv reads only the vehicles the thesis names).
TARGETS = ["results/manifest.json", "results/tables/comparison.csv",
           "results/tables/validation.csv"]
COPY = ["Snakefile", "workflow", "config", "solver", "profiles", "reports", "matplotlibrc"]
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", "report.html", ".snakemake", "results")
IN_CI = os.environ.get("CI", "").lower() in ("true", "1", "yes")
SBIN_PATH = os.pathsep.join([os.environ.get("PATH", ""), "/usr/sbin", "/sbin"])
SLURM_TOOLS = ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "srun", "squeue", "sinfo",
               "scontrol", "scancel")


def missing_slurm_tools() -> list[str]:
    """The commands of Debian's slurm-wlm and munge that are not installed."""
    return [t for t in SLURM_TOOLS if shutil.which(t, path=SBIN_PATH) is None]


def missing_browser_tools() -> list[str]:
    """Debian's Chromium and the playwright package, where not installed."""
    missing = [] if shutil.which("chromium") or Path("/usr/bin/chromium").exists() else ["chromium"]
    return missing + ([] if importlib.util.find_spec("playwright") else ["playwright"])


# marker (or word in a skip reason) -> what its tests need
NEEDS = {"browser": missing_browser_tools, "chromium": missing_browser_tools,
         "slurm": missing_slurm_tools}


def pytest_configure(config):
    config.addinivalue_line("markers", "slurm: runs the workflow on a real one-node Slurm "
                                       "cluster (Debian's slurm-wlm and munge)")


# The files that take longest, longest first (seconds of one worker, measured with
# --durations on a 2-core machine): started late, one of them is the end of the run with the
# other worker idle.
LONG_FILES = ("test_default_report.py",        # the default config through the pipeline, ~300 s
              "test_report_many.py",           # 30 vehicles through the pipeline, ~120 s
              "test_measurement_pipeline.py",  # ~65 s (after the shared tiny report)
              "test_report_e2e.py",            # ~55 s
              "test_report_options_e2e.py",    # ~45 s
              "test_sensitivity_pipeline.py",  # ~40 s
              "test_solver_fuzz.py",           # ~45 s
              "test_sensitivity_report.py",    # ~35 s
              "test_pipeline_e2e.py", "test_pipeline_interrupted.py", "test_report.py")


def pytest_collection_modifyitems(config, items):
    """The Slurm tests first, then the longest files. The Slurm tests take about three minutes
    of mostly waiting for the cluster, and with `--dist loadfile` a file starts when a worker
    takes it in collection order: started last, their waiting is the end of the run with the
    other worker idle; started first, it overlaps the CPU-bound files. The same holds for any
    long file (longest processing time first)."""
    def rank(item):
        if item.get_closest_marker("slurm") is not None:
            return -1
        name = item.path.name
        return LONG_FILES.index(name) if name in LONG_FILES else len(LONG_FILES)
    items.sort(key=rank)   # stable: the order within a file is kept


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """In CI, a test skipped because Chromium or Slurm is missing is a failure."""
    outcome = yield
    report = outcome.get_result()
    if not (IN_CI and report.skipped):
        return
    reason = str(report.longrepr[-1] if isinstance(report.longrepr, tuple) else report.longrepr)
    for word, missing_tools in NEEDS.items():
        if item.get_closest_marker(word) or word in reason.lower():
            missing = missing_tools()
            if missing:
                report.outcome = "failed"
                report.longrepr = (f"CI=true: {item.nodeid} must run in CI but would skip: "
                                   f"{', '.join(missing)} not installed (.ci/run installs "
                                   f"them; it should have failed). Skip reason: {reason}")
                return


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


def job_counts(proc: subprocess.CompletedProcess) -> dict[str, str]:
    """{rule: count} of the job table Snakemake prints for a run or a dry run (-n)."""
    jobs = dict(re.findall(r"^(\w+)\s+(\d+)$", proc.stdout + proc.stderr, flags=re.M))
    jobs.pop("total", None)
    return jobs


def solver_cli(*args: str) -> subprocess.CompletedProcess:
    """`python -m solver ARGS` run in-process by solver.cli.main: the same parser, checks,
    messages and exit code, without a new interpreter's seconds of imports. The entry point
    itself runs as a subprocess in tests/test_solver_inputs.py (state, map, unwritable out)."""
    from solver import cli

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main([str(a) for a in args])
        except SystemExit as exc:            # argparse's own exit
            code = exc.code
    return subprocess.CompletedProcess(list(args), code, out.getvalue(), err.getvalue())


def tables(workdir: Path) -> dict[str, bytes]:
    """results/tables/*.csv by name, as bytes."""
    return {p.name: p.read_bytes() for p in sorted((workdir / "results/tables").glob("*.csv"))}


def built_once(tmp_path_factory, name: str, build) -> Path:
    """The folder `build(folder)` fills, made once per test session and shared read-only by
    the pytest-xdist workers (a session fixture is otherwise built once per worker: the tiny
    run twice, for some 30 CPU-seconds). The first worker builds it under an exclusive lock on
    the session's shared temporary folder; the others wait and use it. A failed build leaves
    no marker, so the next worker tries again and fails with its own message."""
    if os.environ.get("PYTEST_XDIST_WORKER") is None:      # one process: nothing to share
        folder = tmp_path_factory.mktemp(name)
        build(folder)
        return folder
    shared = tmp_path_factory.getbasetemp().parent         # the same for every worker
    folder, done = shared / name, shared / f"{name}.done"
    with open(shared / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir()
            build(folder)
            done.touch()
    return folder


def _build_tiny_run(folder: Path) -> None:
    proc = snakemake(make_workdir(folder))
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory) -> Path:
    """One complete run of the tiny config, shared by the tests that only read it (a test
    that runs on from it works in a copy: tiny_copy)."""
    return built_once(tmp_path_factory, "tiny", _build_tiny_run)


@pytest.fixture(scope="session")
def tiny_report(tiny_run, tmp_path_factory) -> Path:
    """A copy of the tiny run with its report rendered by the report rules, shared by the
    report and measurement tests (they read it, or copy it and run on from it)."""
    def build(folder: Path) -> None:
        dst = folder / "run"
        shutil.copytree(tiny_run, dst, symlinks=False)
        proc = snakemake(dst, targets=["reports/report.html"])
        assert proc.returncode == 0, proc.stdout + proc.stderr

    return built_once(tmp_path_factory, "tiny_report", build) / "run"


@pytest.fixture
def tiny_copy(tiny_run, tmp_path) -> Path:
    """A private copy of the completed tiny run (results and Snakemake metadata kept)."""
    dst = tmp_path / "run"
    shutil.copytree(tiny_run, dst, symlinks=False)
    return dst


@pytest.fixture(scope="module")
def default_config() -> dict:
    """config/config.yaml as written (no defaults filled): a test edits a deep copy."""
    import yaml

    with open(REPO / "config/config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def plan_error(cfg: dict) -> str:
    """The one-line InputError the planner raises for `cfg` (read as config/config.yaml)."""
    from solver.base.errors import InputError
    from workflow.lib.plan import build_plan

    with pytest.raises(InputError) as err:
        build_plan(cfg, config_file="config/config.yaml")
    message = str(err.value)
    assert "\n" not in message and message.startswith("config/config.yaml: key ")
    return message
