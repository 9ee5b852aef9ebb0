"""Vehicles from partial data: estimated inertias and front centre of mass, stated and usable."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from solver import InputError, load_vehicle, solve, vehicle_from_mapping
from solver.studies.fitting import calibrate
from solver.studies.measure.files import parse_measurement
from solver.studies.measure.synthetic import csv_text, synthetic_points
from solver.vehicle.estimates import ESTIMABLE, RULES, fill_estimates, rule_errors

VEHICLES = Path(__file__).resolve().parents[1] / "config" / "vehicles"
TABLES = {p.stem: yaml.safe_load(p.read_text()) for p in sorted(VEHICLES.glob("*.yaml"))}


def without(data, keys, marker=None):
    out = {k: v for k, v in data.items() if k not in keys}
    if marker is not None:
        out.update({k: marker for k in keys})
    return out


@pytest.mark.parametrize("marker", [None, "estimate"])
def test_vehicle_without_any_inertia_runs_and_says_what_it_assumed(marker):
    data = without(TABLES["gtr"], ESTIMABLE, marker)
    vehicle = vehicle_from_mapping(data, source="partial.yaml")
    assert [r["key"] for r in vehicle.estimated] == list(ESTIMABLE)
    assert all(np.isfinite(r["value"]) and r["rule"] and r["source"] for r in vehicle.estimated)
    note = " ".join(vehicle.notes)
    assert "estimated" in note and all(k in note for k in ESTIMABLE)
    state = solve(vehicle, roll_deg=15.0, radius_m=30.0, phi10_deg=np.inf)
    assert state["valid"].all() and state["converged"].all()


def test_given_keys_are_kept_and_only_gaps_estimated():
    data = without(TABLES["grand_king"], ("I_xf", "l_z"), "estimate")
    vehicle = vehicle_from_mapping(data)
    assert [r["key"] for r in vehicle.estimated] == ["I_xf", "l_z"]
    assert vehicle["I_yf"] == TABLES["grand_king"]["I_yf"]
    assert load_vehicle("grand_king").estimated == ()


def test_estimate_for_a_key_without_a_rule_is_an_error():
    data = {**TABLES["gtr"], "p": "estimate"}
    with pytest.raises(InputError, match=r"x.yaml: key 'p': value 'estimate' cannot be estimated"):
        vehicle_from_mapping(data, source="x.yaml")


def test_a_missing_dimension_is_named_not_guessed_around():
    data = without(TABLES["gtr"], ("I_xf", "m_f"))
    with pytest.raises(InputError, match=r"^x.yaml: missing required key 'm_f': front assembly "
                                         r"mass \(kg\), > 0; the estimates of I_xf need it$"):
        vehicle_from_mapping(data, source="x.yaml")


def test_rules_stay_close_to_the_five_tabled_machines():
    # the factors are medians over these five: each rule's typical (median) error is small,
    # its worst case is the accuracy the report states
    errors = rule_errors(TABLES)
    for key in ("I_xr", "I_yr", "I_zr", "I_xf", "I_yf", "I_zf", "I_wf", "I_wr"):
        relative = np.abs(list(errors[key].values()))
        assert np.median(relative) < 0.4, (key, errors[key])
    assert max(abs(e) for e in errors["l_z"].values()) < 0.1     # m
    assert fill_estimates(TABLES["gtr"]) == (TABLES["gtr"], ())
    assert len({r.key for r in RULES}) == len(RULES)


def test_estimated_key_is_a_calibration_target():
    gtr = load_vehicle("gtr")
    rear = ("I_xr", "I_yr", "I_zr", "I_xzr")
    partial = vehicle_from_mapping(without(TABLES["gtr"], rear, "estimate"))
    speed = 3.6 * np.sqrt(np.linspace(0.05, 0.35, 24) * 9.81 * 30.0)
    cols = synthetic_points(gtr, speed, 30.0, seed=4)
    m = parse_measurement(csv_text(cols), "synthetic.csv", "gtr", "synthetic")
    fit = calibrate(partial, [m], {"C_phi_f": (0.0, 0.2), "I_xr": (5.0, 60.0)})
    assert fit.success and np.isfinite(fit.value).all()


def test_report_vehicle_table_marks_estimated_values(tmp_path):
    from lib.report import inputs

    path = tmp_path / "partial.yaml"
    front = ("I_xf", "I_yf", "I_zf", "l_z")      # a whole tensor: mixed ones may be unphysical
    path.write_text(yaml.safe_dump(without(TABLES["gtr"], front, "estimate")))
    table = inputs.vehicle_tables([("partial", path)])
    marked = {r["symbol"] for r in table["body"] if r["estimated"][0]}
    assert marked == set(front)
    assert all(np.isfinite(r["values"][0]) for r in table["body"] if r["symbol"] in front)


def test_every_estimate_rule_is_cited_in_the_vehicle_schema():
    """The schema a user reads names the rule that fills each estimable key (one source: the
    Rule's formula text), so the two cannot drift apart."""
    import yaml

    from solver.vehicle import SCHEMA_PATH

    props = yaml.safe_load(SCHEMA_PATH.read_text())["properties"]
    for rule in RULES:
        assert props[rule.key]["x-estimate"].startswith(rule.formula + " ("), rule.key
