"""The designer's metrics at lateral-acceleration corners (issue 22): each recomputed here from
states solved independently, with the state's own speed and yaw rate for a_y."""

import numpy as np
import pytest

from solver import load_vehicle, phi10, solve
from solver.kernel.batch import stack_vehicles
from solver.studies.design_metrics import BY_NAME, METRICS, design_metrics, metric_table

G = 9.81            # literal: an independent reference
THESIS_VEHICLES = ("grand_king", "gtr", "venox", "choinori", "motorcycle1")


@pytest.fixture(scope="module")
def fleet():
    vehicles = [load_vehicle(v) for v in THESIS_VEHICLES]
    return vehicles, design_metrics(stack_vehicles(vehicles))


def test_every_metric_is_valid_for_the_five_thesis_vehicles_with_their_riders(fleet):
    """The files of config/vehicles/ are the vehicles with their riders (a rider block, or
    rider_in_rear for Motorcycle 1, whose table includes the rider without one)."""
    vehicles, (values, reasons) = fleet
    assert all(v.rider is not None or v.params["rider_in_rear"] for v in vehicles)
    for m in METRICS:
        assert np.isfinite(values[m.name]).all(), (m.name, reasons[m.name])
        assert (reasons[m.name] == "").all()


def test_the_batch_gives_each_vehicle_its_own_values(fleet):
    vehicles, (values, _) = fleet
    for i, v in enumerate(vehicles[:2]):
        alone, _ = design_metrics(v)
        for name in values:
            assert repr(values[name][i]) == repr(alone[name][0]), (v.name, name)


def test_max_lateral_accel_is_the_a_y_of_the_slip_limit_state(fleet):
    vehicles, (values, _) = fleet
    gk = vehicles[0]
    for radius in (10.0, 50.0):
        limit = phi10(gk, radius_m=radius)
        st = solve(gk, roll_deg=[limit, limit + 0.01], radius_m=radius, phi10_deg=np.inf)
        assert st["valid"][0] and not st["valid"][1]
        a_y = st["speed_mps"][0] * st["yaw_rate"][0] / G
        name = f"max_lateral_accel_g_R{radius:g}"
        assert values[name][0] == pytest.approx(a_y, rel=1e-12)
    assert values["phi10_deg"][0] == pytest.approx(phi10(gk), abs=1e-12)


def test_corner_values_are_the_states_at_speed_and_lateral_accel(fleet):
    vehicles, (values, _) = fleet
    gtr = vehicles[1]
    st = solve(gtr, speed_kmh=50.0, lateral_accel_g=0.2).record(0)
    assert abs(st["speed_mps"] * st["yaw_rate"] / G - 0.2) <= 1e-9
    assert values["torque_Nm_V50_ay0.2"][1] == pytest.approx(st["steering_torque"], rel=1e-12)
    assert values["roll_deg_V50_ay0.2"][1] == pytest.approx(st["roll_deg"], rel=1e-12)
    assert values["steer_deg_V50_ay0.2"][1] == pytest.approx(st["steer_deg"], rel=1e-12)


def test_gradients_are_the_slope_between_0_05_and_0_15_g(fleet):
    vehicles, (values, _) = fleet
    for i in (0, 3):
        lo, hi = (solve(vehicles[i], speed_kmh=50.0, lateral_accel_g=a).record(0)
                  for a in (0.05, 0.15))
        da = (hi["speed_mps"] * hi["yaw_rate"] - lo["speed_mps"] * lo["yaw_rate"]) / G
        torque = (hi["steering_torque"] - lo["steering_torque"]) / da
        steer = (hi["steer_deg"] - lo["steer_deg"]) / da
        assert values["torque_gradient_Nm_per_g_V50"][i] == pytest.approx(torque, rel=1e-9)
        assert values["steer_gradient_deg_per_g_V50"][i] == pytest.approx(steer, rel=1e-9)


def test_a_corner_beyond_the_limit_is_nan_with_its_reason():
    gk = load_vehicle("grand_king")
    table = metric_table(speeds_kmh=(50.0,), accels_g=(0.2, 0.6), limit_radii_m=())
    values, reasons = design_metrics(gk, table=table)
    assert np.isfinite(values["torque_Nm_V50_ay0.2"][0])
    assert np.isnan(values["torque_Nm_V50_ay0.6"][0])
    assert reasons["torque_Nm_V50_ay0.6"][0] not in ("", None)
    assert reasons["torque_Nm_V50_ay0.2"][0] == ""


def test_names_state_the_quantity_unit_and_condition():
    names = [m.name for m in METRICS]
    assert len(names) == len(set(names))
    for expected in ("max_lateral_accel_g_R10", "torque_gradient_Nm_per_g_V50",
                     "steer_gradient_deg_per_g_V50", "torque_Nm_V50_ay0.2",
                     "tau0_speed_kmh_R50", "delta0_speed_kmh_R50", "phi10_deg"):
        assert expected in BY_NAME, expected
    assert "slip limit" in BY_NAME["phi10_deg"].text and "not the grip" in BY_NAME["phi10_deg"].text
