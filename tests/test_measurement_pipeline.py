"""Measurement jobs in the workflow: planned from the files at parse time, bad files stop it."""

from __future__ import annotations

import re
import shutil
import time
from pathlib import Path

import pytest
import yaml
from conftest import make_workdir, snakemake

from solver import InputError, load_vehicle
from solver.studies.measure.synthetic import csv_text, synthetic_points
from workflow.lib.measurement_plan import plan

SCHEMA = Path(__file__).resolve().parents[1] / "workflow/schemas/config.schema.yaml"
DEFAULTS = {k: v["default"] for k, v in
            yaml.safe_load(SCHEMA.read_text())["properties"]["calibration"]["properties"].items()}
VEHICLES = {"grand_king": "config/vehicles/grand_king.yaml", "gtr": "config/vehicles/gtr.yaml"}
GOOD = "speed_kmh,radius_m,roll_deg\n30,30,13\n"


def test_schema_defaults_are_the_library_defaults():
    from solver.studies.fitting import DEFAULT_PARAMETERS, DEFAULT_SCALES
    assert {k: tuple(v) for k, v in DEFAULTS["parameters"].items()} == DEFAULT_PARAMETERS
    assert DEFAULTS["scales"] == DEFAULT_SCALES


def test_no_files_no_jobs(tmp_path):
    assert plan(tmp_path / "none", VEHICLES, DEFAULTS)["tests"] == []
    (tmp_path / "m").mkdir()
    (tmp_path / "m" / "README.md").write_text("drop files here")
    assert plan(tmp_path / "m", VEHICLES, DEFAULTS) == {"tests": [], "vehicles": {},
                                                        "warnings": []}


def test_plan_lists_tests_by_vehicle(tmp_path):
    for name in ("b_synthetic", "a"):
        (tmp_path / "gtr").mkdir(exist_ok=True)
        (tmp_path / "gtr" / f"{name}.csv").write_text(GOOD)
    p = plan(tmp_path, VEHICLES, DEFAULTS)
    assert [(t["vehicle"], t["test"], t["synthetic"]) for t in p["tests"]] == [
        ("gtr", "a", False), ("gtr", "b_synthetic", True)]
    assert list(p["vehicles"]) == ["gtr"]


BAD_FILES = {
    "missing column": (b"speed_kmh,roll_deg\n30,13\n", "missing column 'radius_m'"),
    "neither input pair": (b"radius_m,steer_deg\n30,1\n", "neither 'speed_kmh' nor 'roll_deg'"),
    "NaN": (b"speed_kmh,radius_m,roll_deg\n30,30,NaN\n", "column 'roll_deg': value 'NaN'"),
    "text": (b"speed_kmh,radius_m,roll_deg\n30,30,ten\n", "value 'ten' is not a number"),
    "negative radius": (b"speed_kmh,radius_m,roll_deg\n30,-5,10\n", "column 'radius_m'"),
    "sd not positive": (b"speed_kmh,radius_m,roll_deg,roll_deg_sd\n30,30,10,-1\n",
                        "column 'roll_deg_sd': value '-1'"),
    "empty file": (b"", "empty file"),
    "duplicate column": (b"speed_kmh,radius_m,roll_deg,radius_m\n30,30,10,30\n",
                         "column 'radius_m' appears twice"),
    "non-UTF-8": (b"speed_kmh,radius_m,roll_deg\n30,30,10\xb0\n", "is not UTF-8"),
    "unknown column": (b"speed_kmh,radius_m,roll\n30,30,10\n", "unknown column 'roll'"),
}


@pytest.mark.parametrize("kind", sorted(BAD_FILES))
def test_bad_file_stops_the_plan_with_one_line(tmp_path, kind):
    content, expected = BAD_FILES[kind]
    (tmp_path / "gtr").mkdir()
    (tmp_path / "gtr" / "ok.csv").write_text(GOOD)
    (tmp_path / "gtr" / "test1.csv").write_bytes(content)
    with pytest.raises(InputError) as info:
        plan(tmp_path, VEHICLES, DEFAULTS)
    message = str(info.value)
    assert "\n" not in message and expected in message
    assert message.startswith(str(tmp_path / "gtr" / "test1.csv"))


def test_unknown_vehicle_directory_stops_the_plan(tmp_path):
    (tmp_path / "gtx").mkdir()
    (tmp_path / "gtx" / "t.csv").write_text(GOOD)
    with pytest.raises(InputError, match="directory of unknown vehicle 'gtx'.*one of: "
                                         "grand_king, gtr"):
        plan(tmp_path, VEHICLES, DEFAULTS)


@pytest.mark.parametrize("block, expected", [
    ({"parameters": {"N0_x": [1, 2]}}, "calibration.parameters.N0_x' is not known"),
    ({"parameters": {"N0": [200, 100]}}, "expected [low, high] with low < high"),
    ({"weights": {"roll": 1.0}}, "calibration.weights.roll' is not known"),
])
def test_bad_calibration_block(tmp_path, block, expected):
    with pytest.raises(InputError) as info:
        plan(tmp_path, VEHICLES, {**DEFAULTS, **block}, "config/config.yaml")
    assert expected in str(info.value) and str(info.value).startswith("config/config.yaml")


# --------------------------------------------------------------------------- through Snakemake
TRUTH = {"N0_f": 250.0, "N0_r": 250.0, "C_phi_f": 0.05}


def write_synthetic(workdir, vehicle_id, name, radius, speeds, seed):
    vehicle = load_vehicle(workdir / "config/vehicles" / f"{vehicle_id}.yaml")
    cols = synthetic_points(vehicle.with_params(**TRUTH), speeds, radius, seed=seed)
    path = workdir / "config/measurements" / vehicle_id / f"{name}.csv"
    path.parent.mkdir(parents=True, exist_ok=True)
    time.sleep(0.01)
    path.write_text(csv_text(cols))
    return path


def planned(workdir, target_files):
    proc = snakemake(workdir, "-n", targets=target_files)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    jobs = set()
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", proc.stdout):
        m = re.match(r"(?:local)?rule (\w+):", block.strip())
        if m and m.group(1) != "all":
            wc = re.search(r"mvehicle=([^\s,]+)", block)
            jobs.add(m.group(1) + (f":{wc.group(1)}" if wc else ""))
    return jobs


@pytest.fixture(scope="module")
def measured_run(tiny_report, tmp_path_factory):
    """The tiny run with its report (shared), plus two measurement files: the default target
    then runs the measurement jobs and the report again."""
    workdir = tmp_path_factory.mktemp("measured") / "run"
    shutil.copytree(tiny_report, workdir, symlinks=False)
    write_synthetic(workdir, "grand_king", "synthetic_circle_20m", 20.0, [18, 22, 26, 30], 1)
    write_synthetic(workdir, "grand_king", "synthetic_circle_50m", 50.0, [30, 40, 50, 60], 2)
    proc = snakemake(workdir, targets=[])          # the default target: everything + report
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return workdir


@pytest.mark.slow
def test_measurement_jobs_write_overlays_and_a_loadable_calibrated_vehicle(measured_run):
    calibrated = load_vehicle(measured_run / "results/calibrated/grand_king.yaml")
    assert calibrated.name == "Kymco Grand King 125"
    fit = yaml.safe_load((measured_run / "results/calibrated/grand_king.fit.json").read_text())
    assert [p["parameter"] for p in fit["parameters"]] == list(DEFAULTS["parameters"])
    assert fit["synthetic"] is True
    header = (measured_run / "results/measurements/grand_king/synthetic_circle_20m.csv"
              ).read_text().splitlines()[0].split(",")
    for out in ("roll_deg", "steer_deg", "steering_torque_Nm"):
        assert {f"measured_{out}", f"predicted_{out}", f"residual_{out}"} <= set(header)
    html = (measured_run / "reports/report.html").read_text(encoding="utf-8")
    assert "Model against measurement" in html
    assert html.count("SYNTHETIC") >= 4     # each test's figure and table, and the calibration
    assert "Calibrated parameters of Kymco Grand King 125" in html


def test_no_measurement_files_no_chapter():
    from lib import measurement_report
    from lib.report import render as render_report
    empty = measurement_report.chapter([], lambda rel: rel)
    assert empty == {"tests": [], "fits": [], "synthetic": False}
    chapter = render_report.environment().get_template("chapters/12_measurement.html.j2")
    assert chapter.render(measurement=empty).strip() == ""


@pytest.mark.slow
def test_adding_one_file_reruns_only_that_vehicles_measurement_jobs(measured_run, tmp_path):
    workdir = tmp_path / "run"
    shutil.copytree(measured_run, workdir, symlinks=False)
    write_synthetic(workdir, "gtr", "synthetic_circle_30m", 30.0, [20, 25, 30, 35, 40], 3)
    assert planned(workdir, []) == {"measurement_overlay:gtr", "measurement_calibrate:gtr",
                                    "measurement_overlay_calibrated:gtr",
                                    "measurement_figure:gtr", "report"}


@pytest.mark.slow
def test_a_bad_file_stops_snakemake_before_any_job(tmp_path):
    workdir = make_workdir(tmp_path / "bad")
    path = workdir / "config/measurements/gtr/test1.csv"
    path.parent.mkdir(parents=True)
    path.write_text("speed_kmh,radius_m,roll_deg\n30,thirty,10\n")
    proc = snakemake(workdir, "-n")
    assert proc.returncode != 0
    lines = [ln for ln in proc.stderr.splitlines() if "test1.csv" in ln]
    assert lines == ["Error: config/measurements/gtr/test1.csv: line 2, column 'radius_m': "
                     "value 'thirty' is not a number; expected a number in m"]
    assert "rule " not in proc.stdout and not (workdir / "results").exists()


def test_a_vehicle_without_inertias_is_planned_and_its_estimates_noted(tmp_path):
    from solver.vehicle.estimates import ESTIMABLE
    from workflow.lib.plan import build_plan
    repo = Path(__file__).resolve().parents[1]
    for vid in ("grand_king", "gtr"):
        (tmp_path / f"{vid}.yaml").write_text((repo / VEHICLES[vid]).read_text())
    data = yaml.safe_load((repo / VEHICLES["gtr"]).read_text())
    partial = {k: v for k, v in data.items() if k not in ESTIMABLE}
    partial["name"] = "Partial GTR"
    (tmp_path / "partial.yaml").write_text(yaml.safe_dump(partial))
    config = yaml.safe_load((repo / "config/test/tiny.yaml").read_text())
    the_plan = build_plan(config, tmp_path, config_file="tiny.yaml")
    notes = " ".join(the_plan.variants["partial"].notes)
    assert "estimated" in notes and "I_xr" in notes
    assert "partial-empty" in the_plan.variants      # the rider comes off estimated inertias
