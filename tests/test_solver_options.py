"""Model options: geometry thesis/exact, equations printed/appendix, the N0 calibration."""

import numpy as np
import pytest

from solver import load_vehicle, phi10, solve
from solver.kernel.geometry import _exact_front, exact_geometry, exact_pitch
from solver.kernel.newton import Options
from solver.studies.calibration import BRENT_XTOL_N, N0_ROUNDING_N, default_nominal_load, rounded
from solver.vehicle import TYRE_DEFAULTS


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


def test_default_nominal_load_is_the_grand_king_calibration(gk):
    # N0 is the one parameter fixed on a published number (thesis 4-2: phi10 = 24.4 deg)
    assert phi10(gk) == pytest.approx(24.4, abs=0.02)


def test_stored_nominal_load_is_the_calibration_rule_under_the_default_options():
    # the rule recomputed under the solver's default options (exact geometry, printed
    # equations); the stored default is its value rounded to 0.1 N, so it may differ by half a
    # rounding step plus Brent's tolerance on the root
    assert (Options().geometry, Options().equations) == ("exact", "printed")
    n0 = default_nominal_load()
    assert TYRE_DEFAULTS["N0_f"] == TYRE_DEFAULTS["N0_r"] == rounded(n0)
    assert abs(TYRE_DEFAULTS["N0_f"] - n0) <= N0_ROUNDING_N / 2 + BRENT_XTOL_N


def test_exact_geometry_keeps_both_tyres_on_the_ground(gk):
    phi = np.radians(np.array([0.0, 10.0, 25.0, 40.0]))
    delta = np.radians(np.array([0.0, 5.0, -3.0, 20.0]))
    mu = exact_pitch(gk.params, phi, delta)
    contact = _exact_front(gk.params, phi, delta, mu)[4]
    np.testing.assert_allclose(contact[:, 2], 0.0, atol=1e-12)
    assert mu[0] == pytest.approx(0.0, abs=1e-12)
    assert np.all(np.abs(np.degrees(mu)) < 2.0)


def test_exact_upright_contact_is_the_wheelbase(gk):
    geom = exact_geometry(gk, np.zeros(1), np.zeros(1))
    assert geom.dX[0] == pytest.approx(gk["p"], abs=1e-12)
    assert geom.dY[0] == pytest.approx(0.0, abs=1e-12)
    # Q lies on the steering axis: the table's b_q agrees with p, a_n (normal trail), caster
    assert geom.Q[0, 0] == pytest.approx(gk["b_q"], abs=1e-3)


@pytest.mark.parametrize("equations, sign", [("printed", 1.0), ("appendix", -1.0)])
def test_tyre_moment_part_is_the_printed_one_or_its_appendix_sign(gk, equations, sign):
    """(3.41) written out at the returned state (thesis geometry, mu = 0); the appendix program
    has the opposite sign. The front camber it feeds the tyre is checked in test_solver_truth."""
    r = solve(gk, roll_deg=15.0, radius_m=30.0, geometry="thesis", equations=equations).record(0)
    v = gk.params
    c, s = np.cos, np.sin
    eps, phi = np.radians(v["epsilon_deg"]), np.radians(r["roll_deg"])
    D, beta = np.radians(r["kinematic_steer_deg"]), np.radians(r["front_camber_deg"])
    lam_f = np.radians(r["slip_front_deg"])
    M_yf = -v["f_w_f"] * v["r_f"] * r["N_f"]
    M_zf = -v["t0_f"] * (1 - lam_f / v["lambda_max_f"]) * r["F_f"] - v["M1_f"] * r["N_f"] * beta
    printed = M_yf * (s(D) * s(eps) + c(D) * c(eps) * s(phi)) - M_zf * c(eps) * c(phi)
    assert r["tau_tyre_moment"] == pytest.approx(sign * printed, rel=1e-10)
    assert abs(printed) > 0.1


def test_rear_d0_typo_inflates_rear_slip_by_the_load_ratio(gk):
    clean = solve(gk, roll_deg=10.0, radius_m=60.0, equations="appendix").record(0)
    typo = solve(gk, roll_deg=10.0, radius_m=60.0, equations="appendix",
                 rear_d0_typo=True).record(0)
    ratio = typo["slip_rear_deg"] / clean["slip_rear_deg"]
    load_ratio = clean["forces"]["N_r"] / clean["forces"]["N_f"]
    assert ratio == pytest.approx(load_ratio, rel=0.15)
    assert typo["slip_front_deg"] == pytest.approx(clean["slip_front_deg"], rel=0.02)
