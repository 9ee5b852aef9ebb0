"""Variants as data operations: parallel axes, perturbation rules, posture directions."""

import numpy as np
import pytest

from solver import load_vehicle, solve
from solver.kernel.tyre import magic_formula, tyre_parameters
from solver.vehicle.bodies import Body, combine, make_body, negated
from solver.vehicle.upright import steering_axis_x
from solver.vehicle.variants import build_variant


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


def test_parallel_axes_of_two_point_masses():
    a = make_body(2.0, 0.0, 0.0, 1.0)
    b = make_body(2.0, 1.0, 0.0, 1.0)
    both = combine([a, b])
    assert both.com == pytest.approx((0.5, 0.0, -1.0))
    # each mass 0.5 m from the centre along x: I_yy = I_zz = 2 * 2 * 0.25 = 1, I_xx = 0
    np.testing.assert_allclose(both.inertia_array, np.diag([0.0, 1.0, 1.0]), atol=1e-15)
    back = combine([both, negated(b)])
    assert back.mass == pytest.approx(2.0) and back.com == pytest.approx(a.com)
    np.testing.assert_allclose(back.inertia_array, 0.0, atol=1e-12)


def test_empty_grand_king_by_hand(gk):
    """The rider of Table 5-6 removed from Table 4-5 by the parallel-axis theorem, by hand."""
    v = gk.params
    m = v["m_r"] - v["m_b"]
    x = (v["m_r"] * v["b_r"] - v["m_b"] * v["b_b"]) / m
    h = (v["m_r"] * v["h_r"] - v["m_b"] * v["h_b"]) / m
    d_r = np.array([v["b_r"] - x, v["h_r"] - h])          # (forward, up) from the new centre
    d_b = np.array([v["b_b"] - x, v["h_b"] - h])
    I_yy = v["I_yr"] + v["m_r"] * d_r @ d_r - v["I_yb"] - v["m_b"] * d_b @ d_b
    I_xx = v["I_xr"] + v["m_r"] * d_r[1] ** 2 - v["I_xb"] - v["m_b"] * d_b[1] ** 2
    I_zz = v["I_zr"] + v["m_r"] * d_r[0] ** 2 - v["I_zb"] - v["m_b"] * d_b[0] ** 2
    # +integral x z dm with z down: z = -height
    P_xz = v["I_xzr"] - v["m_r"] * d_r[0] * d_r[1] + v["m_b"] * d_b[0] * d_b[1]
    empty = build_variant(gk, {"kind": "empty"})
    assert not empty.notes
    assert empty["m_r"] == pytest.approx(m) and empty["b_r"] == pytest.approx(x)
    assert empty["h_r"] == pytest.approx(h)
    assert empty["I_xr"] == pytest.approx(I_xx) and empty["I_yr"] == pytest.approx(I_yy)
    assert empty["I_zr"] == pytest.approx(I_zz) and empty["I_xzr"] == pytest.approx(P_xz)
    assert empty.rider is None


def test_rider_posture_moves_the_centre_of_mass_the_right_way(gk):
    base = gk.rear.com
    spec = {"kind": "posture", "hip_x": 0.40, "hip_z": 0.78, "moving_fraction": 0.68}
    forward = build_variant(gk, {**spec, "pitch_deg": 30}).rear.com
    back = build_variant(gk, {**spec, "pitch_deg": -30}).rear.com
    lean_in = build_variant(gk, {**spec, "lean_deg": 15}).rear.com
    assert forward[0] > base[0] and -forward[2] < -base[2]     # forward and down
    assert back[0] < base[0] and -back[2] < -base[2]           # back and down
    assert lean_in[1] > 0 and lean_in[0] == pytest.approx(base[0])   # toward the centre (+Y)
    # the upper body (0.68 x 65 kg) turns 15 deg about a hip 0.2238 m below the rider's CoM
    lever = 1.0038 - 0.78
    assert lean_in[1] * gk.rear.mass == pytest.approx(0.68 * 65 * lever * np.sin(np.radians(15)))


@pytest.mark.parametrize("factor", [0.8, 1.2])
def test_wheelbase_perturbation_keeps_caster_and_trail(gk, factor):
    v = build_variant(gk, {"kind": "perturb", "parameter": "p", "factor": factor}).params
    assert v["p"] == pytest.approx(gk["p"] * factor)
    assert v["epsilon_deg"] == gk["epsilon_deg"] and v["a_n"] == gk["a_n"]
    assert v["b_q"] - gk["b_q"] == pytest.approx(gk["p"] * (factor - 1))
    assert v["b_r"] == gk["b_r"] and v["h_q"] == gk["h_q"]


@pytest.mark.parametrize("parameter", ["epsilon", "a_n"])
def test_caster_and_trail_perturbations_slide_q_along_the_new_axis(gk, parameter):
    v = build_variant(gk, {"kind": "perturb", "parameter": parameter, "factor": 1.2}).params
    assert v["p"] == gk["p"] and v["h_q"] == gk["h_q"]
    kept = "a_n" if parameter == "epsilon" else "epsilon_deg"
    assert v[kept] == gk[kept]
    offset = gk["b_q"] - steering_axis_x(gk.params, gk["h_q"])
    assert v["b_q"] - steering_axis_x(v, v["h_q"]) == pytest.approx(offset, abs=1e-12)


@pytest.mark.parametrize("wheel", ["f", "r"])
def test_wheel_radius_perturbation_keeps_the_crown(gk, wheel):
    v = build_variant(gk, {"kind": "perturb", "parameter": f"r_{wheel}", "factor": 1.2}).params
    assert v[f"r_{wheel}"] == pytest.approx(1.2 * gk[f"r_{wheel}"])
    assert v[f"r_{wheel}"] - v[f"rho_{wheel}"] == pytest.approx(
        gk[f"r_{wheel}"] - gk[f"rho_{wheel}"])


@pytest.mark.parametrize("parameter, camber_factor", [("C_lambda_r", 1.2),
                                                      ("C_lambda_r_decoupled", 1.0),
                                                      ("C_lambda_f", 1.2),
                                                      ("C_lambda_f_decoupled", 1.0)])
def test_cornering_stiffness_factor_and_the_camber_stiffness(gk, parameter, camber_factor):
    """Thesis 4-3-6: camber stiffness is proportional to cornering stiffness, so C_lambda x f
    scales both (the default); the *_decoupled variant scales the slip stiffness only."""
    wheel = parameter.removesuffix("_decoupled")[-1]
    stiff = build_variant(gk, {"kind": "perturb", "parameter": parameter, "factor": 1.2})
    t0, t1 = tyre_parameters(gk, wheel), tyre_parameters(stiff, wheel)
    Fz, h = 1000.0, 1e-7

    def slope(tyre, slip, camber):
        return (magic_formula(slip + h * (camber == 0), camber + h * (camber != 0), Fz, 0.0,
                              tyre)[0] - magic_formula(slip, camber, Fz, 0.0, tyre)[0]) / h
    assert slope(t1, 0.0, 0) == pytest.approx(1.2 * slope(t0, 0.0, 0), rel=1e-5)
    camber0 = (magic_formula(0.0, h, Fz, 0.0, t0)[0] - magic_formula(0.0, -h, Fz, 0.0, t0)[0])
    camber1 = (magic_formula(0.0, h, Fz, 0.0, t1)[0] - magic_formula(0.0, -h, Fz, 0.0, t1)[0])
    assert camber1 == pytest.approx(camber_factor * camber0, rel=1e-5)


def test_edited_rear_body_is_what_the_solver_uses(gk):
    heavier = build_variant(gk, {"kind": "perturb", "parameter": "m_r", "factor": 1.2})
    assert heavier["m_r"] == pytest.approx(1.2 * gk["m_r"])
    r = solve(heavier, roll_deg=10.0, radius_m=40.0).record(0)
    weight = -(r["forces"]["N_f"] + r["forces"]["N_r"])
    assert weight == pytest.approx((1.2 * gk["m_r"] + gk["m_f"]) * 9.81, rel=1e-9)


def test_body_shape_is_kept_for_bodies_edits(gk):
    # the parallel-axis numbers are checked by hand in test_solver_truth; here: the edited
    # rear body is a Body whose tensor the vehicle's rear keys describe
    box = {"name": "box", "mass": 5.0, "x": 0.1, "y": 0.0, "z": 0.9, "I": [0.1, 0.2, 0.3]}
    v = build_variant(gk, {"kind": "bodies", "add": [box]})
    assert isinstance(v.rear, Body)
    J = v.rear.inertia_array
    assert (J[0, 0], J[1, 1], J[2, 2], -J[0, 2]) == (v["I_xr"], v["I_yr"], v["I_zr"],
                                                     v["I_xzr"])
