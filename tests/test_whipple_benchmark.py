"""The exact geometry against an exact rigid-body steady turn: the Whipple benchmark bicycle.

With knife-edge wheels, no slip and no tyre moments the thesis model is the Whipple bicycle; in
the small-lean limit its steady turns must be those of the linearised benchmark equations
(g K0 + v^2 K2) q = f of Meijaard et al. (2007).
"""

from pathlib import Path

import numpy as np
import pytest

from solver import load_vehicle, solve
from solver.studies.whipple import linear_steady_turn, whipple_vehicle_mapping

FILE = Path(__file__).with_name("data") / "whipple_benchmark.yaml"


@pytest.fixture(scope="module")
def bike():
    return load_vehicle(FILE)


def test_vehicle_file_is_table_1(bike):
    for key, value in whipple_vehicle_mapping().items():
        if isinstance(value, str):
            assert bike[key] == value
        else:
            assert bike[key] == pytest.approx(float(value), rel=1e-12, abs=1e-15), key


def test_exact_geometry_is_exact_at_finite_lean(bike):
    """At a finite lean the exact construction keeps both knife-edge wheels on the ground with
    the frame pitched (the thesis's mu = 0 cannot); the no-slip turn still needs no drive."""
    r = solve(bike, roll_deg=30.0, steer_deg=8.0, geometry="exact", tyres="rigid",
              phi10_deg=90.0).record(0)
    assert r["converged"] and abs(r["pitch_deg"]) > 1e-3
    assert abs(r["S_r"]) <= 1e-8 * 94 * 9.81


@pytest.mark.parametrize("geometry", ["exact", "thesis"])
@pytest.mark.parametrize("speed", [2.0, 3.0, 4.5, 6.0, 8.0, 10.0])
def test_small_lean_steady_turn_matches_linear_benchmark(bike, geometry, speed):
    roll = np.radians(0.2)
    steer, torque = linear_steady_turn(speed, roll)
    r = solve(bike, roll_deg=np.degrees(roll), steer_deg=np.degrees(steer), geometry=geometry,
              tyres="rigid", phi10_deg=90.0).record(0)
    assert r["converged"]
    # the residual differences are the O(roll^2) terms the linear model leaves out
    assert r["speed_mps"] == pytest.approx(speed, rel=3e-5)
    scale = abs(linear_steady_turn(speed, roll)[1]) + abs(linear_steady_turn(3.0, roll)[1])
    assert abs(r["steering_torque"] - torque) <= 5e-4 * scale
    # a free-rolling Whipple bicycle needs no drive force in a steady turn
    assert abs(r["S_r"]) <= 1e-8 * 94 * 9.81
