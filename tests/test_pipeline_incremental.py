"""Dry runs after a complete tiny run: each edit reruns exactly what depends on it."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest
from conftest import snakemake

pytestmark = pytest.mark.slow


def planned(workdir: Path) -> set[str]:
    """Jobs a dry run would execute, as 'rule' or 'rule:variant' strings."""
    proc = snakemake(workdir, "-n")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    jobs = set()
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", proc.stdout):
        m = re.match(r"(?:local)?rule (\w+):", block.strip())
        if not m or m.group(1) == "all":
            continue
        wc = re.search(r"wildcards: (?:variant|study)=([^\s,]+)", block)
        jobs.add(m.group(1) + (f":{wc.group(1)}" if wc else ""))
    return jobs


def solves(jobs: set[str]) -> set[str]:
    return {j.split(":", 1)[1] for j in jobs if j.startswith("solve_variant:")}


def touch_later(path: Path, text: str) -> None:
    time.sleep(0.01)
    path.write_text(text)


def test_adding_a_vehicle_reruns_only_its_jobs(tiny_copy):
    src = (tiny_copy / "config/vehicles/gtr.yaml").read_text()
    touch_later(tiny_copy / "config/test/vehicles/newbike.yaml",
                src.replace("name: Yamaha GTR FI 125", "name: New Bike"))
    jobs = planned(tiny_copy)
    assert solves(jobs) == {"newbike", "newbike-empty"}
    assert jobs - {"solve_variant:newbike", "solve_variant:newbike-empty"} <= {
        "comparison_table", "manifest"}
    assert "comparison_table" in jobs
    # the thesis does not name the new vehicle: validation.csv (and its figures) stay as they are
    assert "validation_table" not in jobs


def test_editing_one_vehicle_reruns_only_that_vehicle(tiny_copy):
    path = tiny_copy / "config/test/vehicles/gtr.yaml"
    touch_later(path, path.read_text().replace("m_f: 11.0", "m_f: 11.5"))
    jobs = planned(tiny_copy)
    assert solves(jobs) == {"gtr", "gtr-empty", "gtr-ev"}
    assert not any("grand_king" in j for j in jobs)
    assert "posture_table" not in jobs


def test_editing_the_solver_reruns_every_solve(tiny_copy):
    path = tiny_copy / "solver/__init__.py"
    touch_later(path, path.read_text() + "\n")
    jobs = planned(tiny_copy)
    manifest = (tiny_copy / "results/manifest.json").read_text()
    ids = set(re.findall(r'"id": "([^"]+)"', manifest))
    assert solves(jobs) == ids


def test_a_label_change_reruns_no_solve(tiny_copy):
    path = tiny_copy / "config/test/tiny.yaml"
    touch_later(path, path.read_text().replace('"Rider leaning 15 deg into the turn"',
                                               '"Rider hanging off"'))
    jobs = planned(tiny_copy)
    assert solves(jobs) == set()
    assert "manifest" in jobs and "posture_table" in jobs


def test_a_grid_change_reruns_every_solve(tiny_copy):
    path = tiny_copy / "config/test/tiny.yaml"
    touch_later(path, path.read_text().replace('"10:150:20"', '"10:150:10"'))
    jobs = planned(tiny_copy)
    assert len(solves(jobs)) == len(list((tiny_copy / "results/maps").glob("*.csv")))


def test_editing_table_code_reruns_tables_not_solves(tiny_copy):
    path = tiny_copy / "workflow/scripts/lib/studylib.py"
    touch_later(path, path.read_text() + "\n")
    jobs = planned(tiny_copy)
    assert solves(jobs) == set()
    assert {"comparison_table", "posture_table", "validation_table",
            "effect_table:perturbation"} <= jobs


def test_a_new_vehicle_is_read_by_the_q_placement_not_the_calibration(tiny_copy):
    # calibration.csv reads the vehicles the thesis prints a phi10 for (its Brent searches are
    # the slow part); q_placement.csv checks every vehicle's b_q, so a new one is its input
    src = (tiny_copy / "config/vehicles/gtr.yaml").read_text()
    touch_later(tiny_copy / "config/test/vehicles/newbike.yaml",
                src.replace("name: Yamaha GTR FI 125", "name: New Bike"))
    proc = snakemake(tiny_copy, "-n", "--forceall", targets=[
        "results/tables/calibration.csv", "results/tables/q_placement.csv"])
    assert proc.returncode == 0, proc.stdout + proc.stderr
    inputs = {}
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", proc.stdout):
        m = re.match(r"(?:local)?rule (\w+):", block.strip())
        if m:
            inputs[m.group(1)] = re.search(r"input: (.*)", block).group(1).split(", ")
    assert "config/test/vehicles/newbike.yaml" in inputs["q_placement_table"]
    assert "config/test/vehicles/newbike.yaml" not in inputs["calibration_table"]
    assert "config/test/vehicles/grand_king.yaml" in inputs["calibration_table"]
