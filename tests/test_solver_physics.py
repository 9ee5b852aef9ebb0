"""Physics invariants of the solver: each test states a relation that must hold."""

import numpy as np
import pytest

from solver import load_vehicle, solve
from solver.kernel.geometry import contact_offset
from solver.kernel.newton import TOLERANCE
from solver.kernel.tyre import cornering_stiffness, magic_formula, peak_force, tyre_parameters

VEHICLES = ["motorcycle1", "grand_king", "venox", "gtr", "choinori"]


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


@pytest.mark.parametrize("vid", VEHICLES)
def test_contact_offset_upright_and_unsteered(vid):
    v = load_vehicle(vid).params
    phi = np.radians(np.array([0.0, 10.0, 25.0, 40.0]))
    dX, dY = contact_offset(phi, np.zeros(4), v)
    assert dX[0] == pytest.approx(v["p"], abs=1e-12)
    assert dY[0] == pytest.approx(0.0, abs=1e-12)
    crowns = (v["r_f"] - v["rho_f"]) - (v["r_r"] - v["rho_r"])
    np.testing.assert_allclose(dY, crowns * np.sin(phi), atol=1e-12)


def test_magic_formula_odd_slope_and_peak(gk):
    tyre = tyre_parameters(gk, "r")
    Fz, alpha = 900.0, np.linspace(-0.3, 0.3, 601)
    for gamma in (0.0, 0.2, 0.45):
        F, _, _ = magic_formula(alpha, gamma, Fz, 0.0, tyre)
        F_mirror, _, _ = magic_formula(-alpha, -gamma, Fz, 0.0, tyre)
        np.testing.assert_allclose(F_mirror, -F, atol=1e-9)
    h = 1e-7
    slope = (magic_formula(h, 0.0, Fz, 0.0, tyre)[0]
             - magic_formula(-h, 0.0, Fz, 0.0, tyre)[0]) / (2 * h)
    assert slope == pytest.approx(cornering_stiffness(Fz, tyre), rel=1e-6)
    F0, _, D = magic_formula(np.linspace(-2, 2, 4001), 0.0, Fz, 0.0, tyre)
    assert np.max(np.abs(F0)) <= D + 1e-9
    assert np.max(np.abs(F0)) == pytest.approx(peak_force(Fz, 0.0, tyre), rel=1e-4)


def test_camber_thrust_sign_and_stiffness(gk):
    tyre = tyre_parameters(gk, "f")
    Fz, h = 700.0, 1e-7
    thrust = (magic_formula(0.0, h, Fz, 0.0, tyre)[0]
              - magic_formula(0.0, -h, Fz, 0.0, tyre)[0]) / (2 * h)
    assert thrust == pytest.approx(tyre["C_phi"] * cornering_stiffness(Fz, tyre), rel=1e-5)


@pytest.mark.parametrize("geometry", ["thesis", "exact"])
def test_rigid_tyres_give_neutral_steer(gk, geometry):
    """Without slip both contact velocities are along the wheels, so the turn centre is where
    the wheels' axle lines meet in the road plane; and xi (3.34) is 1."""
    st = solve(gk, roll_deg=[5.0, 15.0, 25.0], radius_m=[50.0, 30.0, 20.0], tyres="rigid",
               geometry=geometry)
    f = st.fields
    assert f["converged"].all()
    assert np.all(f["slip_front_deg"] < 1e-9) and np.all(f["slip_rear_deg"] < 1e-9)
    for i in range(3):
        rec = st.record(i)
        P_r, P_f = np.array(rec["points"]["P_r"]), np.array(rec["points"]["P_f"])
        D = np.radians(rec["kinematic_steer_deg"])
        # the rear axle line is x = x(P_r); the front one passes P_f along (-sin D, cos D)
        t = (P_r[0] - P_f[0]) / -np.sin(D)
        centre = P_f[:2] + t * np.array([-np.sin(D), np.cos(D)])
        # within the kinematic residual's tolerance (1e-9 of sin) times the lever arms
        assert np.hypot(*centre) == pytest.approx(0.0, abs=1e-7 * rec["radius_m"])
        # R_O / R_C from the points: the no-slip centre is C itself, so xi = 1 (3.34)
        r_o = (P_f[1] - P_r[1]) + (P_f[0] - P_r[0]) / np.tan(D)
        assert r_o / np.hypot(*P_r[:2]) == pytest.approx(1.0, abs=1e-7)
        assert rec["steering_ratio"] == pytest.approx(1.0, abs=1e-7)


@pytest.fixture(scope="module")
def gk_states(gk):
    roll, radius = np.meshgrid([2.0, 10.0, 18.0, 24.0], [8.0, 30.0, 120.0], indexing="ij")
    return solve(gk, roll_deg=roll, radius_m=radius)


def test_states_converge_and_report_residual(gk_states):
    f = gk_states.fields
    assert f["converged"].all()
    assert (f["residual"] <= TOLERANCE).all()
    assert (f["iterations"] >= 1).all()


@pytest.mark.parametrize("geometry", ["thesis", "exact"])
def test_torque_parts_sum_to_the_front_assembly_balance(gk, geometry):
    """The seven parts (moments about Q) add up to the axis component of the moment the rear
    frame must apply on the front assembly, computed here independently about the turn centre
    C with the joint force from the front's own force balance (2.59)-(2.71)."""
    from solver.base.rotations import cross
    from solver.kernel.equilibrium import centripetal
    r = solve(gk, roll_deg=18.0, radius_m=25.0, geometry=geometry).record(0)
    v = gk.params
    psi, g = r["yaw_rate"], 9.81
    pts = {k: np.array(p) for k, p in r["points"].items()}
    D = np.radians(r["kinematic_steer_deg"])
    e_lon, e_lat, k = np.array([np.cos(D), np.sin(D), 0]), np.array([-np.sin(D), np.cos(D), 0]), \
        np.array([0.0, 0.0, 1.0])
    Nf, Ff, Sf = r["forces"]["N_f"], r["forces"]["F_f"], r["forces"]["S_f"]
    beta, lam_f = np.radians(r["front_camber_deg"]), np.radians(r["slip_front_deg"])
    tyre_force = Nf * k + Ff * e_lat + Sf * e_lon
    M_yf = -v["f_w_f"] * v["r_f"] * Nf
    M_zf = -v["t0_f"] * (1 - lam_f / v["lambda_max_f"]) * Ff - v["M1_f"] * Nf * beta
    omega = np.array([0.0, 0.0, psi])
    a_G = centripetal(omega, pts["G_f"])
    F_joint = v["m_f"] * a_G - v["m_f"] * g * k - tyre_force
    from solver.kernel.geometry import vehicle_geometry
    geom = vehicle_geometry(gk, np.radians([r["roll_deg"]]), np.radians([r["steer_deg"]]),
                            geometry)
    J = geom.R_f[0] @ gk.front_tensor() @ geom.R_f[0].T
    t_f = v["r_f"] - v["rho_f"]
    w_f = -psi * np.hypot(*pts["P_f"][:2]) * np.cos(lam_f) / (v["rho_f"] + t_f * np.cos(beta))
    dK = (cross(pts["G_f"], v["m_f"] * a_G) + cross(omega, J @ omega)
          + cross(omega, v["I_wf"] * w_f * geom.axle_f[0]))
    external = (cross(pts["G_f"], v["m_f"] * g * k) + cross(pts["P_f"], tyre_force)
                + M_yf * e_lat + M_zf * k)
    M_joint = dK - external - cross(pts["Q"], F_joint)
    tau = M_joint @ geom.steer_axis[0]
    assert sum(r["torque_parts"].values()) == pytest.approx(r["steering_torque"], rel=1e-12)
    assert r["steering_torque"] == pytest.approx(tau, rel=1e-9, abs=1e-9)


def _printed_inertia(vehicle, r):
    """(2.47)-(2.50) with mu = 0 (the missing sin mu cos mu of (2.47) restored)."""
    v = vehicle.params
    c, s = np.cos, np.sin
    eps = np.radians(v["epsilon_deg"])
    phi, delta = np.radians(r["roll_deg"]), np.radians(r["steer_deg"])
    Xgr, Ygr, Zgr = r["points"]["G_r"]
    Xgf, Ygf, Zgf = r["points"]["G_f"]
    mr, mf = v["m_r"], v["m_f"]
    Ixf, Iyf, Izf = v["I_xf"], v["I_yf"], v["I_zf"]
    return {
        "I_cxzr": mr * Xgr * Zgr + c(phi) * v["I_xzr"],
        "I_cyzr": mr * Ygr * Zgr + c(phi) * s(phi) * (v["I_zr"] - v["I_yr"]),
        "I_cxzf": (mf * Xgf * Zgf + (Ixf * c(delta) ** 2 + Iyf * s(delta) ** 2 - Izf) * c(eps)
                   * s(eps) * c(phi) + (Iyf - Ixf) * c(eps) * c(delta) * s(delta) * s(phi)),
        "I_cyzf": (mf * Ygf * Zgf
                   + c(delta) * s(delta) * s(eps) * (Ixf - Iyf) * (c(phi) ** 2 - s(phi) ** 2)
                   + c(phi) * s(phi) * (Ixf * (c(delta) ** 2 * s(eps) ** 2 - s(delta) ** 2)
                                        + Iyf * (s(delta) ** 2 * s(eps) ** 2 - c(delta) ** 2)
                                        + Izf * c(eps) ** 2)),
    }


def _printed_balances(vehicle, r):
    """(3.27)-(3.33) as printed (mu = 0, flat road), expanded by hand, from a CLI record."""
    v = vehicle.params
    g, eps = 9.81, np.radians(v["epsilon_deg"])
    phi, delta = np.radians(r["roll_deg"]), np.radians(r["steer_deg"])
    D = np.radians(r["kinematic_steer_deg"])
    psi = r["yaw_rate"]
    Xpr, Ypr, _ = r["points"]["P_r"]
    Xpf, Ypf, _ = r["points"]["P_f"]
    Xgr, Ygr, Zgr = r["points"]["G_r"]
    Xgf, Ygf, Zgf = r["points"]["G_f"]
    mr, mf = v["m_r"], v["m_f"]
    Nf, Nr, Ff, Fr, Sf, Sr = (r["forces"][k] for k in ("N_f", "N_r", "F_f", "F_r", "S_f", "S_r"))
    beta = np.radians(r["front_camber_deg"])
    lam_f = -np.radians(r["slip_front_deg"])
    lam_r = -np.radians(r["slip_rear_deg"])
    Myf, Myr = -v["f_w_f"] * v["r_f"] * Nf, -v["f_w_r"] * v["r_r"] * Nr
    Mzf = -v["t0_f"] * (1 - abs(lam_f) / v["lambda_max_f"]) * Ff - v["M1_f"] * Nf * beta
    Mzr = -v["t0_r"] * (1 - abs(lam_r) / v["lambda_max_r"]) * Fr - v["M1_r"] * Nr * phi
    c, s = np.cos, np.sin
    inertia = _printed_inertia(vehicle, r)
    I_cxzr, I_cyzr, I_cxzf, I_cyzf = (inertia[k] for k in ("I_cxzr", "I_cyzr", "I_cxzf",
                                                           "I_cyzf"))
    t_r, t_f = v["r_r"] - v["rho_r"], v["r_f"] - v["rho_f"]
    w_r = -r["speed_mps"] * c(lam_r) / (v["rho_r"] + t_r * c(phi))
    V_f = psi * np.hypot(Xpf, Ypf)
    w_f = -V_f * c(lam_f) / (v["rho_f"] + t_f * c(beta))
    Iwr, Iwf = v["I_wr"], v["I_wf"]
    return np.array([
        Sr + Sf * c(D) - Ff * s(D) + (mr * Xgr + mf * Xgf) * psi**2,                  # (3.27)
        Ff * c(D) + Fr + Sf * s(D) + (mr * Ygr + mf * Ygf) * psi**2,                  # (3.28)
        Nr + Nf + (mr + mf) * g,                                                      # (3.29)
        g * (mr * Ygr + mf * Ygf) + Nr * Ypr + Nf * Ypf - Myf * s(D)                  # (3.31)
        - (I_cyzr + I_cyzf) * psi**2
        + (Iwr * w_r * c(phi) + Iwf * w_f * (c(delta) * c(phi) - s(eps) * s(delta) * s(phi))) * psi,
        -g * (mr * Xgr + mf * Xgf) - Nr * Xpr - Nf * Xpf + Myf * c(D) + Myr           # (3.32)
        + (I_cxzr + I_cxzf) * psi**2 + Iwf * psi * w_f * c(eps) * s(delta),
        Ff * (Xpf * c(D) + Ypf * s(D)) + Sf * (Xpf * s(D) - Ypf * c(D)) + Fr * Xpr    # (3.33)
        - Sr * Ypr + Mzf + Mzr,
    ])


@pytest.mark.parametrize("vid", VEHICLES)
@pytest.mark.parametrize("roll, radius", [(5.0, 60.0), (15.0, 30.0), (22.0, 12.0)])
def test_printed_balances_hold_at_the_returned_state(vid, roll, radius):
    # the printed balances assume no pitch (mu = 0): the thesis geometry
    vehicle = load_vehicle(vid)
    r = solve(vehicle, roll_deg=roll, radius_m=radius, geometry="thesis").record(0)
    assert r["converged"]
    weight = (vehicle["m_r"] + vehicle["m_f"]) * 9.81
    scale = np.array([weight] * 3 + [weight * vehicle["p"]] * 3)
    residual = np.abs(_printed_balances(vehicle, r)) / scale
    assert residual.max() <= 1e-8, residual


def test_printed_torque_parts_match(gk):
    """(3.36), (3.38), (3.39), (3.42) expanded as printed; (3.40) with its cos/sin typo fixed.
    As printed means mu = 0: the thesis geometry."""
    r = solve(gk, roll_deg=18.0, radius_m=25.0, geometry="thesis").record(0)
    v = gk.params
    c, s = np.cos, np.sin
    eps = np.radians(v["epsilon_deg"])
    phi, delta = np.radians(r["roll_deg"]), np.radians(r["steer_deg"])
    D = np.radians(r["kinematic_steer_deg"])
    Xq, Yq, Zq = r["points"]["Q"]
    Xpf, Ypf, _ = r["points"]["P_f"]
    Xgf, Ygf, _ = r["points"]["G_f"]
    Nf, Ff, Sf = r["forces"]["N_f"], r["forces"]["F_f"], r["forces"]["S_f"]
    parts = r["torque_parts"]
    assert parts["gravity"] == pytest.approx(
        v["m_f"] * 9.81 * ((Yq - Ygf) * s(eps) + (Xq - Xgf) * c(eps) * s(phi)), rel=1e-10)
    assert parts["normal"] == pytest.approx(
        Nf * ((Yq - Ypf) * s(eps) + (Xq - Xpf) * c(eps) * s(phi)), rel=1e-10)
    assert parts["lateral"] == pytest.approx(
        Ff * c(eps) * c(phi) * ((Yq - Ypf) * s(D) + (Xq - Xpf) * c(D))
        - Ff * Zq * (c(D) * s(eps) - s(D) * c(eps) * s(phi)), rel=1e-10)
    assert parts["longitudinal"] == pytest.approx(
        Sf * c(eps) * c(phi) * ((Ypf - Yq) * c(D) + (Xq - Xpf) * s(D))
        - Sf * Zq * (s(D) * s(eps) + c(D) * c(eps) * s(phi)), rel=1e-10)
    t_f = v["r_f"] - v["rho_f"]
    beta = np.radians(r["front_camber_deg"])
    w_f = -r["yaw_rate"] * np.hypot(Xpf, Ypf) * c(np.radians(r["slip_front_deg"])) / (
        v["rho_f"] + t_f * c(beta))
    # (3.37) and (3.41) (sin(eps) for the printed cos(eps) in (3.41)'s first bracket, as the
    # appendix program has it); tau_psi needs I_CYzf and I_CXzf of (2.48), (2.50)
    r_full = _printed_inertia(gk, r)
    psi2 = r["yaw_rate"] ** 2
    Xgf_, Ygf_, _ = r["points"]["G_f"]
    assert parts["centripetal"] == pytest.approx(
        psi2 * v["m_f"] * (Ygf_ * Xq - Xgf_ * Yq) * c(eps) * c(phi)
        - psi2 * v["m_f"] * Zq * (Ygf_ * s(eps) + Xgf_ * c(eps) * s(phi))
        + psi2 * (r_full["I_cyzf"] * s(eps) + r_full["I_cxzf"] * c(eps) * s(phi)), rel=1e-9)
    lam_f = np.radians(r["slip_front_deg"])
    M_yf = -v["f_w_f"] * v["r_f"] * Nf
    M_zf = (-v["t0_f"] * (1 - lam_f / v["lambda_max_f"]) * Ff
            - v["M1_f"] * Nf * np.radians(r["front_camber_deg"]))
    assert parts["tyre_moment"] == pytest.approx(
        M_yf * (s(D) * s(eps) + c(D) * c(eps) * s(phi)) - M_zf * c(eps) * c(phi), rel=1e-10)
    assert parts["gyroscopic"] == pytest.approx(
        r["yaw_rate"] * v["I_wf"] * w_f * (s(delta) * s(phi) - c(delta) * c(phi) * s(eps)),
        rel=1e-10)


def test_three_input_modes_agree(gk):
    base = solve(gk, roll_deg=17.0, radius_m=40.0).record(0)
    by_steer = solve(gk, roll_deg=17.0, steer_deg=base["steer_deg"]).record(0)
    by_speed = solve(gk, speed_kmh=base["speed_kmh"], radius_m=40.0).record(0)
    for other in (by_steer, by_speed):
        assert other["converged"]
        for key in ("radius_m", "roll_deg", "speed_kmh", "steer_deg", "steering_torque"):
            assert other[key] == pytest.approx(base[key], rel=1e-6, abs=1e-8), key


def test_speed_grows_with_roll_and_lean_limit_is_marked(gk):
    st = solve(gk, roll_deg=np.arange(0.0, 45.0, 1.0), radius_m=10.0)
    f = st.fields
    assert np.all(np.diff(f["speed_kmh"][f["valid"]]) > 0)
    assert not f["valid"][-1]
    # the first invalid roll is the slip limit of the rear tyre (Grand King, thesis 4-2)
    first_bad = int(np.argmin(f["valid"][1:])) + 1
    assert f["invalid_reason"][first_bad] == "slip_rear"
    assert f["slip_rear_deg"][first_bad] > np.degrees(gk["lambda_max_r"])
    assert f["slip_rear_deg"][first_bad - 1] <= np.degrees(gk["lambda_max_r"])


def test_far_outside_the_envelope_every_valid_state_is_converged(gk):
    roll, radius = np.meshgrid(np.arange(0.0, 60.1, 2.0), [2.0, 3.0, 5.0, 10.0, 40.0, 300.0],
                               indexing="ij")
    f = solve(gk, roll_deg=roll, radius_m=radius, phi10_deg=90.0).fields
    assert (~f["valid"]).sum() > 0
    assert (f["residual"][f["valid"]] <= TOLERANCE).all()
    nan_valid = f["valid"] & ~np.isfinite(f["speed_kmh"])
    assert not nan_valid.any()
    # every valid state balances (3.27)-(3.29), written out with g = 9.81
    st = solve(gk, roll_deg=roll, radius_m=radius, phi10_deg=90.0)
    m_f, m_r = gk["m_f"], gk["m_r"]
    weight = (m_f + m_r) * 9.81
    for i in np.flatnonzero(f["valid"]):
        r = st.record(int(i))
        D = np.radians(r["kinematic_steer_deg"])
        psi2 = r["yaw_rate"] ** 2
        X = m_r * r["points"]["G_r"][0] + m_f * r["points"]["G_f"][0]
        Y = m_r * r["points"]["G_r"][1] + m_f * r["points"]["G_f"][1]
        balances = [r["S_r"] + r["S_f"] * np.cos(D) - r["F_f"] * np.sin(D) + X * psi2,
                    r["F_f"] * np.cos(D) + r["F_r"] + r["S_f"] * np.sin(D) + Y * psi2,
                    r["N_r"] + r["N_f"] + weight]
        assert np.max(np.abs(balances)) <= 1e-8 * weight, (r["roll_deg"], r["radius_m"])


def test_bank_toward_the_centre_raises_speed(gk):
    flat = solve(gk, roll_deg=15.0, radius_m=30.0).record(0)
    banked = solve(gk, roll_deg=15.0, radius_m=30.0, bank_deg=10.0).record(0)
    adverse = solve(gk, roll_deg=15.0, radius_m=30.0, bank_deg=-10.0).record(0)
    assert adverse["speed_kmh"] < flat["speed_kmh"] < banked["speed_kmh"]
    # roll is measured from the road normal: 15 deg on a 10 deg bank leans 25 deg from the
    # vertical, on a horizontal radius R cos(10 deg); a point mass on knife-edge wheels (thick
    # tyres move the contact under the lean, which the exact geometry models) gives the ratio
    thin = gk.with_params(rho_f=gk["r_f"], rho_r=gk["r_r"], I_wf=0.0, I_wr=0.0)
    flat = solve(thin, roll_deg=15.0, radius_m=30.0).record(0)
    banked = solve(thin, roll_deg=15.0, radius_m=30.0, bank_deg=10.0).record(0)
    ratio = np.sqrt(np.cos(np.radians(10.0)) * np.tan(np.radians(25.0)) / np.tan(np.radians(15)))
    assert banked["speed_kmh"] / flat["speed_kmh"] == pytest.approx(ratio, rel=3e-3)


def test_exact_geometry_agrees_with_thesis_for_knife_edge_wheels(gk):
    knife = gk.with_params(rho_f=gk["r_f"], rho_r=gk["r_r"])
    a = solve(knife, roll_deg=15.0, radius_m=30.0).record(0)
    b = solve(knife, roll_deg=15.0, radius_m=30.0, geometry="exact").record(0)
    assert b["speed_kmh"] == pytest.approx(a["speed_kmh"], rel=2e-3)
    assert b["steer_deg"] == pytest.approx(a["steer_deg"], rel=5e-3)
    assert b["steering_torque"] == pytest.approx(a["steering_torque"], abs=0.05)
