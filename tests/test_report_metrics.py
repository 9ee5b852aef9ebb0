"""solver.studies.metrics: the dashboard's handling metrics, checked against the solver itself."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from solver import load_vehicle, phi10, solve
from solver.kernel.equilibrium import G
from solver.studies.metrics import DEFINITIONS, vehicle_metrics


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("config/vehicles/grand_king.yaml")


@pytest.fixture(scope="module", params=["thesis", "exact"])
def metrics(request, gk):
    rows = vehicle_metrics(gk, geometry=request.param)
    return request.param, {(r["quantity"], r["corner"]): r for r in rows}


def test_every_metric_is_structured_with_its_unit(metrics):
    _, m = metrics
    assert {q for q, _ in m} == set(DEFINITIONS)
    for (q, _), r in m.items():
        assert r["unit"] == DEFINITIONS[q][1]
        assert (r["value"] is None) == (not r["valid"])


def test_values_are_the_solver_s(gk, metrics):
    geometry, m = metrics
    assert m[("phi10", "")]["value"] == pytest.approx(phi10(gk, geometry=geometry))
    st = solve(gk, roll_deg=15.0, radius_m=30.0, geometry=geometry).record()
    assert m[("torque", "R30_phi15")]["value"] == pytest.approx(st["steering_torque"])
    assert m[("ratio", "R30_phi15")]["value"] == pytest.approx(st["steering_ratio"])


def test_beyond_the_envelope_is_no_number(gk, metrics):
    geometry, m = metrics
    st = solve(gk, speed_kmh=80.0, radius_m=100.0, geometry=geometry).record()
    assert st["valid"] is False or st["valid"] == np.False_   # rear slip past 4.3 deg
    assert m[("torque", "R100_V80")] ["value"] is None
    assert m[("ratio", "R100_V80")]["valid"] is False


def test_line_speeds_are_where_the_sign_changes(gk, metrics):
    geometry, m = metrics
    for q, field in (("tau0_speed", "steering_torque"), ("delta0_speed", "steer_deg")):
        r = m[(q, "")]
        if r["value"] is None:
            continue
        at = solve(gk, speed_kmh=r["value"], radius_m=50.0, geometry=geometry).record()
        below = solve(gk, speed_kmh=r["value"] - 3, radius_m=50.0, geometry=geometry).record()
        assert abs(at[field]) < 1e-3 * max(1.0, abs(below[field]))
        assert np.sign(below[field]) != 0
    assert m[("delta0_speed", "")]["value"] == pytest.approx(41, abs=3)


def test_gradients_are_central_differences(gk, metrics):
    geometry, m = metrics
    a, b = (solve(gk, roll_deg=r, radius_m=30.0, geometry=geometry).record() for r in (14, 16))
    ay = [s["speed_mps"] ** 2 / 30.0 / G for s in (a, b)]
    slope = (b["steering_torque"] - a["steering_torque"]) / (ay[1] - ay[0])
    assert m[("torque_gradient", "")]["value"] == pytest.approx(slope)
    assert m[("roll_gradient", "")]["value"] == pytest.approx(2.0 / (ay[1] - ay[0]))
    # roll grows with lateral acceleration: about 1 / (g tan) -> 50-65 deg per g at 15 deg
    assert 40 < m[("roll_gradient", "")]["value"] < 80


def test_options_reach_the_solver(gk):
    thesis = {(r["quantity"], r["corner"]): r["value"]
              for r in vehicle_metrics(gk, geometry="thesis")}
    exact = {(r["quantity"], r["corner"]): r["value"]
             for r in vehicle_metrics(gk, geometry="exact")}
    assert thesis[("torque", "R30_phi15")] != pytest.approx(exact[("torque", "R30_phi15")])
    banked = {(r["quantity"], r["corner"]): r["value"]
              for r in vehicle_metrics(gk, geometry="thesis", bank_deg=10.0)}
    assert banked[("phi10", "")] != pytest.approx(thesis[("phi10", "")])
    with pytest.raises(TypeError, match="unknown option"):
        vehicle_metrics(gk, geometri="exact")


def test_one_implementation_for_a_batch_and_for_one_vehicle(gk):
    """The study outputs (a batch) and the dashboard (one vehicle) are the same numbers."""
    from solver.kernel.batch import vehicle_batch
    from solver.studies.metrics import batch_metrics

    p = np.array([1.2, 1.314, 1.45])
    batched = batch_metrics(vehicle_batch(gk, p=p), geometry="exact")
    for i, value in enumerate(p):
        one = vehicle_metrics(gk.with_params(p=value), geometry="exact")
        assert len(one) == len(batched)
        for r in one:
            got = batched[(r["quantity"], r["corner"])][i]
            if r["value"] is None:
                assert np.isnan(got)
            else:
                assert got == pytest.approx(r["value"], rel=1e-12, abs=1e-12)


def test_a_fleet_batch_gives_each_vehicle_its_own_bits():
    """metrics.csv solves every variant in one batch (solver.studies.metrics.fleet_metrics): each
    vehicle's records are exactly those it gets alone (repr: the sign of a zero included), for
    the five vehicles, a parameter edit, two rider postures (rear bodies with products of
    inertia the files do not have) and a vehicle with air keys (stacked on its own), in either
    order."""
    from solver.studies.metrics import fleet_metrics
    from solver.vehicle.variants import build_variant

    vdir = Path(__file__).resolve().parents[1] / "config/vehicles"
    fleet = [load_vehicle(p) for p in sorted(vdir.glob("*.yaml"))]
    assert len(fleet) == 5
    gk = next(v for v in fleet if v.name == "Kymco Grand King 125")
    fleet.append(fleet[0].with_params(p=fleet[0].params["p"] * 1.1, m_f=14.0))
    for lean_deg in (15.0, -15.0):
        fleet.append(build_variant(gk, {"kind": "posture", "pitch_deg": 0.0,
                                        "lean_deg": lean_deg, "hip_x": 0.40, "hip_z": 0.78,
                                        "moving_fraction": 0.68}))
    assert fleet[-1].rear.inertia_array[0, 1] != 0       # a leaning rider: I_xy of the rear
    fleet.append(gk.with_params(CxA=0.45, CzA=0.08, b_a=0.5, h_a=0.85))
    together = fleet_metrics(fleet, geometry="exact")
    backwards = fleet_metrics(fleet[::-1], geometry="exact")[::-1]
    for vehicle, mine, reversed_mine in zip(fleet, together, backwards, strict=True):
        alone = vehicle_metrics(vehicle, geometry="exact")
        assert repr(mine) == repr(alone) == repr(reversed_mine), vehicle.name
        assert any(r["valid"] for r in alone)
