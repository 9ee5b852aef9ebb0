"""End to end: the tiny config (coarse grid, two vehicles) through the whole pipeline."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import REPO, TARGETS, TINY, make_workdir, snakemake, tables

pytestmark = pytest.mark.slow


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_every_output_exists_and_is_not_empty(tiny_run):
    manifest = json.loads((tiny_run / "results/manifest.json").read_text())
    ids = [v["id"] for v in manifest]
    assert len(ids) == len(set(ids))
    for v in manifest:
        assert set(v) >= {"id", "study", "vehicle", "label", "spec", "bank_deg", "geometry",
                          "equations"}
        for path in (f"results/maps/{v['id']}.csv", f"results/lines/{v['id']}.json",
                     f"results/tables/regions_{v['id']}.csv"):
            assert (tiny_run / path).stat().st_size > 0, path
    for name in ("comparison", "perturbation", "powertrain", "posture", "camber", "options",
                 "validation"):
        rows = read_csv(tiny_run / f"results/tables/{name}.csv")
        assert rows, name
        meta = json.loads((tiny_run / f"results/tables/{name}.meta.json").read_text())
        assert meta["caption"]
    studies = {v["study"] for v in manifest}
    assert studies >= {"comparison", "perturbation", "powertrain", "posture", "camber", "options"}
    # Every vehicle of the directory appears with and without rider.
    assert {"grand_king", "grand_king-empty", "gtr", "gtr-empty"} <= set(ids)


def test_maps_follow_the_contract(tiny_run):
    import sys

    sys.path.insert(0, str(tiny_run))
    from solver import SCALAR_FIELDS

    rows = read_csv(tiny_run / "results/maps/grand_king.csv")
    assert list(rows[0]) == list(SCALAR_FIELDS)
    assert len(rows) == 6 * 8  # roll 0:25:5 x radius 10:150:20
    keys = [(float(r["roll_deg"]), float(r["radius_m"])) for r in rows]
    assert keys == sorted(keys)
    assert {r["valid"] for r in rows} <= {"True", "False"}
    # Physics sanity: at a fixed radius the speed grows with roll over the valid states.
    for radius in {k[1] for k in keys}:
        speeds = [float(r["speed_kmh"]) for r in rows
                  if float(r["radius_m"]) == radius and r["valid"] == "True"]
        assert len(speeds) >= 2
        assert np.all(np.diff(speeds) > 0), (radius, speeds)


def test_lines_and_regions(tiny_run):
    lines = json.loads((tiny_run / "results/lines/grand_king.json").read_text())
    assert lines["variant"] == "grand_king"
    assert set(lines["lines"]) == {"phi10", "delta0", "tau0", "xi1"}
    assert 0 < lines["phi10_deg"] < 90
    for polylines in lines["lines"].values():
        for poly in polylines:
            assert all(len(p) == 2 and p[0] > 0 and p[1] >= 0 for p in poly)
    regions = read_csv(tiny_run / "results/tables/regions_grand_king.csv")
    assert [r["name"] for r in regions if r["kind"] == "region"] == [
        "I", "II", "III", "IV", "I'", "I''"]
    assert sum(int(r["count"]) for r in regions if r["kind"] == "region") == 48


def test_validation_covers_every_published_row(tiny_run):
    thesis = yaml.safe_load((REPO / "workflow/resources/thesis_values.yaml").read_text())
    rows = read_csv(tiny_run / "results/tables/validation.csv")
    assert list(rows[0]) == ["source", "study", "variant", "item", "quantity", "unit", "thesis",
                             "ours", "difference", "relative", "verdict", "case"]
    cases = {r["case"] for r in rows}
    assert {s["case"] for s in thesis["scalars"]} <= cases
    n_regions = sum(2 * (len(q) - 1) + 1 for t in thesis["regions"] for q in t["rows"].values())
    assert len(rows) == len(thesis["scalars"]) + 4 * len(thesis["effects"]) + n_regions
    by_case = {r["case"]: r for r in rows}
    gk = by_case["phi10 Grand King"]
    assert abs(float(gk["ours"]) - float(gk["thesis"]) - float(gk["difference"])) < 1e-6


def test_nothing_to_do_after_a_complete_run(tiny_copy):
    proc = snakemake(tiny_copy, "-n")
    assert proc.returncode == 0, proc.stderr
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_banked_runs_cover_negative_roll_and_compare_with_the_flat_road(tiny_run):
    rows = read_csv(tiny_run / "results/maps/grand_king-bank10.csv")
    assert min(float(r["roll_deg"]) for r in rows) == -10  # camber.roll_deg of the tiny config
    camber = {r["variant"]: r for r in read_csv(tiny_run / "results/tables/camber.csv")}
    bank = camber["grand_king-bank10"]
    assert bank["base"] == "grand_king" and int(bank["shared_valid_states"]) > 0
    assert bank["torque"] in ("up", "down")


def test_a_second_run_in_the_same_directory_stops_at_the_lock(tiny_run, tmp_path):
    wd = make_workdir(tmp_path / "wd")
    first = subprocess.Popen(
        [sys.executable, "-m", "snakemake", *TARGETS, "--cores", "1",
         "--replace-workflow-config", "--configfile", TINY],
        cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    locks = wd / ".snakemake/locks"
    deadline = time.monotonic() + 300
    while not (locks.is_dir() and any(locks.iterdir())):
        assert first.poll() is None, first.communicate()[0]
        assert time.monotonic() < deadline, "the first run never took the lock"
        time.sleep(0.05)
    # Hold the first run while the second starts: on a quiet machine the tiny run can finish
    # before the second has built its DAG, and the test would race instead of test the lock.
    os.kill(first.pid, signal.SIGSTOP)
    try:
        assert any(locks.iterdir()), "the first run let go of the lock before it was held"
        second = snakemake(wd)
    finally:
        os.kill(first.pid, signal.SIGCONT)
    log = first.communicate(timeout=600)[0]
    assert first.returncode == 0, log
    out = second.stdout + second.stderr
    assert second.returncode != 0, out
    assert "Directory cannot be locked" in out and "--unlock" in out, out
    assert "Traceback" not in out, out
    # nothing corrupted: the first run's tables are those of an undisturbed run
    assert tables(wd) == tables(tiny_run)
    assert "Directory cannot be locked" in (REPO / "README.md").read_text()


# ---------------------------------------------------------------- values and verdicts (issue 15)
def _label(row, phi10_deg):
    """docs/MODEL.md §9.4's regions, written out from a map row."""
    if row["valid"] != "True" or float(row["roll_deg"]) > phi10_deg + 1e-9:
        return "IV"
    steer, tau, xi = (float(row[k]) for k in ("steer_deg", "steering_torque", "steering_ratio"))
    if steer > 0:
        return "I'" if xi < 1 else ("I" if tau < 0 else "II")
    return "III" if tau > 0 else "I''"


def test_region_labels_and_counts_follow_the_definition(tiny_run):
    phi10_deg = json.loads((tiny_run / "results/lines/grand_king.json").read_text())["phi10_deg"]
    rows = read_csv(tiny_run / "results/maps/grand_king.csv")
    labels = [_label(r, phi10_deg) for r in rows]
    assert [r["region"] for r in rows] == labels
    counts = {r["name"]: int(r["count"]) for r in read_csv(
        tiny_run / "results/tables/regions_grand_king.csv") if r["kind"] == "region"}
    assert counts == {name: labels.count(name) for name in counts}
    assert counts["I"] > 0 and counts["IV"] > 0


def test_validation_values_are_the_solver_values(tiny_run):
    sys.path.insert(0, str(tiny_run))
    try:
        from solver import load_vehicle, phi10
        rows = {r["case"]: r for r in read_csv(tiny_run / "results/tables/validation.csv")}
        gtr = load_vehicle(tiny_run / "config/test/vehicles/gtr.yaml")
        assert float(rows["phi10 GTR"]["ours"]) == pytest.approx(phi10(gtr), abs=1e-3)
    finally:
        sys.path.remove(str(tiny_run))
    # the calibration case holds through the pipeline; GTR disagrees (thesis 19.4)
    assert float(rows["phi10 Grand King"]["ours"]) == pytest.approx(24.4, abs=0.02)
    assert float(rows["phi10 GTR"]["ours"]) - 19.4 > 3.0
    for r in rows.values():      # the table's 6 significant digits
        if r["ours"] and r["difference"] and r["thesis"].replace(".", "").isdigit():
            assert float(r["difference"]) == pytest.approx(float(r["ours"]) - float(r["thesis"]),
                                                           rel=1e-5, abs=1e-4), r["case"]


def test_bank_toward_the_centre_raises_every_shared_speed_and_the_verdict_follows(tiny_run):
    flat = {(r["roll_deg"], r["radius_m"]): r for r in read_csv(
        tiny_run / "results/maps/grand_king.csv")}
    bank = {(r["roll_deg"], r["radius_m"]): r for r in read_csv(
        tiny_run / "results/maps/grand_king-bank10.csv")}
    shared = [k for k in flat if k in bank and flat[k]["valid"] == bank[k]["valid"] == "True"]
    assert shared
    for k in shared:
        if float(k[0]) > 0:
            assert float(bank[k]["speed_kmh"]) > float(flat[k]["speed_kmh"]), k
    mean_dtau = np.mean([float(bank[k]["steering_torque"]) - float(flat[k]["steering_torque"])
                         for k in shared])
    camber = {r["variant"]: r for r in read_csv(tiny_run / "results/tables/camber.csv")}
    assert camber["grand_king-bank10"]["torque"] == ("up" if mean_dtau > 0 else "down")
    assert int(camber["grand_king-bank10"]["shared_valid_states"]) == len(shared)
