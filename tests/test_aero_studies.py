"""The issue 14 studies: planner checks, the two studies on small grids (their numbers against
direct solves), the scripts' files (deterministic), the chapter's data and template."""

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from solver import InputError, load_vehicle, solve
from solver.studies.aero import accel_study, aero_study
from workflow.lib.plan import build_plan

ROOT = Path(__file__).resolve().parents[1]

CONFIG = yaml.safe_load((ROOT / "config/config.yaml").read_text(encoding="utf-8"))
AIR = {"CxA": 0.45, "CzA": 0.08, "b_a": 0.5, "h_a": 0.85}
OPTIONS = {"geometry": "exact", "equations": "printed"}


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


def _plan(edit=None):
    cfg = copy.deepcopy(CONFIG)
    for block in ("sensitivity", "placement", "reproduction"):
        cfg[block]["enabled"] = False          # not needed here, and slower to check
    if edit:
        edit(cfg)
    return build_plan(cfg)


def test_plan_has_both_studies_with_schema_defaults():
    q = _plan().quasi_steady
    assert q["aero"]["air"] == CONFIG["aero"]["air"]
    assert q["aero"]["air_density_kg_m3"] == 1.2 and q["aero"]["check"] == {"speed_kmh": 60,
                                                                              "radius_m": 100}
    assert q["accel"]["radius_m"] == 50.0 and q["accel"]["report_accel_mps2"] == [-3, 0, 1.5]
    assert q["accel"]["accel_mps2"][0] == -4.0 and q["accel"]["accel_mps2"][-1] == 2.0


def test_the_default_check_state_is_valid_with_and_without_air():
    """The state the chapter reports in full (issue 24: never a torque for an invalid state;
    the old R 50 m, 80 km/h was beyond the slip limit): valid for the default base vehicle."""
    from solver import load_vehicle, solve
    from solver.vehicle import vehicle_from_mapping

    q = _plan().quasi_steady["aero"]
    vehicle = load_vehicle(q["vehicle_file"])
    with_air = vehicle_from_mapping({**vehicle.params, **q["air"]})
    for v in (vehicle, with_air):
        state = solve(v, speed_kmh=q["check"]["speed_kmh"], radius_m=q["check"]["radius_m"])
        assert bool(state.fields["valid"][0]), state.fields["invalid_reason"][0]


def test_disabled_or_absent_blocks_plan_nothing():
    def off(cfg):
        cfg["aero"]["enabled"] = False
        del cfg["accel"]
    assert _plan(off).quasi_steady == {"aero": {}, "accel": {}}


@pytest.mark.parametrize(("edit", "words"), [
    (lambda c: c["aero"]["air"].update(CxA=-0.2), ["aero.air.CxA", "-0.2", ">= 0"]),
    (lambda c: c["aero"]["air"].update(h_a=-0.1), ["aero.air.h_a", "not below the ground"]),
    (lambda c: c["accel"].update(accel_mps2="-15:2:1"), ["accel.accel_mps2", "friction limit"]),
    (lambda c: c["accel"].update(report_accel_mps2=[20]), ["accel.report_accel_mps2"]),
    (lambda c: c["aero"].update(base="nope"), ["aero.base", "nope"]),
])
def test_bad_study_config_is_one_line(edit, words):
    with pytest.raises(InputError) as err:
        _plan(edit)
    text = str(err.value)
    assert "\n" not in text and text.startswith("config/config.yaml")
    for word in words:
        assert word in text


def test_aero_study_matches_direct_solves(gk):
    speeds, radii = [40.0, 80.0], [50.0, 150.0]
    cols, summary = aero_study(gk, AIR, speeds, radii, {"speed_kmh": 80, "radius_m": 50},
                               OPTIONS, 1.2)
    air = gk.with_params(**AIR)
    for i in range(len(cols["speed_kmh"])):
        given = dict(speed_kmh=cols["speed_kmh"][i], radius_m=cols["radius_m"][i],
                     phi10_deg=90.0)
        a, b = solve(air, **given).record(0), solve(gk, **given).record(0)
        assert cols["steering_torque_air"][i] == a["steering_torque"]
        assert cols["roll_deg_none"][i] == b["roll_deg"]
        if a["valid"] and b["valid"]:
            assert cols["delta_torque_Nm"][i] == a["steering_torque"] - b["steering_torque"]
        else:
            assert np.isnan(cols["delta_torque_Nm"][i])
    assert summary["phi10_deg"]["none"] == pytest.approx(24.4, abs=0.01)   # the calibration
    check = summary["check"]
    assert check["air"]["drag_N"] > 100 and check["none"]["drag_N"] == 0
    assert check["air"]["N_f"] > check["none"]["N_f"]      # drag high up unloads the front


def test_accel_study_names_the_part_that_changes_most(gk):
    cols, summary = accel_study(gk, 50.0, [-3.0, -1.0, 0.0, 1.5], [30.0, 45.0],
                                [-3.0, 0.0, 1.5], OPTIONS)
    spans = {}
    for p in ("gravity", "normal", "lateral", "longitudinal", "tyre_moment", "acceleration"):
        for v in (30.0, 45.0):
            rows = (cols["speed_kmh"] == v) & cols["valid"]
            values = cols[f"tau_{p}"][rows]
            spans[p] = max(spans.get(p, 0.0), float(values.max() - values.min()))
    assert summary["most_changing_part"] == max(spans, key=spans.get)
    at = summary["speeds"][0]["at"]["-3"]
    direct = solve(gk, speed_kmh=30.0, radius_m=50.0, accel_mps2=-3.0, phi10_deg=90.0).record(0)
    assert at["steering_torque"] == direct["steering_torque"]
    assert at["parts"] == direct["torque_parts"]


def test_scripts_write_the_same_bytes_twice_and_the_chapter_renders(tmp_path, gk):
    from lib import aero_figures, aero_report
    from lib import aero_studies as script

    q = _plan().quasi_steady
    small_aero = {**{k: v for k, v in q["aero"].items() if k != "vehicle_file"},
                  "speed_kmh": [30.0, 60.0, 90.0], "radius_m": [50.0, 100.0, 200.0]}
    small_accel = {**{k: v for k, v in q["accel"].items() if k != "vehicle_file"},
                   "accel_mps2": [-4.0, -2.0, 0.0, 2.0]}
    digests = []
    for run in ("a", "b"):
        out = tmp_path / run / "aero"
        out.mkdir(parents=True)          # Snakemake makes the folders of a job's outputs
        script.main({"vehicle": q["aero"]["vehicle_file"]},
                    {"table": out / "aero.csv", "summary": out / "aero.json"},
                    {"kind": "aero", "study": small_aero})
        script.main({"vehicle": q["accel"]["vehicle_file"]},
                    {"table": out / "accel.csv", "summary": out / "accel.json"},
                    {"kind": "accel", "study": small_accel})
        figs = tmp_path / run / "figures" / "aero"
        for kind, name in (("aero", "aero"), ("accel", "accel")):
            aero_figures.main({"table": out / f"{name}.csv", "summary": out / f"{name}.json"},
                              {"figure": figs / ("aero_maps.png" if kind == "aero"
                                                 else "accel_parts.png")}, {"kind": kind})
        digests.append({p.relative_to(tmp_path / run): p.read_bytes()
                        for p in sorted((tmp_path / run).rglob("*")) if p.is_file()})
    assert digests[0] == digests[1] and len(digests[0]) == 6
    embedded = []
    data = aero_report.chapter(tmp_path / "a", lambda rel: embedded.append(rel) or "data:,")
    assert embedded == ["aero/aero_maps.png", "aero/accel_parts.png"]
    assert data["accel"]["accels"] == [-3.0, 0.0, 1.5]
    assert [r["case"] for r in data["aero"]["rows"]] == ["none", "air"]
    from lib.report.render import Numbering, environment
    template = environment().from_string(
        '{% import "macros.html.j2" as m with context %}'
        '{% include "chapters/14_aero.html.j2" %}')
    html = template.render(num=Numbering(), aero=data)
    assert "Beyond the thesis" in html and html.count("<figure") == 2
    assert html.count("<table") == 1
    assert data["accel"]["most"]["name"] in html
    assert template.render(num=Numbering(), aero={"aero": None, "accel": None}).strip() == ""
    # a study the run does not have (switched off after a run) is not reported from its stale
    # files; one it has whose summary is missing is an error naming the file
    assert aero_report.chapter(tmp_path / "a", lambda rel: "data:,", aero=False,
                               accel=False) == {"aero": None, "accel": None}
    (tmp_path / "a" / "aero" / "accel.json").unlink()
    with pytest.raises(InputError, match="accel.json"):
        aero_report.chapter(tmp_path / "a", lambda rel: "data:,")
