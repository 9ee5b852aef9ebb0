"""Unit tests of workflow/scripts/{maplib,studylib}.py: lines, directions, formatting."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow/scripts"))
import maplib  # noqa: E402
import studylib as lib  # noqa: E402

from solver.io import Map  # noqa: E402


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
    assert lib.line_direction([30, 40], [31, 41]) == "up"
    assert lib.line_direction([30, 40], [29, 39]) == "down"
    assert lib.line_direction([30, 40], [31, 39]) == "mixed"
    assert lib.line_direction([30, float("nan")], [31, 41]) == "absent"
    assert lib.direction(0.2) == "up" and lib.direction(-0.2, up_when_positive=False) == "up"


def test_line_move_falls_back_to_shared_grid_radii():
    base = [[[100, 50], [300, 60]]]
    var = [[[120, 55], [300, 66]]]
    vs, bs, used, verdict = lib.line_move(base, var, [50, 150], [50, 100, 150, 200, 300])
    assert used == "150" and verdict == "up"
    vs, bs, used, verdict = lib.line_move(base, var, [50], [50, 100, 150, 200, 300])
    assert used == "150 200 300" and verdict == "up"


def test_ratio_classes_from_inverse_ratio():
    inv = maplib.inverse_ratio(np.array([2.0, 0.5, -3.0, np.inf]))
    assert np.allclose(inv, [0.5, 2.0, -1 / 3, 0.0])
    assert maplib.ratio_class(inv) == "> 1 / 0..1 / inf / < 0"




def test_scripts_run_in_process_from_their_inputs(tmp_path):
    """solve_variant.main then study_tables.main, as the rules call them, without Snakemake."""
    import types

    import solve_variant
    import study_tables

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
