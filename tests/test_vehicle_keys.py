"""Error messages for partial vehicles (issue 25 part 2): the keys a file writes are checked
before any rule builds on them, so every message names the key the user wrote; the crown
radius t may replace rho; impossible positions are errors and unusual ones warnings, which the
command line prints; the cross-key rules are one vectorised set shared by the loader and the
batch; units and defaults come from the schema."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from solver import InputError, solve, vehicle_from_mapping
from solver.kernel.batch import vehicle_batch
from solver.vehicle import read_vehicle_file
from solver.vehicle.estimates import ESTIMABLE, RULES
from solver.vehicle.keys import nearest_key, vehicle_schema
from solver.vehicle.rules import CODES, sample_problems
from solver.vehicle.rules import RULES as CROSS_RULES

ROOT = Path(__file__).resolve().parents[1]
GTR = yaml.safe_load((ROOT / "config" / "vehicles" / "gtr.yaml").read_text(encoding="utf-8"))
RIDER = ("m_b", "I_xb", "I_yb", "I_zb", "b_b", "h_b", "l_b")
# A spec-sheet vehicle: what a brochure and a tape measure give. The inertias are written
# `estimate`, the front centre of mass (e_f, l_z) is left out, there is no rider block.
SHEET = {k: v for k, v in GTR.items() if k not in RIDER and k not in ("e_f", "l_z")}
SHEET.update({k: "estimate" for k in ESTIMABLE if k not in ("e_f", "l_z")})
# the keys such a file must write: the schema's required ones that no rule estimates
REQUIRED = [k for k in vehicle_schema()["required"] if k not in ESTIMABLE]


def _error(data, source="spec.yaml"):
    with pytest.raises(InputError) as info:
        vehicle_from_mapping(data, source=source)
    message = str(info.value)
    assert message.startswith(f"{source}: ") and "\n" not in message and len(message) < 400
    return info.value, message


def _renamed(data, old, new):
    return {(new if k == old else k): v for k, v in data.items()}


def test_the_spec_sheet_vehicle_loads_with_everything_estimated():
    vehicle = vehicle_from_mapping(SHEET, source="spec.yaml")
    assert {r["key"] for r in vehicle.estimated} == set(ESTIMABLE)
    assert vehicle.warnings == ()
    assert REQUIRED == ["name", "m_f", "m_r", "p", "a_n", "epsilon_deg", "r_f", "r_r", "rho_f",
                        "rho_r", "b_r", "h_r", "b_q", "h_q"]     # the 14 keys of the finding


@pytest.mark.parametrize("key", REQUIRED)
def test_a_dropped_key_is_named(key):
    error, message = _error({k: v for k, v in SHEET.items() if k != key})
    assert error.code == "missing_key" and error.keys[0] == key
    assert f"missing required key '{key}'" in message, message
    if key.startswith("rho_"):      # or its crown radius
        assert f"'t_{key[-1]}'" in message
    # no other key is named as missing
    others = [k for k in REQUIRED if k != key and f"key '{k}'" in message]
    assert not others, message


def test_a_dropped_key_an_estimate_needs_says_so():
    _, message = _error({k: v for k, v in SHEET.items() if k != "h_r"})
    assert message == ("spec.yaml: missing required key 'h_r': rear centre-of-mass height (m), "
                       "> 0; the estimates of I_xr need it")


def _misspellings(key):
    """Without its first underscore (or, a one-letter key, in upper case), and with its last
    two characters swapped."""
    out = [key.replace("_", "", 1) if "_" in key else key.upper()]
    if len(key) > 1:
        out.append(key[:-2] + key[-1] + key[-2])
    return out


@pytest.mark.parametrize("key, wrong", [(k, w) for k in REQUIRED for w in _misspellings(k)])
def test_a_misspelt_key_is_named_with_the_key_it_means(key, wrong):
    error, message = _error(_renamed(SHEET, key, wrong))
    assert error.code == "unknown_key" and error.keys == (wrong,)
    assert f"unknown key '{wrong}' (did you mean '{key}'?)" in message, message


def test_the_finding_hr_names_hr_not_e_f():
    _, message = _error(_renamed(SHEET, "h_r", "hr"))
    assert message == ("spec.yaml: unknown key 'hr' (did you mean 'h_r'?); expected only the "
                       "thesis symbols of the vehicle schema")


@pytest.mark.parametrize("key", REQUIRED)
def test_a_negative_value_is_named_by_its_key(key):
    value = SHEET[key]
    negative = -1 if isinstance(value, str) else -value
    data = {**SHEET, key: negative}
    if key == "a_n":     # a negative normal trail exists: accepted, with a warning
        vehicle = vehicle_from_mapping(data, source="spec.yaml")
        assert vehicle.warnings == (f"spec.yaml: key 'a_n': {negative:g} m is plausible but "
                                    "unusual (usually 0 to 0.25 m)",)
        return
    error, message = _error(data)
    assert error.keys[0] == key and f"key '{key}'" in message, message
    assert f"{negative:g}" in message or str(negative) in message, message


def test_a_negative_mass_names_the_mass_not_a_derived_inertia():
    _, message = _error({**SHEET, "m_f": -0.3})
    assert message == ("spec.yaml: key 'm_f': value -0.3 is not allowed; expected front assembly "
                       "mass (kg), > 0")
    assert "I_wf" not in message


# ------------------------------------------------------------------ crown radius t = r - rho
def test_t_f_alone_is_the_crown_radius_and_solves_bit_for_bit_as_its_rho_f(tmp_path):
    crowns = {"t_f": 0.045, "t_r": 0.0451}
    with_t = dict(GTR)
    for t, value in crowns.items():
        with_t = _renamed(with_t, f"rho_{t[-1]}", t)
        with_t[t] = value
    with_rho = {**GTR, "rho_f": GTR["r_f"] - crowns["t_f"], "rho_r": GTR["r_r"] - crowns["t_r"]}
    paths = []
    for name, data in (("with_t", with_t), ("with_rho", with_rho)):
        path = tmp_path / f"{name}.yaml"
        path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
        paths.append(path)
    (mapping_t, a), (_, b) = (read_vehicle_file(p) for p in paths)
    assert "t_f" in mapping_t and "rho_f" not in mapping_t          # the file as written
    assert list(a.params.items()) == list(b.params.items())          # same keys, order, bits
    assert "t_f" not in a.params and "t_r" not in a.params
    rolls, radii = np.array([[5.0], [15.0], [25.0]]), np.array([30.0, 100.0])
    ta = solve(a, roll_deg=rolls, radius_m=radii).table()
    tb = solve(b, roll_deg=rolls, radius_m=radii).table()
    for field, column in ta.items():
        column, other = np.asarray(column), np.asarray(tb[field])
        if column.dtype.kind == "f":
            assert column.tobytes() == other.tobytes(), field
        else:
            assert list(column) == list(other), field


def test_grand_king_crown_radius_is_usual():
    gk = yaml.safe_load((ROOT / "config/vehicles/grand_king.yaml").read_text(encoding="utf-8"))
    data = _renamed(gk, "rho_f", "t_f")
    data["t_f"] = 0.035
    vehicle = vehicle_from_mapping(data)
    assert vehicle.warnings == () and vehicle["rho_f"] == 0.299 - 0.035


@pytest.mark.parametrize("wheel", ["f", "r"])
def test_rho_and_t_of_one_wheel_both_given_is_one_line_naming_both(wheel):
    error, message = _error({**SHEET, f"t_{wheel}": 0.04})
    assert error.code == "crown_both_given" and error.keys == (f"rho_{wheel}", f"t_{wheel}")
    assert f"keys 'rho_{wheel}' and 't_{wheel}' both given; expected exactly one" in message


@pytest.mark.parametrize("wheel", ["f", "r"])
def test_neither_rho_nor_t_is_one_line_naming_both(wheel):
    _, message = _error({k: v for k, v in SHEET.items() if k != f"rho_{wheel}"})
    assert f"missing required key 'rho_{wheel}' or 't_{wheel}'" in message


@pytest.mark.parametrize("value, words", [
    (0.3, ["key 't_f': value 0.3 is not below r_f = 0.217", "expected 0 <= t_f < r_f"]),
    (-0.04, ["key 't_f': value -0.04 is not allowed", "crown radius"]),
    (45, ["key 't_f': 45 m is outside the plausible range 0 to 0.3 m",
          "did you mean 0.045 m (the value in millimetres)?"]),
])
def test_a_bad_crown_radius_is_named_as_written(value, words):
    data = _renamed(SHEET, "rho_f", "t_f")
    data["t_f"] = value
    error, message = _error(data)
    assert error.keys[0] == "t_f"
    for word in words:
        assert word in message, message


def test_a_spec_sheet_crown_radius_written_as_rho_is_one_warning():
    vehicle = vehicle_from_mapping({**SHEET, "rho_f": 0.05}, source="scooter.yaml")
    assert vehicle.warnings == (
        "scooter.yaml: key 'rho_f': 0.05 m gives the crown radius t_f = r_f - rho_f = 0.167 m, "
        "unusual (usually 0.02 to 0.12 m; rho_f usually 0.1 to 0.45 m); rho_f is the torus "
        "centre-line radius: write a spec sheet's crown radius as t_f",)


def test_the_crown_radius_range_covers_the_fleet():
    usual = vehicle_schema()["properties"]["t_f"]["x-usual"]
    for path in sorted((ROOT / "config" / "vehicles").glob("*.yaml")):
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        for w in ("f", "r"):
            assert usual[0] <= data[f"r_{w}"] - data[f"rho_{w}"] <= usual[1], (path.stem, w)


# ------------------------------------------------------------------ positions
@pytest.mark.parametrize("change, code, words", [
    ({"b_r": -0.05}, "rear_com_behind_rear_contact",
     ["key 'b_r': value -0.05 puts the rear centre of mass behind the rear contact point",
      "expected 0 <= b_r <= p = 1.26"]),
    ({"b_r": 1.3}, "rear_com_ahead_of_front_contact",
     ["key 'b_r': value 1.3 puts the rear centre of mass ahead of the front contact point"]),
    ({"l_z": 1.4}, "front_com_below_ground",
     ["keys 'h_q', 'l_z', 'e_f': the front centre of mass is at height", "not above the ground"]),
    ({"b_b": -0.1}, "rider_com_behind_rear_axle",
     ["key 'b_b': value -0.1 puts the rider's centre of mass behind the rear axle"]),
    ({"b_b": 1.5}, "rider_com_ahead_of_front_contact", ["key 'b_b': value 1.5"]),
    ({"h_b": 2.4}, "frame_com_below_ground",
     ["the rear assembly without the rider would have its centre of mass at height"]),
    ({"m_b": 170.0}, "rider_mass_not_below_rear", ["key 'm_b': value 170.0 is not below m_r"]),
])
def test_an_impossible_position_is_an_error_naming_its_key(change, code, words):
    error, message = _error({**GTR, **change}, source="gtr.yaml")
    assert error.code == code and error.code in CODES
    for word in words:
        assert word in message, message


def test_an_estimated_key_in_a_message_is_marked_estimated():
    # a front centre of mass so low on the axis that even the estimated e_f cannot lift it
    _, message = _error({**SHEET, "l_z": 1.45})
    assert "'e_f' (estimated)" in message and "'l_z'," in message


def test_q_below_the_front_axle_is_a_warning():
    vehicle = vehicle_from_mapping({**GTR, "h_q": 0.2, "l_z": 0.05}, source="gtr.yaml")
    assert any("key 'h_q': 0.2 m is below the front axle" in w for w in vehicle.warnings)


def test_every_cross_rule_has_a_unique_code_and_reads_only_its_keys():
    """A rule reads nothing but its declared keys (and the flags), so the batch can skip the
    rules whose keys it does not vary."""
    assert len({(r.code, r.keys) for r in CROSS_RULES}) == len(CROSS_RULES)
    assert set(CODES) == {r.code for r in CROSS_RULES}
    base = read_vehicle_file(ROOT / "config" / "vehicles" / "grand_king.yaml")[1].params

    class Only(dict):
        def __getitem__(self, key):
            assert key in allowed, (rule.code, key)
            return super().__getitem__(key)

    for rule in CROSS_RULES:
        allowed = {*rule.keys, "p", "a_n", "epsilon_deg"}
        rule.broken(Only(base), {})


# ------------------------------------------------------------------ one rule set, two users
def test_the_batch_and_the_loader_reject_the_same_samples_for_the_same_rule():
    rng = np.random.default_rng(2025)
    n = 300
    # inside the plausible ranges (the loader's alone), across the rules' edges
    keys = {"b_r": (-0.03, 1.3), "p": (1.15, 1.4), "l_z": (0.2, 1.15), "e_f": (-0.1, 0.1),
            "h_q": (0.75, 1.0), "rho_f": (0.16, 0.219), "I_zr": (10.0, 60.0), "I_xzr": (-5, 5),
            "I_yf": (1.2, 1.62), "b_b": (-0.03, 1.3), "h_b": (0.8, 1.6), "m_b": (40.0, 100.0)}
    values = {k: rng.uniform(low, high, n) for k, (low, high) in keys.items()}
    base = vehicle_from_mapping(GTR, source="gtr.yaml")
    batch = vehicle_batch(base, **values)
    assert 0.2 < batch.physical.mean() < 0.8          # both kinds well represented
    assert len({r.split(" ")[0] for r in batch.reasons}) >= 8
    for i in range(n):
        data = {**GTR, **{k: float(v[i]) for k, v in values.items()}}
        try:
            vehicle_from_mapping(data, source="gtr.yaml")
            code = None
        except InputError as error:
            code = error.code
        reason = batch.reasons[i]
        assert (code is None) == (reason == ""), (i, code, reason)
        if code is not None:
            assert reason.split(" ")[0] == code, (i, code, reason)


def test_sample_problems_name_code_and_keys():
    base = vehicle_from_mapping(GTR).params
    params = {**base, "b_r": np.array([0.4, -0.1, 2.0, np.nan])}
    found = {reason: list(mask) for reason, mask in sample_problems(params) if mask.any()}
    assert found == {"out_of_schema_range (b_r)": [False, False, False, True],
                     "rear_com_behind_rear_contact (b_r)": [False, True, False, False],
                     "rear_com_ahead_of_front_contact (b_r, p)": [False, False, True, False],
                     "com_outside_wheelbase (m_f, m_r, b_r, p, a_n, epsilon_deg, h_q, l_z, e_f)":
                         [False, True, True, True]}


# ------------------------------------------------------------------ warnings reach the user
def test_the_cli_prints_each_vehicle_warning_on_stderr(tmp_path):
    path = tmp_path / "scooter.yaml"
    path.write_text(yaml.safe_dump({**GTR, "rho_f": 0.05}, sort_keys=False), encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "solver", "state", str(path), "--roll", "15",
                           "--radius", "30"], capture_output=True, text=True, cwd=ROOT,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["roll_deg"] == 15.0
    lines = proc.stderr.splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith(f"warning: {path}: key 'rho_f': 0.05 m gives the crown radius "
                               "t_f = r_f - rho_f = 0.167 m, unusual (usually 0.02 to 0.12 m")
    quiet = subprocess.run([sys.executable, "-m", "solver", "state", "gtr", "--roll", "15",
                            "--radius", "30"], capture_output=True, text=True, cwd=ROOT,
                           timeout=120)
    assert quiet.returncode == 0 and quiet.stderr == ""


# ------------------------------------------------------------------ the schema, the one source
def test_defaults_and_units_are_the_schema_s():
    from solver import vehicle

    props = vehicle_schema()["properties"]
    for key, value in vehicle.TYRE_DEFAULTS.items():
        assert props[key]["x-group"] == "tyre" and props[key]["default"] == value
        assert isinstance(value, float), key
    assert vehicle.OTHER_DEFAULTS == {"I_xzf": 0.0, "accept_triangle_violation": False,
                                      "rider_in_rear": "stated"}
    assert vehicle.RIDER_KEYS == RIDER
    units = vehicle.UNITS
    for key, prop in props.items():
        if prop.get("type") in ("string", "boolean") or "enum" in prop:
            continue
        assert prop.get("x-kind") in units, key       # every number has a unit, maybe ''
    assert units["inertia"] == "kg m^2" and units["per_radian"] == "1/rad"
    vehicle.TYRE_DEFAULTS["d1_f"] = -1.0              # a copy: the schema stays as it is
    assert vehicle.TYRE_DEFAULTS["d1_f"] == 14.0


def test_importing_the_solver_reads_no_schema():
    code = ("import solver, solver.vehicle, solver.kernel.batch, solver.vehicle.keys as k; "
            "print(k.vehicle_schema.cache_info().currsize)")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    assert done.stdout.strip() == "0"


def test_each_estimate_rule_declares_the_keys_it_reads():
    base = read_vehicle_file(ROOT / "config" / "vehicles" / "gtr.yaml")[1].params
    class Recording(dict):
        def __getitem__(self, key):
            self.read.add(key)
            return super().__getitem__(key)

    for rule in RULES:
        params = Recording(base)
        params.read = set()
        rule.value(params)
        assert params.read == set(rule.needs), rule.key


@pytest.mark.parametrize("wrong, meant", [("hr", "h_r"), ("mf_", "m_f"), ("M_f", "m_f"),
                                          ("nmae", "name"), ("Ixzr", "I_xzr"), ("rhor", "rho_r"),
                                          ("epsilon", "epsilon_deg"), ("tf", "t_f"),
                                          ("mass", None)])
def test_nearest_key(wrong, meant):
    assert nearest_key(wrong) == meant
