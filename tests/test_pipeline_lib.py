"""Unit tests of workflow/scripts/lib/{maplib,studylib}.py: lines, directions, formatting; the
one form of the workflow's scripts and imports."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
from lib import maplib, studylib

from solver.io import Map


def synthetic_map():
    """Speed from v^2 = g R tan(roll); steer changes sign along roll = 10 + R / 30."""
    roll = np.arange(0.0, 30.5, 5.0)
    radius = np.arange(10.0, 160.0, 20.0)
    r2, R2 = np.meshgrid(roll, radius, indexing="ij")
    speed = 3.6 * np.sqrt(9.81 * R2 * np.tan(np.radians(r2)))
    steer = (10 + R2 / 30) - r2
    cols = {
        "roll_deg": r2.ravel(), "radius_m": R2.ravel(), "speed_kmh": speed.ravel(),
        "steer_deg": steer.ravel(), "steering_torque": (r2 - 20).ravel(),
        "steering_ratio": np.where(steer == 0, np.inf, 2.0 / np.where(steer == 0, 1, steer))
        .ravel(),
        "valid": (r2 <= 25).ravel(), "region": np.full(r2.size, "I", dtype=object),
    }
    return Map(cols)


def test_contours_follow_the_level_set():
    m = synthetic_map()
    lines = maplib.characteristic_lines(m)
    (delta0,) = lines["delta0"]
    radius, speed, roll = delta0.T
    assert np.allclose(roll, 10 + radius / 30, atol=1e-9)
    assert np.all(np.diff(radius) > 0) or np.all(np.diff(radius) < 0)
    expected = 3.6 * np.sqrt(9.81 * radius * np.tan(np.radians(roll)))
    assert np.allclose(speed, expected, rtol=0.05)  # bilinear interpolation of the speed
    (tau0,) = lines["tau0"]
    assert np.allclose(tau0[:, 2], 20)


def test_speed_on_line_and_directions():
    poly = [[[10, 20], [50, 30], [150, 40]]]
    assert maplib.speed_on_line(poly, 50) == 30
    assert maplib.speed_on_line(poly, 100) == 35
    assert math.isnan(maplib.speed_on_line(poly, 200))
    two = poly + [[[40, 10], [60, 12]]]
    assert maplib.speed_on_line(two, 50) == 11  # the lowest crossing
    assert studylib.line_direction([30, 40], [31, 41]) == "up"
    assert studylib.line_direction([30, 40], [29, 39]) == "down"
    assert studylib.line_direction([30, 40], [31, 39]) == "mixed"
    assert studylib.line_direction([30, float("nan")], [31, 41]) == "absent"
    assert studylib.direction(0.2) == "up"
    assert studylib.direction(-0.2, up_when_positive=False) == "up"


def test_line_move_falls_back_to_shared_grid_radii():
    base = [[[100, 50], [300, 60]]]
    var = [[[120, 55], [300, 66]]]
    vs, bs, used, verdict = studylib.line_move(base, var, [50, 150], [50, 100, 150, 200, 300])
    assert used == "150" and verdict == "up"
    vs, bs, used, verdict = studylib.line_move(base, var, [50], [50, 100, 150, 200, 300])
    assert used == "150 200 300" and verdict == "up"


def test_ratio_classes_from_inverse_ratio():
    inv = maplib.inverse_ratio(np.array([2.0, 0.5, -3.0, np.inf]))
    assert np.allclose(inv, [0.5, 2.0, -1 / 3, 0.0])
    assert maplib.ratio_class(inv) == "> 1 / 0..1 / inf / < 0"




def test_scripts_run_in_process_from_their_inputs(tmp_path):
    """solve_variant.main then study_tables.main, as the rules call them, without Snakemake."""
    import types

    from lib import solve_variant, study_tables

    from solver.base.grids import grid_values
    from solver.io import read_json, read_map

    ns = types.SimpleNamespace
    root = Path(__file__).resolve().parents[1]
    job = {"vehicle_file": str(root / "config/vehicles/gtr.yaml"), "spec": {"kind": "base"},
           "bank_deg": 0.0, "geometry": "exact", "equations": "printed",
           "grid": {"roll_deg": grid_values(0, 30, 5), "radius_m": grid_values(10, 150, 20)}}
    out = ns(map=tmp_path / "gtr.csv", lines=tmp_path / "gtr.json",
             regions=tmp_path / "regions_gtr.csv")
    log = solve_variant.main(ns(vehicle=job["vehicle_file"]), out, ns(id="gtr", variant=job))
    assert log.startswith("gtr: 56 states")
    m = read_map(out.map)
    assert m.roll_deg.tolist() == job["grid"]["roll_deg"] and m.valid.any()
    assert read_json(out.lines)["variant"] == "gtr"

    study = {"rows": [{"id": "gtr", "vehicle": "gtr", "rider": False}]}
    table = tmp_path / "comparison.csv"
    study_tables.main(ns(maps=[out.map], lines=[out.lines]), ns(table=table),
                      ns(kind="comparison", ids=["gtr"], study=study, line_radii=[50, 150],
                         radii=[10, 50, 150]))
    header, row = table.read_text().splitlines()
    assert header.startswith("variant,vehicle,rider,phi10_deg") and row.startswith("gtr,gtr,")
    assert read_json(tmp_path / "comparison.meta.json")["caption"].startswith("Vehicle")


def test_cancel_pending_timers_cancels_the_schedulers_timers_only():
    import threading
    import time

    from workflow.lib.main_process import cancel_pending_timers

    class JobScheduler:           # the method that starts Snakemake's wake-up timers
        def _schedule_reevalutation(self, delay):
            timer = threading.Timer(delay, lambda: fired.append("scheduler"))
            timer.start()
            return timer

    fired = []
    ours = [JobScheduler()._schedule_reevalutation(30.0) for _ in range(3)]
    other = threading.Timer(30.0, fired.append, args=("other",))
    other.start()
    try:
        start = time.monotonic()
        assert cancel_pending_timers() == 3
        for t in ours:
            t.join(timeout=5.0)
            assert not t.is_alive()
        assert time.monotonic() - start < 5.0 and fired == []
        assert other.is_alive()   # a timer that is not the scheduler's is left alone
    finally:
        other.cancel()


def test_the_workflow_plan_imports_no_heavy_library():
    # every `snakemake` call, a dry run included, builds the plan: scipy.stats alone took 0.8 s
    import subprocess

    root = Path(__file__).resolve().parents[1]
    code = ("import sys, yaml\n"
            "from workflow.lib import plan, design_plan, validation_plan\n"
            "import solver.studies.sensitivity, solver.studies.placement\n"
            "import solver.studies.calibration\n"
            "cfg = yaml.safe_load(open('config/config.yaml'))\n"
            "plan.build_plan(cfg, config_file='config/config.yaml')\n"
            "heavy = ('scipy', 'pandas', 'matplotlib')\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] in heavy))\n")
    proc = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


# --------------------------------------------------------------------------- one form
WORKFLOW = Path(__file__).resolve().parents[1] / "workflow"
SCRIPTS = WORKFLOW / "scripts"


def workflow_sources() -> list[Path]:
    """Every Python and rule file of workflow/ (and the Snakefile)."""
    files = [p for p in WORKFLOW.rglob("*") if p.suffix in (".py", ".smk")
             and "__pycache__" not in p.parts]
    return sorted(files + [WORKFLOW.parent / "Snakefile"])


def test_sys_path_is_named_in_at_most_one_file_of_the_workflow():
    # jobs find solver/ by the PYTHONPATH of workflow/lib/plan.py (jobs_import_solver_from)
    named = [str(p.relative_to(WORKFLOW.parent)) for p in workflow_sources()
             if "sys.path" in p.read_text(encoding="utf-8")]
    assert len(named) <= 1, named


def test_every_script_is_a_wrapper_of_one_form():
    """A docstring, `from _helpers import run`, `from lib.<module> import main`, one call
    `run(main, snakemake)`; the module exists and defines main."""
    import ast
    import importlib

    wrappers = sorted(p for p in SCRIPTS.glob("*.py") if p.name != "_helpers.py")
    assert len(wrappers) >= 20
    for path in wrappers:
        body = ast.parse(path.read_text(encoding="utf-8")).body
        assert [type(node).__name__ for node in body] == [
            "Expr", "ImportFrom", "ImportFrom", "Expr"], path.name
        doc, helpers, module, call = body
        assert isinstance(doc.value, ast.Constant) and isinstance(doc.value.value, str)
        assert doc.value.value.startswith("Snakemake wrapper: "), path.name
        assert (helpers.module, [a.name for a in helpers.names]) == ("_helpers", ["run"])
        assert module.module.startswith("lib.") and [a.name for a in module.names] == ["main"]
        assert ast.unparse(call) == "run(main, snakemake)", path.name
        assert callable(importlib.import_module(module.module).main), path.name


def absolute_imports(path: Path) -> set[str]:
    """The top-level names a file imports absolutely (rule files: by their import lines)."""
    import ast
    import re

    text = path.read_text(encoding="utf-8")
    if path.suffix != ".py":
        return set(re.findall(r"^\s*(?:from|import)\s+(\w+)", text, flags=re.MULTILINE))
    names = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            names.add(node.module.split(".")[0])
    return names


def test_no_workflow_module_imports_a_sibling_by_a_bare_name():
    # the workflow's own module and package names (a standard-library name is not one)
    local = ({p.stem for p in WORKFLOW.rglob("*.py")}
             | {p.parent.name for p in WORKFLOW.rglob("__init__.py")}) - sys.stdlib_module_names
    allowed = {"_helpers", "lib"}        # what a wrapper imports from its own folder
    bare = {str(p.relative_to(WORKFLOW.parent)): sorted(absolute_imports(p) & local - allowed)
            for p in workflow_sources()}
    assert {k: v for k, v in bare.items() if v} == {}
