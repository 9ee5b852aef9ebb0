"""Solver truth (issue 15, "tests that are weaker than they look"): every check recomputes the
quantity from written-out formulas or hand-chosen states, never from the solver's own helpers.
"""

import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from conftest import solver_cli

from solver import SCALAR_FIELDS, load_vehicle, phi10, solve
from solver.states import _saturated

ROOT = Path(__file__).resolve().parents[1]
G = 9.81            # literal: an independent reference, not the solver's constant


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


def xi_from_points(r):
    """R_O / R_C from the returned points: R_O is the no-slip turn radius, where the rear axle
    line (through P_r, across the rear heading X1) meets the front one (through P_f, across the
    front heading at Delta); R_C = |P_r|, the rear contact's path radius about C (the origin)."""
    P_r, P_f = np.array(r["points"]["P_r"]), np.array(r["points"]["P_f"])
    D = math.radians(r["kinematic_steer_deg"])
    r_o = (P_f[1] - P_r[1]) + (P_f[0] - P_r[0]) / math.tan(D)
    return r_o / math.hypot(P_r[0], P_r[1])


# ------------------------------------------------------------------ region labels
# (vehicle, geometry, equations, bank deg, roll deg, radius m, label): hand-chosen, each well
# inside its region (|tau| >= 0.3 N m, |steer| >= 0.1 deg, |xi - 1| >= 0.2)
REGION_CASES = [
    ("grand_king", "thesis", "printed", -10.0, 22.0, 12.0, "I"),
    ("grand_king", "thesis", "appendix", 15.0, 18.0, 20.0, "II"),
    ("grand_king", "thesis", "appendix", 15.0, 22.0, 150.0, "III"),
    ("grand_king", "thesis", "appendix", 15.0, -14.0, 30.0, "I'"),
    ("grand_king", "thesis", "printed", -10.0, 20.0, 45.0, "I''"),
    ("grand_king", "exact", "printed", -10.0, 16.0, 12.0, "I"),
    ("grand_king", "exact", "appendix", 0.0, 18.0, 20.0, "II"),
    ("grand_king", "exact", "appendix", 10.0, 24.0, 150.0, "III"),
    ("grand_king", "exact", "appendix", 15.0, -14.0, 150.0, "I'"),
    ("gtr", "exact", "printed", -15.0, 18.0, 45.0, "I''"),
]


def _definition(r, phi10_deg):
    """docs/MODEL.md §9.4's regions, written out: the label a valid state must carry."""
    if not r["valid"] or r["roll_deg"] > phi10_deg:
        return "IV"
    xi, tau, steer = xi_from_points(r), r["steering_torque"], r["steer_deg"]
    if steer > 0:
        if xi < 1:
            return "I'"
        return "I" if tau < 0 else "II"
    return "III" if tau > 0 else "I''"


@pytest.mark.parametrize("vid, geometry, equations, bank, roll, radius, label", REGION_CASES)
def test_hand_chosen_states_carry_their_region(vid, geometry, equations, bank, roll, radius,
                                               label):
    vehicle = load_vehicle(vid)
    options = dict(geometry=geometry, equations=equations, bank_deg=bank)
    r = solve(vehicle, roll_deg=roll, radius_m=radius, **options).record(0)
    assert r["valid"]
    assert _definition(r, phi10(vehicle, **options)) == label
    assert r["region"] == label
    assert abs(r["steering_torque"]) >= 0.3 and abs(r["steer_deg"]) >= 0.1
    assert abs(xi_from_points(r) - 1) >= 0.2


@pytest.mark.parametrize("geometry", ["thesis", "exact"])
def test_a_valid_state_beyond_phi10_is_region_iv(gk, geometry):
    # at R = 300 m the slip limit is reached about 0.4 deg above phi10 (R = 10 m)
    limit = phi10(gk, geometry=geometry)
    r = solve(gk, roll_deg=limit + 0.2, radius_m=300.0, geometry=geometry).record(0)
    assert r["valid"]
    assert r["region"] == "IV"
    inside = solve(gk, roll_deg=limit - 0.2, radius_m=300.0, geometry=geometry).record(0)
    assert inside["region"] == _definition(inside, limit) != "IV"


# ------------------------------------------------------------------ steering ratio with slip
@pytest.mark.parametrize("geometry", ["thesis", "exact"])
@pytest.mark.parametrize("roll, radius", [(5.0, 60.0), (15.0, 30.0), (22.0, 12.0), (20.0, 150.0)])
def test_steering_ratio_is_r_o_over_r_c_of_the_returned_points(gk, geometry, roll, radius):
    r = solve(gk, roll_deg=roll, radius_m=radius, geometry=geometry).record(0)
    assert r["slip_front_deg"] > 0.1 and r["slip_rear_deg"] > 0.1
    # (3.34) drops the lateral contact offset dY's slip term: 1e-4 of xi here
    assert r["steering_ratio"] == pytest.approx(xi_from_points(r), rel=5e-4)
    assert math.hypot(*r["points"]["P_r"][:2]) == pytest.approx(radius, rel=1e-12)


# ------------------------------------------------------------------ validity reasons
def _state(vehicle, **inputs):
    return solve(vehicle, phi10_deg=90.0, **inputs).record(0)


def test_each_invalid_reason_from_a_state_built_for_it(gk):
    loose = dict(lambda_max_f=1.0, lambda_max_r=1.0)
    cases = {
        "slip_rear": _state(gk.with_params(lambda_max_r=0.002, lambda_max_f=1.0),
                            roll_deg=15.0, radius_m=30.0),
        "slip_front": _state(gk.with_params(lambda_max_f=0.002, lambda_max_r=1.0),
                             roll_deg=15.0, radius_m=30.0),
        # centre of mass behind the rear contact: the front wheel lifts (N_f > 0)
        "wheel_lift front": _state(gk.with_params(b_r=-0.5, **loose), roll_deg=15.0,
                                   radius_m=30.0),
        # ahead of the front contact: the rear wheel lifts
        "wheel_lift rear": _state(gk.with_params(b_r=2.0, **loose), roll_deg=15.0,
                                  radius_m=30.0),
        "left_turn steer": _state(gk, roll_deg=-15.0, steer_deg=-2.0),
        "left_turn speed": _state(gk, speed_kmh=30.0, radius_m=-30.0),
        "no_solution": _state(gk, roll_deg=85.0, radius_m=5.0),
    }
    for name, r in cases.items():
        assert not r["valid"] and r["region"] == "IV", name
        assert r["invalid_reason"] == name.split()[0], (name, r["invalid_reason"])
    assert cases["wheel_lift front"]["N_f"] > 0 > cases["wheel_lift front"]["N_r"]
    assert cases["wheel_lift rear"]["N_r"] > 0 > cases["wheel_lift rear"]["N_f"]
    assert cases["slip_rear"]["converged"] and cases["slip_front"]["converged"]
    assert cases["left_turn speed"]["converged"] and cases["left_turn speed"]["radius_m"] < 0
    assert not cases["no_solution"]["converged"]
    # with the limits relaxed the slip cases are valid: the limit alone made them invalid
    assert _state(gk.with_params(**loose), roll_deg=15.0, radius_m=30.0)["valid"]


@pytest.mark.parametrize("wheel, reason", [("r", "slip_rear"), ("f", "slip_front")])
def test_slip_limit_is_exactly_lambda_max(gk, wheel, reason):
    # lambda_max set 5 % below / above the slip the state needs: invalid / valid (lambda_max
    # also shortens the pneumatic trail, which moves the slip far less than 5 %)
    key = "slip_rear_deg" if wheel == "r" else "slip_front_deg"
    slip = math.radians(_state(gk, roll_deg=15.0, radius_m=30.0)[key])
    other = {f"lambda_max_{'f' if wheel == 'r' else 'r'}": 1.0}
    tight = _state(gk.with_params(**{f"lambda_max_{wheel}": 0.95 * slip}, **other),
                   roll_deg=15.0, radius_m=30.0)
    loose = _state(gk.with_params(**{f"lambda_max_{wheel}": 1.05 * slip}, **other),
                   roll_deg=15.0, radius_m=30.0)
    assert tight["invalid_reason"] == reason and loose["valid"]


def test_tyre_saturation_criterion_past_the_peak():
    """Newton converges on the rising branch, so no solved state reaches the peak: the
    criterion C arctan|x| > pi/2 (or no peak force left) is checked on its own."""
    tyre = {"C": 1.6}
    peak = math.tan(math.pi / (2 * 1.6))
    st = {"s": np.zeros(4), "arg_f": np.array([0.5 * peak, 1.01 * peak, 0.1, 0.1]),
          "D_f": np.array([1.0, 1.0, 1.0, np.nan]), "arg_r": np.array([0.1, 0.1, -1.01 * peak,
                                                                      0.1]),
          "D_r": np.ones(4)}
    problem = SimpleNamespace(options=SimpleNamespace(tyres="magic_formula"),
                              c={"tyre_f": tyre, "tyre_r": tyre})
    assert _saturated(st, problem).tolist() == [False, True, True, True]


@pytest.mark.parametrize("radius", [10.0, 30.0, 100.0])
def test_a_speed_beyond_grip_is_never_valid(gk, radius):
    # lateral acceleration V^2 / R up to 3 g; the tyres' peak friction is d4 = 1.2 plus the
    # camber force d6 gamma ~ 0.1: nothing valid beyond 1.35 g
    speeds = np.linspace(5.0, math.sqrt(3.0 * G * radius) * 3.6, 40)
    f = solve(gk, speed_kmh=speeds, radius_m=radius).fields
    lateral_g = (speeds / 3.6) ** 2 / (G * radius)
    assert f["valid"][lateral_g < 0.3].all()
    assert not f["valid"][lateral_g > 1.35].any()


# ------------------------------------------------------------------ tyre law, written out
def _magic_formula(slip_alpha, gamma, Fz, Fx, v, wheel):
    """(2.30)-(2.38) written out again from the thesis, with the vehicle's coefficients."""
    k = {name: v[f"{name}_{wheel}"] for name in ("d1", "d2", "d4", "d5", "d6", "d7", "C", "N0",
                                                   "C_phi", "C_lambda_scale")}
    C_l0 = k["C_lambda_scale"] * (k["d1"] * k["N0"] + k["d2"] * (Fz - k["N0"]))      # (2.38)
    C_l = C_l0 / (1 + k["d5"] * gamma**2)                                            # (2.37)
    C_g = k["C_phi"] * C_l0 / k["C_lambda_scale"] / (1 + k["d5"] * gamma**2)
    D0 = k["d4"] * Fz / (1 + k["d7"] * gamma**2)                                     # (2.32)
    D = math.sqrt(D0**2 - Fx**2)                                                     # (2.33)
    S_V = k["d6"] * Fz * gamma * D / D0                                              # (2.36)
    S_H = C_g * gamma / C_l - S_V / C_l                                              # (2.35)
    B = C_l / (k["C"] * D)                                                           # (2.34)
    alpha_eq = D0 / D * (slip_alpha + C_g * gamma / C_l) - C_g * gamma / C_l         # (2.31)
    return D * math.sin(k["C"] * math.atan(B * (alpha_eq + S_H))) + S_V              # (2.30)


def _tyre_forces(vehicle, r, front_camber):
    v = vehicle.params
    # in these right turns both slips are negative (alpha = -lambda > 0, toward the centre)
    F_f = _magic_formula(math.radians(r["slip_front_deg"]), front_camber, -r["N_f"], r["S_f"],
                         v, "f")
    F_r = _magic_formula(math.radians(r["slip_rear_deg"]), math.radians(r["roll_deg"]),
                         -r["N_r"], r["S_r"], v, "r")
    return F_f, F_r


STRONG_CAMBER = dict(d5_f=0.8, d5_r=0.9, d6_f=0.3, d6_r=0.35, d7_f=0.6, d7_r=0.5)


@pytest.mark.parametrize("geometry", ["thesis", "exact"])
@pytest.mark.parametrize("coefficients", ["table", "strong camber terms"])
@pytest.mark.parametrize("roll, radius", [(8.0, 100.0), (15.0, 30.0), (22.0, 12.0)])
def test_tyre_forces_follow_the_written_out_law_printed(gk, geometry, coefficients, roll,
                                                          radius):
    vehicle = gk if coefficients == "table" else gk.with_params(**STRONG_CAMBER)
    r = solve(vehicle, roll_deg=roll, radius_m=radius, geometry=geometry).record(0)
    assert r["converged"] and abs(r["front_camber_deg"]) > 5.0
    beta = math.radians(r["front_camber_deg"])
    F_f, F_r = _tyre_forces(vehicle, r, beta)          # printed: the front camber is beta
    assert r["F_f"] == pytest.approx(F_f, rel=1e-7)
    assert r["F_r"] == pytest.approx(F_r, rel=1e-7)


@pytest.mark.parametrize("roll, radius", [(8.0, 100.0), (15.0, 30.0), (22.0, 12.0)])
def test_appendix_feeds_the_roll_as_the_front_camber(gk, roll, radius):
    vehicle = gk.with_params(**STRONG_CAMBER)
    r = solve(vehicle, roll_deg=roll, radius_m=radius, geometry="thesis",
              equations="appendix").record(0)
    phi, beta = math.radians(roll), math.radians(r["front_camber_deg"])
    F_f, F_r = _tyre_forces(vehicle, r, phi)
    assert r["F_f"] == pytest.approx(F_f, rel=1e-7)
    assert r["F_r"] == pytest.approx(F_r, rel=1e-7)
    F_f_beta, _ = _tyre_forces(vehicle, r, beta)
    assert abs(F_f_beta - r["F_f"]) > 1e3 * 1e-7 * abs(r["F_f"])   # beta would be visible


# ------------------------------------------------------------------ independent references
@pytest.mark.parametrize("geometry", ["thesis", "exact"])
def test_thin_tyres_follow_the_point_mass_law_with_literal_gravity(gk, geometry):
    """V_G^2 = g R_G tan(phi_G) with g = 9.81 typed here; G the whole centre of mass, phi_G its
    lean about the line joining the contact points, R_G its horizontal radius about C."""
    thin = gk.with_params(rho_f=gk["r_f"], rho_r=gk["r_r"], I_wf=0.0, I_wr=0.0)
    for roll in (5.0, 10.0, 15.0, 20.0):
        r = solve(thin, roll_deg=roll, radius_m=50.0, geometry=geometry).record(0)
        m_f, m_r = thin["m_f"], thin["m_r"]
        G_pt = (m_f * np.array(r["points"]["G_f"]) + m_r * np.array(r["points"]["G_r"])) / (
            m_f + m_r)
        P_r, P_f = np.array(r["points"]["P_r"]), np.array(r["points"]["P_f"])
        line = (P_f - P_r) / np.linalg.norm(P_f - P_r)
        offset = (G_pt - P_r) - ((G_pt - P_r) @ line) * line
        tan_lean = math.hypot(offset[0], offset[1]) / -offset[2]
        R_G = math.hypot(G_pt[0], G_pt[1])
        V_G = r["yaw_rate"] * R_G
        assert V_G**2 == pytest.approx(G * R_G * tan_lean, rel=0.005), roll


def test_added_body_by_the_parallel_axis_theorem_by_hand(gk):
    """A 5 kg box (own moments 0.1, 0.2, 0.3 kg m^2) at x = 0.1 m, height 0.9 m added to the
    Grand King rear assembly (m 155.885 kg at x 0.4764 m, height 0.712 m), by hand."""
    from solver.vehicle.variants import build_variant
    box = {"name": "box", "mass": 5.0, "x": 0.1, "y": 0.0, "z": 0.9, "I": [0.1, 0.2, 0.3]}
    v = build_variant(gk, {"kind": "bodies", "add": [box]})
    m = 155.885 + 5.0                                   # 160.885 kg
    x = (155.885 * 0.4764 + 5.0 * 0.1) / m              # 0.4647022 m
    h = (155.885 * 0.712 + 5.0 * 0.9) / m               # 0.7178427 m
    dxr, dhr, dxb, dhb = 0.4764 - x, 0.712 - h, 0.1 - x, 0.9 - h
    assert v["m_r"] == pytest.approx(160.885, abs=1e-12)
    assert v["b_r"] == pytest.approx(0.4647022, abs=1e-7)
    assert v["h_r"] == pytest.approx(0.7178427, abs=1e-7)
    assert v["I_xr"] == pytest.approx(26.0001 + 155.885 * dhr**2 + 0.1 + 5.0 * dhb**2, rel=1e-12)
    assert v["I_yr"] == pytest.approx(31.9944 + 155.885 * (dxr**2 + dhr**2) + 0.2
                                      + 5.0 * (dxb**2 + dhb**2), rel=1e-12)
    assert v["I_zr"] == pytest.approx(12.1463 + 155.885 * dxr**2 + 0.3 + 5.0 * dxb**2,
                                      rel=1e-12)
    # +integral x z dm with z down: -(forward offset)(height offset) per point mass
    assert v["I_xzr"] == pytest.approx(1.692 - 155.885 * dxr * dhr - 5.0 * dxb * dhb, rel=1e-12)
    assert v["I_xr"] == pytest.approx(26.2713, abs=1e-4)      # the numbers, for the record
    assert v["I_yr"] == pytest.approx(33.0520, abs=1e-4)


# ------------------------------------------------------------------ CLI = API, value by value
def _cli(*args):
    proc = solver_cli(*args)
    assert proc.returncode == 0, proc.stderr
    return proc


def _same_record(cli, api):
    for key in SCALAR_FIELDS:
        assert cli[key] == api[key], key                # JSON round-trips floats exactly
    assert cli["torque_parts"] == api["torque_parts"]
    assert cli["points"] == api["points"]


CLI_RUNS = [
    (["--roll", "15", "--radius", "30"], dict(roll_deg=15.0, radius_m=30.0)),
    (["--roll", "15", "--steer", "2"], dict(roll_deg=15.0, steer_deg=2.0)),
    (["--speed", "40", "--radius", "50"], dict(speed_kmh=40.0, radius_m=50.0)),
    (["--roll", "15", "--radius", "30", "--bank", "10"],
     dict(roll_deg=15.0, radius_m=30.0, bank_deg=10.0)),
    (["--speed", "40", "--radius", "50", "--bank", "-5"],
     dict(speed_kmh=40.0, radius_m=50.0, bank_deg=-5.0)),
    (["--roll", "15", "--radius", "30", "--geometry", "thesis"],
     dict(roll_deg=15.0, radius_m=30.0, geometry="thesis")),
    (["--roll", "15", "--radius", "30", "--equations", "appendix"],
     dict(roll_deg=15.0, radius_m=30.0, equations="appendix")),
]


@pytest.mark.parametrize("args, api", CLI_RUNS)
def test_cli_state_equals_the_api_value_by_value(gk, args, api):
    cli = json.loads(_cli("state", "grand_king", *args).stdout)
    expected = solve(gk, **api).record(0)
    _same_record(cli, expected)
    base = solve(gk, roll_deg=15.0, radius_m=30.0).record(0)
    if api != dict(roll_deg=15.0, radius_m=30.0):     # each option changes the state
        assert (cli["speed_kmh"], cli["steering_torque"]) != (base["speed_kmh"],
                                                               base["steering_torque"])


@pytest.mark.parametrize("args, api", [
    ([], {}), (["--geometry", "thesis"], {"geometry": "thesis"}),
    (["--bank", "10"], {"bank_deg": 10.0}), (["--equations", "appendix"],
                                              {"equations": "appendix"})])
def test_cli_map_equals_the_api_value_by_value(gk, tmp_path, args, api):
    out = tmp_path / "map.csv"
    _cli("map", "grand_king", "--roll", "5:15:5", "--radius", "20:40:20", "--out", str(out),
         *args)
    lines = out.read_text(encoding="utf-8").splitlines()
    header = lines[0].split(",")
    roll, radius = np.meshgrid([5.0, 10.0, 15.0], [20.0, 40.0], indexing="ij")
    table = solve(gk, roll_deg=roll, radius_m=radius, **api).table()
    assert header == list(SCALAR_FIELDS) and len(lines) == 1 + 6
    for i, line in enumerate(lines[1:]):
        for key, text in zip(header, line.split(","), strict=True):
            value = table[key][i]
            if isinstance(value, (str, np.str_)) or key in ("valid", "converged"):
                assert text == str(value), key
            else:
                assert float(text) == pytest.approx(float(value), rel=1e-9, abs=1e-12), key
    if api:
        base = solve(gk, roll_deg=roll, radius_m=radius).table()
        assert not np.allclose(base["speed_kmh"], table["speed_kmh"], rtol=1e-9) or \
            not np.allclose(base["steering_torque"], table["steering_torque"], rtol=1e-9)


# ------------------------------------------------------------------ extremes of every mode
def test_negative_steer_round_trips_through_the_roll_radius_mode(gk):
    # a countersteered right turn (region III at speed): steer < 0, radius > 0
    r = solve(gk, roll_deg=22.0, steer_deg=-1.5).record(0)
    assert r["converged"] and r["radius_m"] > 0 and r["steer_deg"] == -1.5
    back = solve(gk, roll_deg=22.0, radius_m=r["radius_m"]).record(0)
    assert back["steer_deg"] == pytest.approx(-1.5, abs=1e-6)


def test_very_low_speed_leans_out(gk):
    # at walking pace on a tight turn the steered front mass sits inside the turn, so the rider
    # leans out (roll < 0); the state is still valid and follows the speed asked
    r = solve(gk, speed_kmh=0.5, radius_m=5.0).record(0)
    assert r["valid"] and r["roll_deg"] < -0.3
    assert r["speed_kmh"] == pytest.approx(0.5, rel=1e-6)


def test_very_large_radius(gk):
    # walking pace on R = 1 km: lateral acceleration 2e-5 g, slips ~ 1e-5 rad, so the steer is
    # near the kinematic p / R (within 5 %: the slips and contact offsets, measured -3.7 %)
    r = solve(gk, speed_kmh=5.0, radius_m=1000.0).record(0)
    assert r["valid"] and r["converged"]
    assert math.radians(r["kinematic_steer_deg"]) == pytest.approx(gk["p"] / 1000.0, rel=0.05)
    assert r["steering_ratio"] == pytest.approx(xi_from_points(r), rel=1e-3)
    # 2 deg of roll on R = 5 km, thin tyres: the point-mass speed sqrt(g R tan(phi))
    thin = gk.with_params(rho_f=gk["r_f"], rho_r=gk["r_r"], I_wf=0.0, I_wr=0.0)
    r = solve(thin, roll_deg=2.0, radius_m=5000.0).record(0)
    assert r["valid"]
    assert (r["speed_kmh"] / 3.6) ** 2 == pytest.approx(
        G * 5000.0 * math.tan(math.radians(2.0)), rel=0.01)


@pytest.mark.parametrize("bank", [10.0, -10.0])
def test_three_input_modes_agree_on_a_banked_road(gk, bank):
    base = solve(gk, roll_deg=15.0, radius_m=40.0, bank_deg=bank).record(0)
    by_steer = solve(gk, roll_deg=15.0, steer_deg=base["steer_deg"], bank_deg=bank).record(0)
    by_speed = solve(gk, speed_kmh=base["speed_kmh"], radius_m=40.0, bank_deg=bank).record(0)
    for other in (by_steer, by_speed):
        assert other["converged"]
        for key in ("radius_m", "roll_deg", "speed_kmh", "steer_deg", "steering_torque"):
            assert other[key] == pytest.approx(base[key], rel=1e-6, abs=1e-8), key
    flat = solve(gk, roll_deg=15.0, radius_m=40.0).record(0)
    assert (base["speed_kmh"] > flat["speed_kmh"]) == (bank > 0)


@pytest.mark.parametrize("geometry", ["thesis", "exact"])
def test_phi10_on_a_banked_road_is_the_banked_limit(gk, geometry):
    flat = phi10(gk, geometry=geometry)
    banked = phi10(gk, geometry=geometry, bank_deg=10.0)
    assert abs(banked - flat) > 0.1
    below = solve(gk, roll_deg=banked - 0.01, radius_m=10.0, geometry=geometry, bank_deg=10.0)
    above = solve(gk, roll_deg=banked + 0.01, radius_m=10.0, geometry=geometry, bank_deg=10.0)
    assert below.fields["valid"][0] and not above.fields["valid"][0]
