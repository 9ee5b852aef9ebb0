"""The stability study in the pipeline (issue 26 part 4): the planner's one-line errors
(in-process), what each job is given, the modes job's CSV against the CLI's, the placement map's
weave (followed across the grid) against the weave named along speed, the unstable ranges the
chapter computes from a CSV, the figure's legibility, and a small end-to-end run of the rules on
the tiny config (slow): outputs, byte-identical rerun, a vehicle file's edit reruns only its job."""

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import TINY, job_counts, make_workdir, plan_error, snakemake, solver_cli
from lib import stability_modes, stability_placement, stability_report

from solver.base.errors import InputError
from solver.io import read_table
from solver.states import phi10
from solver.studies.stability import MODES_COLUMNS
from solver.vehicle import load_vehicle
from workflow.lib.plan import build_plan

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def config(default_config):
    return default_config


def with_block(config, **edits):
    cfg = copy.deepcopy(config)
    cfg["stability"] = {**cfg["stability"], **edits}
    return cfg


# --------------------------------------------------------------------------- the planner
def test_the_default_config_runs_every_vehicle_and_grand_king_in_the_turn(config):
    plan = build_plan(copy.deepcopy(config))
    s = plan.stability
    assert list(s["vehicles"]) == list(plan.vehicle_files)
    assert s["turn_vehicle"] == "grand_king" and len(s["rolls_deg"]) in (3, 4)
    assert max(s["rolls_deg"]) <= phi10(load_vehicle(plan.vehicle_files["grand_king"]))
    assert set(s["placement"]["job"]["variants"]) == set(plan.placement["variants"])


def test_without_the_block_there_is_no_study(config):
    cfg = copy.deepcopy(config)
    del cfg["stability"]
    assert build_plan(cfg).stability == {}
    assert build_plan(with_block(config, enabled=False)).stability == {}


def test_an_unknown_vehicle(config):
    message = plan_error(with_block(config, vehicles=["grand_king", "grand_kong"]))
    assert "'stability.vehicles[1]' = \"grand_kong\"" in message and "grand_king" in message
    message = plan_error(with_block(config, turn={"vehicle": "nope", "roll_deg": [10]}))
    assert "'stability.turn.vehicle' = \"nope\"" in message


def test_the_turn_vehicle_must_be_one_of_the_vehicles(config):
    message = plan_error(with_block(config, vehicles=["gtr"],
                                    turn={"vehicle": "grand_king", "roll_deg": [10]}))
    assert "'stability.turn.vehicle' = \"grand_king\"" in message and "gtr" in message


@pytest.mark.parametrize("grid, expected", [
    ("20:140", 'a grid "start:stop:step"'),          # the schema's pattern
    ("0:140:5", "every speed (km/h) > 0"),
    ("20:140:0", "step > 0"),
    ("140:20:5", "stop >= start"),
    ("20:1000:5", "every speed (km/h) <= 400"),
])
def test_a_bad_speed_grid(config, grid, expected):
    message = plan_error(with_block(config, speeds_kmh=grid))
    assert "stability.speeds_kmh" in message and expected in message


def test_a_roll_beyond_phi10_is_an_error(config):
    limit = phi10(load_vehicle(ROOT / "config/vehicles/grand_king.yaml"))
    message = plan_error(with_block(config, turn={"vehicle": "grand_king",
                                                  "roll_deg": [10, limit + 1]}))
    assert "'stability.turn.roll_deg[1]'" in message and f"{limit:.4g}" in message
    message = plan_error(with_block(config, turn={"vehicle": "grand_king", "roll_deg": [0]}))
    assert "'stability.turn.roll_deg[0]' = 0" in message


def test_a_vehicle_with_air_has_no_turn_modes(config, tmp_path):
    folder = tmp_path / "vehicles"
    folder.mkdir()
    text = (ROOT / "config/vehicles/grand_king.yaml").read_text(encoding="utf-8")
    (folder / "grand_king.yaml").write_text(text + "\nCxA: 0.45\nCzA: 0.08\nb_a: 0.5\nh_a: 0.85\n")
    cfg = copy.deepcopy(config)
    cfg = {k: v for k, v in cfg.items() if k in ("vehicles_dir", "maps", "stability")}
    with pytest.raises(InputError) as err:
        build_plan(cfg, folder, config_file="config/config.yaml")
    assert "\n" not in str(err.value) and "without air" in str(err.value)


def test_each_job_gets_only_what_changes_its_result(config):
    s = build_plan(copy.deepcopy(config)).stability
    for vid, v in s["vehicles"].items():
        assert set(v["job"]) == {"speeds_kmh", "rolls_deg", "hold", "steer_damping_Nms"}
        turn = vid == s["turn_vehicle"]
        assert bool(v["job"]["rolls_deg"]) == turn and (v["job"]["hold"] is not None) == turn
    job = s["placement"]["job"]
    assert set(job) == {"variants", "envelope", "grid_points", "speed_kmh", "steer_damping_Nms"}
    # editing the turn's hold or a placement label changes no straight vehicle's job
    other = build_plan(with_block(config, turn={**config["stability"]["turn"], "hold": "speed"}))
    assert other.stability["vehicles"]["gtr"] == s["vehicles"]["gtr"]
    assert other.stability["vehicles"]["grand_king"] != s["vehicles"]["grand_king"]


# --------------------------------------------------------------------------- the jobs
def _cli_rows(*args):
    proc = solver_cli("modes", *args)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.splitlines()


def test_the_modes_job_writes_the_clis_rows(tmp_path):
    job = {"speeds_kmh": [40.0, 80.0, 120.0], "rolls_deg": [15.0], "hold": "torque",
           "steer_damping_Nms": None}
    out = tmp_path / "grand_king.csv"
    stability_modes.main({"vehicle": str(ROOT / "config/vehicles/grand_king.yaml")},
                         {"table": str(out)}, {"job": job})
    lines = out.read_text().splitlines()
    assert lines[0] == ",".join(MODES_COLUMNS)
    straight = _cli_rows("grand_king", "--speed", "40:120:40")
    turn = _cli_rows("grand_king", "--speed", "40:120:40", "--roll", "15")
    assert lines == straight + turn[1:]
    rows = read_table(out, required=MODES_COLUMNS)
    assert {r["roll_deg"] for r in rows} == {"0", "15"}
    named = {r["mode"] for r in rows}
    assert {"weave", "wobble", "capsize"} <= named


def test_an_invalid_turn_is_marked_and_has_no_number():
    # Grand King at 20 deg and 5 km/h: no steady turn (a radius of under a metre)
    job = {"speeds_kmh": [5.0, 60.0], "rolls_deg": [20.0], "hold": "torque",
           "steer_damping_Nms": None}
    text, warnings = stability_modes.vehicle_modes(
        load_vehicle(ROOT / "config/vehicles/grand_king.yaml"), job)
    lines = text.splitlines()
    assert "5,20,invalid,,,," in lines
    assert not [line for line in lines if line.startswith("5,20,") and "invalid" not in line]
    assert any(line.startswith("60,20,weave,") for line in lines)
    assert len(warnings) == 1 and "5 km/h" in warnings[0]


def test_the_weave_followed_across_the_grid_is_the_weave_named_along_speed(config):
    plan = build_plan(copy.deepcopy(config))
    job = plan.stability["placement"]["job"]
    gtr = load_vehicle(plan.placement["vehicle_file"])
    k = 3
    points = stability_placement.grid_points(job["envelope"], k)
    space, spec = next(iter(job["variants"].items()))
    values = stability_placement.weave_map(gtr, spec, points, job["speed_kmh"] / 3.6, None, k)
    from solver.studies import placement as pl
    from solver.vehicle.variants import build_variant
    for (x, z), value in zip(points, values, strict=True):
        named = stability_placement.named_weave(build_variant(gtr, pl.moved_spec(spec, x, z)),
                                                job["speed_kmh"] / 3.6, None)
        assert abs(value - named) <= 1e-9 * abs(named)
    # the pack's position moves the weave (the map is not flat)
    assert np.ptp(-values.real / np.abs(values)) > 1e-4
    assert stability_placement.serpentine(3) == [0, 1, 2, 5, 4, 3, 6, 7, 8]


# --------------------------------------------------------------------------- the chapter
def _csv(tmp_path, zetas, invalid=()):
    lines = [",".join(MODES_COLUMNS)]
    for i, z in enumerate(zetas):
        v = 20 + 5 * i
        if v in invalid:
            lines.append(f"{v},10,invalid,,,,")
            continue
        lines.append(f"{v},10,weave,{-z},1,0.16,{z}")
        lines.append(f"{v},10,weave,{-z},-1,0.16,{z}")
        lines.append(f"{v},10,capsize,0.5,0,0,-1")
    path = tmp_path / "bike.csv"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_unstable_ranges_are_runs_of_grid_speeds_with_negative_damping(tmp_path):
    path = _csv(tmp_path, [0.1, -0.1, -0.2, 0.1, -0.3, -0.1, -0.2], invalid=(45,))
    rows = stability_report.read_modes(path)
    assert stability_report.unstable_ranges(rows, 10.0, "weave") == [[25, 30], [40, 40],
                                                                     [50, 50]]
    assert stability_report.unstable_ranges(rows, 10.0, "capsize") == [[20, 40], [50, 50]]
    (row,) = stability_report.vehicle_rows("bike", "Bike", rows)
    assert row["invalid"] == [[45, 45]] and row["present"]["wobble"] is False
    assert row["least"]["weave"] == -0.3


def test_the_figure_is_legible_on_a4(config, tmp_path):
    from lib import stability_figures
    from lib.report import legibility

    job = {"speeds_kmh": [20.0, 60.0, 100.0, 140.0], "rolls_deg": [10.0, 20.0],
           "hold": "torque", "steer_damping_Nms": None}
    tables, names = {}, {}
    for vid in ("grand_king", "gtr", "choinori"):
        vehicle = load_vehicle(ROOT / f"config/vehicles/{vid}.yaml")
        text, _ = stability_modes.vehicle_modes(
            vehicle, {**job, "rolls_deg": job["rolls_deg"] if vid == "grand_king" else []})
        (tmp_path / f"{vid}.csv").write_text(text)
        tables[vid] = stability_report.read_modes(tmp_path / f"{vid}.csv")
        names[vid] = vehicle.name
    fig = stability_figures.stability_figure(tables, names, "grand_king")
    fig.canvas.draw()
    layout = legibility.layout_of(stability_figures.FIGURE_ID)
    assert layout == "full"
    assert legibility.check_figure(fig, legibility.figure_printed_width(fig, layout)) == []


# --------------------------------------------------------------------------- end to end
FILES = ["results/stability/grand_king.csv", "results/stability/gtr.csv",
         "results/figures/stability/stability.png"]



@pytest.mark.slow
def test_the_stability_rules_end_to_end(tmp_path):
    wd = make_workdir(tmp_path / "wd")
    config = wd / TINY
    tiny = yaml.safe_load(config.read_text())
    tiny["stability"] = {"enabled": True, "speeds_kmh": "40:120:40",
                         "turn": {"vehicle": "grand_king", "roll_deg": [15]}}
    config.write_text(yaml.safe_dump(tiny, sort_keys=False))
    proc = snakemake(wd, targets=FILES)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    first = {f: (wd / f).read_bytes() for f in FILES}
    gk = read_table(wd / FILES[0], required=MODES_COLUMNS)
    assert {r["roll_deg"] for r in gk} == {"0", "15"}
    assert {r["roll_deg"] for r in read_table(wd / FILES[1])} == {"0"}
    chapter = stability_report.chapter(wd / "results", lambda rel: rel,
                                       [wd / f for f in FILES[:2]],
                                       {"grand_king": "Kymco Grand King 125"})
    assert chapter["turn"]["vehicle"] == "grand_king" and len(chapter["rows"]) == 3
    assert chapter["placement"] == []
    # a rerun from scratch gives the same bytes
    proc = snakemake(wd, "--forcerun", "stability_modes", "stability_figure", targets=FILES)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert {f: (wd / f).read_bytes() for f in FILES} == first
    # editing one vehicle file reruns its modes and the figure only
    vehicle = wd / "config/test/vehicles/gtr.yaml"
    text = vehicle.read_text()
    vehicle.unlink()                                    # a symlink in the copy: replace it
    vehicle.write_text(text + "\n# edited\n")
    proc = snakemake(wd, "-n", targets=FILES)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert job_counts(proc) == {"stability_modes": "1", "stability_figure": "1"}
