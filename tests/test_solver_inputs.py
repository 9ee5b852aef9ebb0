"""Bad input is rejected with one clear line naming file, key, value and expectation."""

import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import solver_cli

from solver import InputError, load_vehicle, vehicle_from_mapping
from solver.vehicle.variants import build_variant

ROOT = Path(__file__).resolve().parents[1]
GOOD = yaml.safe_load((ROOT / "config" / "vehicles" / "grand_king.yaml").read_text())


def _write(tmp_path, data, name="bad.yaml"):
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data), encoding="utf-8")
    return path


def _edited(**changes):
    data = dict(GOOD)
    for key, value in changes.items():
        if value is _DROP:
            data.pop(key)
        else:
            data[key] = value
    return data


_DROP = object()

BAD_VEHICLES = {
    "missing key": (_edited(p=_DROP), ["missing required key 'p'", "wheelbase"]),
    "unknown key": (_edited(m_ff=1.0), ["unknown key 'm_ff'"]),
    "typo in case": (_edited(M_f=1.0), ["unknown key 'M_f'", "did you mean 'm_f'"]),
    "string": (_edited(m_f="heavy"), ["key 'm_f'", "'heavy'", "front assembly mass"]),
    "null": (_edited(h_r=None), ["key 'h_r'", "None", "> 0"]),
    "list": (_edited(I_xr=[1, 2]), ["key 'I_xr'", "[1, 2]", "> 0"]),
    "nan": (_edited(r_f=float("nan")), ["key 'r_f'", "nan", "not finite"]),
    "inf": (_edited(I_zr=float("inf")), ["key 'I_zr'", "inf", "not finite"]),
    "zero mass": (_edited(m_r=0.0), ["key 'm_r'", "0.0", "> 0"]),
    "negative mass": (_edited(m_f=-3.0), ["key 'm_f'", "-3.0", "> 0"]),
    "negative inertia": (_edited(I_yr=-1.0), ["key 'I_yr'", "-1.0", "> 0"]),
    "triangle": (_edited(I_xr=10.0, I_yr=30.0, I_zr=10.0, I_xzr=0.0,
                         I_yf=1.8, accept_triangle_violation=_DROP),
                 ["I_xr, I_yr, I_zr", "10, 10, 30 kg m^2 violate the triangle inequality"]),
    "rear triangle even with the key": (
        _edited(I_xr=1.0, I_yr=1.0, I_zr=50.0, I_xzr=0.0),
        ["I_xr, I_yr, I_zr", "rear inertia", "1, 1, 50 kg m^2 violate the triangle inequality"]),
    "front triangle beyond the tolerance": (
        _edited(I_xf=1.0, I_yf=2.0, I_zf=0.5),
        ["I_xf, I_yf, I_zf", "by 25.0% of the largest moment", "the 10% accept_triangle"]),
    "not positive definite": (_edited(I_xr=1.0, I_yr=30.0, I_zr=1.0, I_xzr=5.0),
                              ["I_xr, I_yr, I_zr", "not positive definite"]),
    "negative crown": (_edited(rho_f=0.4), ["key 'rho_f'", "0.4", "exceeds r_f", "crown"]),
    "caster 90": (_edited(epsilon_deg=90), ["key 'epsilon_deg'", "90", "< 90"]),
    "caster negative": (_edited(epsilon_deg=-5), ["key 'epsilon_deg'", "-5", "0 <= caster"]),
    "wheelbase zero": (_edited(p=0), ["key 'p'", "0", "wheelbase"]),
    "h_q zero": (_edited(h_q=0.0), ["key 'h_q'", "0.0", "> 0"]),
    "h_r negative": (_edited(h_r=-0.7), ["key 'h_r'", "-0.7", "> 0"]),
    "rider incomplete": (_edited(h_b=_DROP), ["rider block incomplete", "'h_b'"]),
    "boolean": (_edited(m_f=True), ["key 'm_f'", "True", "boolean"]),
    "not a mapping": ("- 1\n- 2\n", ["expected a mapping"]),
}


@pytest.mark.parametrize("case", sorted(BAD_VEHICLES))
def test_bad_vehicle_file_is_rejected_clearly(tmp_path, case):
    data, fragments = BAD_VEHICLES[case]
    path = _write(tmp_path, data)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    message = str(info.value)
    assert str(path) in message
    assert "\n" not in message
    for fragment in fragments:
        assert fragment in message, (fragment, message)


@pytest.mark.parametrize("violation, accepted", [(0.039, True), (0.079, True), (0.099, True),
                                                 (0.101, False), (0.3, False)])
def test_triangle_exemption_covers_front_violations_up_to_ten_per_cent(violation, accepted):
    # principal moments a, b, c = a + b + violation * c with the published-data key
    a, b = 1.5, 0.4
    c = (a + b) / (1 - violation)
    data = _edited(I_xf=a, I_zf=b, I_yf=c)
    if accepted:
        assert vehicle_from_mapping(data)["I_yf"] == c
        with pytest.raises(InputError, match="front inertia is unphysical"):
            vehicle_from_mapping(_edited(I_xf=a, I_zf=b, I_yf=c, accept_triangle_violation=_DROP))
    else:
        with pytest.raises(InputError, match=f"by {violation:.1%} of the largest moment"):
            vehicle_from_mapping(data)


def test_yaml_syntax_error_names_the_line(tmp_path):
    text = (ROOT / "config" / "vehicles" / "grand_king.yaml").read_text()
    broken = text.replace("m_r: 155.885", "m_r: [155.885", 1)
    path = _write(tmp_path, broken)
    with pytest.raises(InputError, match=r"YAML syntax error at line \d+, column \d+"):
        load_vehicle(path)


def test_unsafe_file_id_is_rejected(tmp_path):
    path = _write(tmp_path, dict(GOOD), name="bad id;rm.yaml")
    with pytest.raises(InputError, match="unsafe in a path"):
        load_vehicle(path)


def test_unknown_vehicle_id_lists_the_known_ones():
    with pytest.raises(InputError, match="no file nope.yaml.*grand_king"):
        load_vehicle("nope")


def test_unphysical_derived_bodies_are_rejected():
    choinori = load_vehicle("choinori")
    with pytest.raises(InputError, match="removing the rider leaves an unphysical rear assembly"):
        build_variant(choinori, {"kind": "empty", "inertia_fallback": "error"})
    fallback = build_variant(choinori, {"kind": "empty"})
    assert fallback.notes and "mass ratio" in fallback.notes[0]
    assert fallback.approximate and fallback.approximations == ("rear_inertia_scaled",)
    assert not choinori.approximate
    gk = load_vehicle("grand_king")
    too_much = {"kind": "bodies", "remove": [{"name": "engine", "mass": 200.0, "x": 0.4, "z": 0.4}]}
    with pytest.raises(InputError, match="mass .* is not positive"):
        build_variant(gk, too_much)
    underground = {"kind": "bodies", "remove": [{"name": "top box", "mass": 60.0, "x": 0.3,
                                                 "z": 2.2}]}
    with pytest.raises(InputError, match="not above the ground"):
        build_variant(gk, underground)


def test_bad_perturbations_are_rejected():
    gk = load_vehicle("grand_king")
    with pytest.raises(InputError, match="perturbation parameter 'wheelbase'"):
        build_variant(gk, {"kind": "perturb", "parameter": "wheelbase", "factor": 1.2})
    with pytest.raises(InputError, match="factor 0 .*expected a number > 0"):
        build_variant(gk, {"kind": "perturb", "parameter": "p", "factor": 0})


def run_cli(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "solver", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


BAD_CLI = {
    "roll 90": (["state", "grand_king", "--roll", "90", "--radius", "30"],
                "--roll 90: expected < 90"),
    "roll nan": (["state", "grand_king", "--roll", "nan", "--radius", "30"],
                 "expected a finite"),
    "radius 0": (["state", "grand_king", "--roll", "10", "--radius", "0"],
                 "--radius 0: expected > 0"),
    "radius text": (["state", "grand_king", "--roll", "10", "--radius", "far"],
                    "expected a number"),
    "speed negative": (["state", "grand_king", "--speed", "-5", "--radius", "30"], "expected > 0"),
    "missing pair": (["state", "grand_king", "--roll", "10"], "give exactly one of"),
    "unknown vehicle": (["state", "nope", "--roll", "10", "--radius", "30"], "no file nope.yaml"),
    "map inverted": (["map", "grand_king", "--roll", "0:30:-0.5", "--out", "OUT"],
                     "empty or inverted grid"),
    "map roll 95": (["map", "grand_king", "--roll", "0:95:5", "--out", "OUT"], "expected < 90"),
    "map radius 0": (["map", "grand_king", "--radius", "0:300:5", "--out", "OUT"], "expected > 0"),
    "map radius nan": (["map", "grand_king", "--radius", "nan", "--out", "OUT"], "finite"),
    "map no folder": (["map", "grand_king", "--out", "NOFOLDER/x.csv"], "does not exist"),
}


@pytest.mark.parametrize("case", sorted(BAD_CLI))
def test_cli_rejects_bad_input(tmp_path, case):
    args, fragment = BAD_CLI[case]
    out = tmp_path / "out.csv"
    args = [str(out) if a == "OUT" else str(tmp_path / "missing" / "x.csv")
            if a == "NOFOLDER/x.csv" else a for a in args]
    proc = solver_cli(*args)
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    assert fragment in lines[0], lines[0]
    assert not out.exists()


def test_cli_unwritable_out_leaves_nothing_behind(tmp_path):
    # (the tests run as root in CI, so permission bits cannot make a path unwritable)
    taken = tmp_path / "taken"
    taken.mkdir()
    (taken / "keep.txt").write_text("previous result\n")
    proc = run_cli("map", "grand_king", "--roll", "0:2:1", "--radius", "5:10:5",
                   "--out", str(taken))
    assert proc.returncode == 2 and "cannot write" in proc.stderr, proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["taken"]
    assert (taken / "keep.txt").read_text() == "previous result\n"
    a_file = tmp_path / "plain.txt"
    a_file.write_text("x")
    proc = run_cli("map", "grand_king", "--out", str(a_file / "x.csv"))
    assert proc.returncode == 2 and "is not a folder" in proc.stderr, proc.stderr


def test_cli_state_and_map_work(tmp_path):
    proc = run_cli("state", "grand_king", "--roll", "15", "--radius", "30")
    assert proc.returncode == 0, proc.stderr
    import json
    state = json.loads(proc.stdout)
    for key in ("valid", "invalid_reason", "converged", "residual", "region", "roll_deg",
                "radius_m", "speed_kmh", "speed_mps", "yaw_rate", "steer_deg",
                "kinematic_steer_deg", "front_camber_deg", "slip_front_deg", "slip_rear_deg",
                "steering_ratio", "steering_torque", "torque_parts", "forces", "points",
                "masses"):
        assert key in state
    assert set(state["torque_parts"]) == {"gravity", "centripetal", "normal", "lateral",
                                          "longitudinal", "tyre_moment", "gyroscopic",
                                          "aerodynamic", "acceleration"}
    assert state["roll_deg"] == 15.0 and state["converged"] and state["valid"]
    out = tmp_path / "m.csv"
    proc = run_cli("map", "grand_king", "--roll", "0:10:5", "--radius", "10:30:10",
                   "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    rows = out.read_text().splitlines()
    assert len(rows) == 1 + 3 * 3
    assert rows[0].startswith("roll_deg,radius_m,speed_kmh")
