"""The speed and lateral-acceleration input pair (issue 22): a_y = V^2 / (R g), R the path's
horizontal radius. Every check recomputes a_y from the state's own returned speed and yaw rate,
V psi' / g, never from the radius the mode computed."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from solver import InputError, load_vehicle, solve

ROOT = Path(__file__).resolve().parents[1]
G = 9.81            # literal: an independent reference, not the solver's constant
SPEEDS_KMH = np.array([30.0, 50.0, 80.0])[:, None]
ACCELS_G = np.array([0.1, 0.2, 0.3])[None, :]


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


@pytest.mark.parametrize("bank_deg", [0.0, 10.0])
def test_the_returned_state_has_the_requested_lateral_acceleration(gk, bank_deg):
    states = solve(gk, speed_kmh=SPEEDS_KMH, lateral_accel_g=ACCELS_G, bank_deg=bank_deg)
    f = states.fields
    assert f["valid"].all(), f["invalid_reason"]
    recomputed = f["speed_mps"] * f["yaw_rate"] / G
    want = np.broadcast_to(ACCELS_G, SPEEDS_KMH.shape[:1] + ACCELS_G.shape[1:]).ravel()
    np.testing.assert_allclose(recomputed, want, rtol=0, atol=1e-9)
    np.testing.assert_allclose(f["lateral_accel_g"], recomputed, rtol=1e-15, atol=0)
    np.testing.assert_allclose(f["speed_kmh"], np.repeat(SPEEDS_KMH.ravel(), 3), rtol=1e-9)


def test_the_pair_is_the_speed_radius_solve_at_r_equal_v2_over_ay_g(gk):
    """The same state, bit for bit, as the (speed, radius) pair at R = V^2 / (a_y g) with the
    solver's own g: the new pair adds an input form, not a model."""
    from solver.kernel.equilibrium import G as solver_g
    speed, a_y = 50.0, 0.2
    radius = (speed / 3.6) ** 2 / (a_y * solver_g)
    by_accel = solve(gk, speed_kmh=speed, lateral_accel_g=a_y).table()
    by_radius = solve(gk, speed_kmh=speed, radius_m=radius).table()
    assert {k: repr(v) for k, v in by_accel.items()} == {k: repr(v) for k, v in by_radius.items()}


@pytest.mark.parametrize(("given", "words"), [
    ({"lateral_accel_g": 0.2}, "with speed_kmh"),
    ({"speed_kmh": 50.0, "radius_m": 30.0, "lateral_accel_g": 0.2}, "with speed_kmh alone"),
    ({"speed_kmh": 50.0, "lateral_accel_g": 0.0}, "positive finite"),
    ({"speed_kmh": 50.0, "lateral_accel_g": float("nan")}, "positive finite"),
    ({"speed_kmh": -5.0, "lateral_accel_g": 0.2}, "speed_kmh"),
])
def test_bad_pairs_are_one_line_errors(gk, given, words):
    with pytest.raises(InputError) as err:
        solve(gk, **given)
    assert words in str(err.value) and "\n" not in str(err.value)


def test_cli_state_with_speed_and_lateral_accel():
    proc = subprocess.run([sys.executable, "-m", "solver", "state", "grand_king", "--speed", "50",
                           "--lateral-accel", "0.2"], capture_output=True, text=True, cwd=ROOT,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    state = json.loads(proc.stdout)
    assert state["valid"]
    assert abs(state["speed_mps"] * state["yaw_rate"] / G - 0.2) <= 1e-9
    assert state["lateral_accel_g"] == pytest.approx(0.2, abs=1e-9)
    bad = subprocess.run([sys.executable, "-m", "solver", "state", "grand_king", "--roll", "5",
                          "--lateral-accel", "0.2"], capture_output=True, text=True, cwd=ROOT,
                         timeout=60)
    assert bad.returncode == 2 and bad.stdout == ""
    assert bad.stderr.count("\n") == 1 and "--speed with --lateral-accel" in bad.stderr
