"""Air and longitudinal acceleration (issue 14): every check recomputes the quantity from the
returned forces and points with written-out formulas, never with the solver's helpers."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from solver import InputError, Vehicle, load_vehicle, solve, vehicle_from_mapping
from solver.kernel.newton import TOLERANCE
from solver.states import REASONS

ROOT = Path(__file__).resolve().parents[1]
G = 9.81            # literal: an independent reference, not the solver's constant
RHO = 1.2
# a stated drag area and pressure centre (the aero study's values are in config/config.yaml)
AERO = {"CxA": 0.45, "CzA": 0.08, "b_a": 0.5, "h_a": 0.85}


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


@pytest.fixture(scope="module")
def gk_air(gk):
    return vehicle_from_mapping({**_file_keys(gk), **AERO}, source="gk_air")


def _file_keys(vehicle):
    import yaml
    with open(vehicle.source, encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def _mass(vehicle):
    return vehicle.params["m_f"] + vehicle.rear.mass


# ------------------------------------------------------------------ aero off
# states_off.json holds the states of the solver before issue 14, made on another machine.
# numpy's vectorised sin/cos/arctan take different code paths by CPU (AVX-512 or not) and libm,
# a few ulps apart; a Newton solve carries those ulps into its last step, so the same converged
# state differs between machines by round-off times the Jacobian's conditioning: measured at most
# 4.3e-12 relative (field residual excluded) between this file and the AVX-512 and AVX2 code
# paths of one machine. STORED_RTOL leaves a margin of 20 over that and is still six orders below
# what any change of a term of the balances moves (1e-6 and up). The residual itself is round-off
# noise (it differs by per cent between code paths), so it is checked against the tolerance the
# solve was asked for, not against the stored number. Bit-identity is asserted only between two
# computations in this process (keys absent against keys written as zero).
STORED_RTOL = 1e-10
REFERENCE = json.loads((Path(__file__).with_name("quasi_steady") / "states_off.json")
                       .read_text(encoding="utf-8"))
import importlib.util  # noqa: E402

_spec = importlib.util.spec_from_file_location(
    "make_states_off", Path(__file__).with_name("quasi_steady") / "make_states_off.py")
make_states_off = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(make_states_off)


def _reference_cases():
    return [pytest.param(i, id=f"{s['vehicle']}-{s['options']}-{s['case']}")
            for i, s in enumerate(REFERENCE["states"])]


def _stored(text):
    """A stored cell: a float's repr (nan and inf included), a bool, or a label."""
    try:
        return float(text)
    except ValueError:
        return {"True": True, "False": False, "None": None}.get(text, text.strip("'"))


def _off_states(case, explicit):
    params = dict(REFERENCE["vehicles"][case["vehicle"]])
    if explicit:
        params.update(CxA=0.0, CzA=0.0, b_a=0.5, h_a=0.9)
    vehicle = Vehicle(params=params, source="reference")
    extra = {"accel_mps2": 0.0} if explicit else {}
    return solve(vehicle, **make_states_off.CASES[case["case"]],
                 **make_states_off.OPTIONS[case["options"]], **extra).table()


def _cells(table, key):
    return [x.item() if hasattr(x, "item") else x for x in table[key]]


@pytest.mark.golden
@pytest.mark.parametrize("index", _reference_cases())
def test_without_air_and_acceleration_matches_the_stored_states(index):
    """With no air and a_x = 0, every state equals the stored state of the solver before issue
    14: labels and flags exactly, floats to STORED_RTOL of the field's largest value in the case,
    the residual within the solve's tolerance."""
    case = REFERENCE["states"][index]
    table = _off_states(case, explicit=False)
    for key in REFERENCE["fields"]:
        want = [_stored(text) for text in case["values"][key]]
        got = _cells(table, key)
        assert len(got) == len(want), key
        if not all(isinstance(w, float) for w in want):
            assert [repr(g) for g in got] == case["values"][key], key
            continue
        want = np.array(want)
        got = np.array(got, dtype=float)
        np.testing.assert_array_equal(np.isfinite(got), np.isfinite(want), err_msg=key)
        finite = np.isfinite(want)
        if key == "residual":
            assert np.all((got[finite] <= TOLERANCE) == (want[finite] <= TOLERANCE)), key
            continue
        scale = np.max(np.abs(want[finite]), initial=0.0)
        np.testing.assert_allclose(got[finite], want[finite], rtol=0,
                                   atol=STORED_RTOL * scale, err_msg=key)
        np.testing.assert_array_equal(got[~finite], want[~finite], err_msg=key)


@pytest.mark.parametrize("index", _reference_cases())
def test_air_and_acceleration_written_as_zero_bit_identical(index):
    """CxA = CzA = 0 written with a pressure centre and a_x = 0 given: every field of every state
    is the same float, bit for bit, as with the keys absent, both computed here."""
    case = REFERENCE["states"][index]
    absent = _off_states(case, explicit=False)
    zero = _off_states(case, explicit=True)
    for key in REFERENCE["fields"]:
        assert [repr(x) for x in _cells(zero, key)] == [repr(x) for x in _cells(absent, key)], key
    for key in ("tau_aerodynamic", "tau_acceleration", "drag_N", "lift_N", "accel_mps2"):
        assert np.all(np.asarray(zero[key]) == 0.0), key


def test_whipple_limit_unchanged():
    """The Whipple benchmark bicycle with no air and a_x = 0: identical states, and the
    free-rolling no-drive property (S_r = 0) of tests/test_whipple_benchmark.py still holds."""
    bike = load_vehicle(ROOT / "tests" / "data" / "whipple_benchmark.yaml")
    given = dict(roll_deg=[0.2, 5.0, 30.0], steer_deg=[0.5, 2.0, 8.0], tyres="rigid",
                 phi10_deg=90.0)
    plain = solve(bike, **given).table()
    zero = solve(bike.with_params(CxA=0.0, CzA=0.0), accel_mps2=0.0, **given).table()
    for key, value in plain.items():
        assert [repr(x) for x in value] == [repr(x) for x in zero[key]], key
    assert np.all(np.abs(plain["S_r"]) <= 1e-8 * 94 * G)


# ------------------------------------------------------------------ air
def _aero_states(vehicle):
    speeds = np.array([30.0, 60.0, 90.0, 120.0])[:, None]
    radii = np.array([40.0, 100.0, 300.0])[None, :]
    return solve(vehicle, speed_kmh=speeds, radius_m=radii, phi10_deg=90.0)


def test_force_balance_with_air_in_every_state(gk_air):
    """The x, y, z force balances recomputed from the returned forces and points, with drag
    -1/2 rho CxA |v| v and lift 1/2 rho CzA |v|^2 (up) at the pressure centre A, v = psi x r_A:
    to 1e-9 of the largest force term. The balances are solved exactly at any iterate, so the
    states that did not converge (too fast for the radius) are checked too."""
    st = _aero_states(gk_air)
    m_f, m_r = gk_air.params["m_f"], gk_air.rear.mass
    checked = 0
    for i in range(st.fields["valid"].size):
        r = st.record(i)
        if not np.isfinite(r["yaw_rate"]):
            continue
        psi = r["yaw_rate"]
        pts = {k: np.array(v) for k, v in r["points"].items()}
        v_a = psi * np.array([-pts["A"][1], pts["A"][0], 0.0])
        speed = np.linalg.norm(v_a)
        drag = -0.5 * RHO * AERO["CxA"] * speed * v_a
        lift = np.array([0.0, 0.0, -0.5 * RHO * AERO["CzA"] * speed**2])
        D = math.radians(r["kinematic_steer_deg"])
        tyres = (r["S_f"] * np.array([math.cos(D), math.sin(D), 0.0])
                 + r["F_f"] * np.array([-math.sin(D), math.cos(D), 0.0])
                 + np.array([r["S_r"], r["F_r"], r["N_f"] + r["N_r"]]))
        weight = np.array([0.0, 0.0, (m_f + m_r) * G])
        # m a = sum F, a = psi^2 times minus the in-plane position (rotation about the vertical)
        inertia = -psi**2 * (m_r * pts["G_r"] + m_f * pts["G_f"]) * np.array([1.0, 1.0, 0.0])
        terms = [tyres, drag, lift, weight, inertia]
        scale = max(np.max(np.abs(t)) for t in terms)
        assert np.max(np.abs(tyres + drag + lift + weight - inertia)) <= 1e-9 * scale
        assert r["drag_N"] == pytest.approx(np.linalg.norm(drag), rel=1e-12)
        assert r["lift_N"] == pytest.approx(-lift[2], rel=1e-12)
        assert np.linalg.norm(drag) > 0.1
        checked += 1
    assert checked == st.fields["valid"].size - 0 and np.sum(st.fields["converged"]) >= 8


def test_drive_force_is_drag_plus_rolling_resistance_when_straight(gk_air):
    """On a nearly straight path the drive force is drag plus rolling resistance. In a turn S_r
    also balances the turn's own x terms (F_f sin Delta, the centripetal x terms), of the order
    of the lateral force times p / R: at R = 10 km they are below 1e-3 of S_r (the exact x
    balance, to 1e-9, is in the test above; the solver does not converge at R >~ 100 km,
    where the identity would reach 1e-9). The air also takes load off the wheels (lift) and
    moves load to the rear (drag above the ground)."""
    given = dict(speed_kmh=100.0, radius_m=1e4, phi10_deg=90.0)
    r = solve(gk_air, **given).record(0)
    plain = solve(gk_air.with_params(CxA=0.0, CzA=0.0), **given).record(0)
    assert r["converged"] and plain["converged"]
    D = math.radians(r["kinematic_steer_deg"])
    m = _mass(gk_air)
    x_g = (gk_air.params["m_f"] * r["points"]["G_f"][0]
           + gk_air.rear.mass * r["points"]["G_r"][0])      # about C: R sin(lambda_r) + ...
    turn = (abs(r["F_f"] * math.sin(D)) + r["yaw_rate"]**2 * abs(x_g)
            + abs(r["S_f"]) * (1 - math.cos(D)))
    assert turn < 1e-3 * r["S_r"]
    v = 100 / 3.6
    drag = 0.5 * RHO * AERO["CxA"] * v**2
    assert r["drag_N"] == pytest.approx(drag, rel=1e-5)   # |v_A| = V but for A leaning in
    rolling = gk_air.params["mu_f"] * -r["N_f"]
    assert abs(r["S_r"] - (r["drag_N"] + rolling)) <= turn
    assert abs(plain["S_r"] - gk_air.params["mu_f"] * -plain["N_f"]) <= turn
    lift = 0.5 * RHO * AERO["CzA"] * v**2
    assert r["lift_N"] == pytest.approx(lift, rel=1e-5)
    assert r["N_f"] + r["N_r"] == pytest.approx(-m * G + r["lift_N"], rel=1e-9)
    # drag at h_a above the ground pitches load to the rear: N_r more negative than without air
    # beyond what lift takes off it, N_f less loaded
    assert r["N_f"] > plain["N_f"]
    assert r["N_r"] < plain["N_r"] + lift


def test_air_changes_the_torque_and_roll_at_speed(gk, gk_air):
    at = dict(speed_kmh=80.0, radius_m=100.0, phi10_deg=90.0)
    base, air = solve(gk, **at).record(0), solve(gk_air, **at).record(0)
    assert base["converged"] and air["converged"]
    assert air["steering_torque"] != pytest.approx(base["steering_torque"], abs=1e-3)
    assert air["tau_aerodynamic"] == 0.0          # all on the rear frame by default
    front = gk_air.with_params(aero_front_share=0.3)
    share = solve(front, **at).record(0)
    assert share["tau_aerodynamic"] != 0.0
    assert sum(share["torque_parts"].values()) == pytest.approx(share["steering_torque"],
                                                                rel=1e-12)


# ------------------------------------------------------------------ acceleration
def _rigid_vehicle(gk):
    """Grand King with rigid tyres' leftovers removed: no rolling-resistance offset f_w (its
    pitch moment moves with the loads) and no rolling resistance."""
    return gk.with_params(f_w_f=0.0, f_w_r=0.0, mu_f=0.0)


@pytest.mark.parametrize("accel", [-4.0, -1.0, 0.5, 2.0])
def test_load_transfer_is_m_a_h_over_p(gk, accel):
    """Zero roll, rigid tyres, no air: N_f and N_r move by m a_x h_G / p (h_G the combined
    centre of mass height from the returned points), to 1e-6 relative; braking loads the front."""
    bike = _rigid_vehicle(gk)
    given = dict(roll_deg=0.0, radius_m=1e4, tyres="rigid", phi10_deg=90.0)
    base = solve(bike, **given).record(0)
    moved = solve(bike, accel_mps2=accel, **given).record(0)
    assert base["converged"] and moved["converged"]
    m_f, m_r = bike.params["m_f"], bike.rear.mass
    z = (m_f * moved["points"]["G_f"][2] + m_r * moved["points"]["G_r"][2]) / (m_f + m_r)
    transfer = (m_f + m_r) * accel * -z / bike.params["p"]
    assert moved["N_f"] - base["N_f"] == pytest.approx(transfer, rel=1e-6)
    assert moved["N_r"] - base["N_r"] == pytest.approx(-transfer, rel=1e-6)
    assert (moved["N_f"] < base["N_f"]) == (accel < 0)       # N < 0: more negative = loaded


def test_braking_loads_the_front_and_splits_the_force(gk):
    given = dict(roll_deg=15.0, radius_m=50.0)
    base = solve(gk, **given).record(0)
    brake = solve(gk, accel_mps2=-3.0, **given).record(0)
    drive = solve(gk, accel_mps2=1.5, **given).record(0)
    assert base["valid"] and brake["valid"] and drive["valid"]
    assert brake["N_f"] < base["N_f"] < drive["N_f"]
    assert brake["N_r"] > base["N_r"] > drive["N_r"]
    b = gk.params.get("brake_front_fraction", 0.7)
    net_front = brake["S_f"] - gk.params["mu_f"] * brake["N_f"]
    assert net_front / (net_front + brake["S_r"]) == pytest.approx(b, rel=1e-12)
    assert drive["S_f"] == pytest.approx(gk.params["mu_f"] * drive["N_f"], rel=1e-12)
    assert drive["S_r"] > base["S_r"] > 0
    # -m_f a_x at G_f lies nearly in the plane of the steering axis and G_f (it has an arm only
    # through steer and roll), so the torque changes through the loads, not through that part
    for r in (brake, drive):
        change = {p: abs(v - base["torque_parts"][p]) for p, v in r["torque_parts"].items()}
        assert change["acceleration"] < 0.05 * max(change["normal"], change["lateral"])
    for r in (brake, drive):
        assert sum(r["torque_parts"].values()) == pytest.approx(r["steering_torque"], rel=1e-12)


def test_longitudinal_force_balance_with_acceleration(gk):
    """The x force balance with the d'Alembert force -m a_x: S_f cos D - F_f sin D + S_r
    - m a_x = -psi^2 sum m x_G (zero roll keeps the inertial x terms small but they are in)."""
    for accel in (-3.0, 1.5):
        r = solve(gk, roll_deg=20.0, radius_m=40.0, accel_mps2=accel).record(0)
        D = math.radians(r["kinematic_steer_deg"])
        m_f, m_r = gk.params["m_f"], gk.rear.mass
        lhs = r["S_f"] * math.cos(D) - r["F_f"] * math.sin(D) + r["S_r"] - (m_f + m_r) * accel
        inertia = -r["yaw_rate"]**2 * (m_r * r["points"]["G_r"][0] + m_f * r["points"]["G_f"][0])
        assert lhs == pytest.approx(inertia, abs=1e-9 * (m_f + m_r) * G)


def test_hard_braking_in_a_turn_is_invalid_friction(gk):
    r = solve(gk, roll_deg=25.0, radius_m=30.0, accel_mps2=-9.0).record(0)
    assert not r["valid"] and r["invalid_reason"] == "friction"
    assert REASONS.index("friction") < REASONS.index("tyre_saturated")


def test_phi10_is_the_constant_speed_limit(gk):
    states = solve(gk, roll_deg=[10.0, 15.0], radius_m=30.0, accel_mps2=-2.0)
    assert set(states.fields["region"]) <= {"I", "II", "III", "IV", "I'", "I''"}
    np.testing.assert_array_equal(states.fields["accel_mps2"], [-2.0, -2.0])


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize(("change", "words"), [
    ({"CxA": -0.1}, ["'CxA'", "-0.1", ">= 0"]),
    ({"CzA": -0.05}, ["'CzA'", "-0.05", ">= 0"]),
    ({"h_a": -0.2}, ["'h_a'", "-0.2", "not below the ground"]),
    ({"brake_front_fraction": 1.5}, ["'brake_front_fraction'", "1.5", "0-1"]),
])
def test_bad_aero_keys_give_one_line(gk, change, words):
    with pytest.raises(InputError) as err:
        vehicle_from_mapping({**_file_keys(gk), **AERO, **change}, source="bad.yaml")
    text = str(err.value)
    assert "\n" not in text and text.startswith("bad.yaml")
    for word in words:
        assert word in text


def test_drag_without_pressure_centre_is_one_line(gk):
    with pytest.raises(InputError, match=r"^bad.yaml: key 'CxA': .*'b_a' missing"):
        vehicle_from_mapping({**_file_keys(gk), "CxA": 0.4}, source="bad.yaml")


@pytest.mark.parametrize("accel", [-12.0, 13.0, float("nan")])
def test_accel_beyond_friction_is_one_line_value_error(gk, accel):
    with pytest.raises(ValueError) as err:
        solve(gk, roll_deg=10.0, radius_m=30.0, accel_mps2=accel)
    assert "\n" not in str(err.value) and "accel_mps2" in str(err.value)


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "solver", *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=120)


def test_cli_accel_and_bad_accel(tmp_path):
    proc = run_cli("state", "grand_king", "--roll", "15", "--radius", "50", "--accel=-3")
    assert proc.returncode == 0, proc.stderr
    state = json.loads(proc.stdout)
    api = solve(load_vehicle("grand_king"), roll_deg=15.0, radius_m=50.0,
                accel_mps2=-3.0).record(0)
    assert state["accel_mps2"] == -3.0 and state["options"]["accel_mps2"] == -3.0
    assert state["torque_parts"] == api["torque_parts"]
    assert set(state["torque_parts"]) >= {"aerodynamic", "acceleration"}
    proc = run_cli("state", "grand_king", "--roll", "15", "--radius", "50", "--accel=-30")
    assert proc.returncode == 2 and proc.stdout == ""
    assert len(proc.stderr.strip().splitlines()) == 1 and "friction limit" in proc.stderr
    out = tmp_path / "m.csv"
    proc = run_cli("map", "grand_king", "--roll", "5:10:5", "--radius", "30", "--accel=-30",
                   "--out", str(out))
    assert proc.returncode == 2 and not out.exists()
    proc = run_cli("map", "grand_king", "--roll", "5:10:5", "--radius", "30", "--accel=1",
                   "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    header, *rows = out.read_text().splitlines()
    assert header.split(",")[-5:] == ["accel_mps2", "tau_aerodynamic", "tau_acceleration",
                                      "drag_N", "lift_N"]
    assert len(rows) == 2 and all(row.split(",")[-5] == "1" for row in rows)
