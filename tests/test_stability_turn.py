"""Modes in the steady turn (solver/studies/stability/turn_*.py, docs/MODEL.md §14.6).

The checks that exist: (1) the steady turn the solver returns is an equilibrium of the
independent nonlinear equations of motion, which find the solver's steer torque, loads and
drive force themselves; (2) at zero roll, on knife-edge tyres without the tyre moments the
straight-running model leaves out, the numerical linearisation equals the hand-linearised
model of part 2, and free rolling adds one exact zero; (3) a small roll is close to straight
running; (4) the Jacobian does not depend on the difference step. The Whipple bicycle in a
steady turn against an independent sympy reference: tests/test_stability_knife_edge.py."""

import csv
import io

import numpy as np
import pytest
import scipy.linalg
import yaml

from solver import load_vehicle, solve
from solver.cli import main
from solver.studies import stability
from solver.studies.stability import turn_dynamics, turn_linear
from solver.vehicle import vehicle_from_mapping

GK = "config/vehicles/grand_king.yaml"


def _knife_edge():
    """Grand King on knife-edge wheels with none of the tyre moments part 2 leaves out."""
    data = yaml.safe_load(open(GK, encoding="utf-8"))
    data.update(rho_f=data["r_f"], rho_r=data["r_r"], M1_f=0.0, M1_r=0.0, f_w_f=0.0,
                f_w_r=0.0, mu_f=0.0)
    return vehicle_from_mapping(data)


def _eigs(S):
    return np.sort_complex(scipy.linalg.eigvals(S))


@pytest.fixture(scope="module")
def turns():
    vehicle = load_vehicle("grand_king")
    st = solve(vehicle, roll_deg=np.array([5.0, 15.0, 20.0, 24.0]),
               radius_m=np.array([200.0, 40.0, 60.0, 100.0]))
    assert st.fields["valid"].all()
    return vehicle, st


def test_the_solvers_turn_is_an_equilibrium_of_the_dynamics(turns):
    vehicle, st = turns
    model = stability.TurnModel.of(vehicle)
    x = stability.turn_state(st)
    tau, T_r, T_f = stability.held_inputs(model, x)
    R, loads, _ = turn_dynamics.residual(model, x, np.zeros_like(x), (tau, T_r, T_f))
    f = st.fields
    weight = (model.c["m_r"] + model.c["m_f"]) * 9.81
    # Kane rows (N or N m) and tyre-lag rows (N m/s) against the weight: the solver's 1e-9
    assert np.abs(R[:, 2:7]).max() < 1e-8 * weight
    assert np.abs(R[:, 7:] / x[:, 2:3]).max() < 1e-8 * weight
    np.testing.assert_allclose(tau, f["steering_torque"], rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(loads[0], f["N_f"], rtol=1e-9)
    np.testing.assert_allclose(loads[1], f["N_r"], rtol=1e-9)
    Q, (tyre, _) = turn_dynamics.kane_at_loads(model, x, np.zeros_like(x), (tau, T_r, T_f))
    np.testing.assert_allclose(tyre["r"]["S"], f["S_r"], rtol=1e-7)


def test_a_wrong_state_is_not_an_equilibrium(turns):
    vehicle, st = turns
    model = stability.TurnModel.of(vehicle)
    x = stability.turn_state(st)
    x[:, 1] *= 1.01                                    # one per cent more steer
    torques = stability.held_inputs(model, x)
    R = turn_dynamics.residual(model, x, np.zeros_like(x), torques)[0]
    assert np.abs(R[:, 3:7]).max() > 1e-3


@pytest.mark.parametrize("speed", [5.0, 15.0, 30.0])
def test_zero_roll_is_the_straight_running_model(speed):
    vehicle = _knife_edge()
    model = stability.TurnModel.of(vehicle)
    x = stability.straight_state([speed])
    torques = stability.held_inputs(model, x)
    part2 = _eigs(stability.state_matrices(vehicle, [speed])[0][0])
    held, names = stability.turn_state_matrices(model, x, torques, "speed")
    assert names == ("phi", "delta", "v", "r", "phi_dot", "delta_dot", "F_f", "F_r")
    got = _eigs(held[0])
    assert np.abs(got - part2).max() < 1e-6 * np.abs(part2).max(), (got, part2)
    free = _eigs(stability.turn_state_matrices(model, x, torques, "torque")[0][0])
    zero = np.argmin(np.abs(free))
    assert abs(free[zero]) < 1e-9                       # the speed: a family of straight runs
    assert np.abs(np.sort_complex(np.delete(free, zero)) - part2).max() < 1e-6 * np.abs(
        part2).max()


def test_the_crown_radius_changes_straight_running():
    """With the toroidal tyres and tyre moments of the real file the modes differ from part 2's
    knife edge: the comparison above is not passing by construction."""
    vehicle = load_vehicle("grand_king")
    model = stability.TurnModel.of(vehicle)
    x = stability.straight_state([20.0])
    held = stability.turn_state_matrices(model, x, stability.held_inputs(model, x), "speed")[0]
    part2 = _eigs(stability.state_matrices(vehicle, [20.0])[0][0])
    assert np.abs(_eigs(held[0]) - part2).max() > 1e-3


def test_a_small_roll_is_close_to_straight_running():
    vehicle = load_vehicle("grand_king")
    model = stability.TurnModel.of(vehicle)
    V = 60 / 3.6
    straight = stability.straight_state([V])
    S0 = stability.turn_state_matrices(model, straight, stability.held_inputs(model, straight),
                                       "speed")[0][0]
    gaps = []
    for roll in (1.0, 0.25):
        st = stability.steady_turns(vehicle, roll, np.array([V]), phi10_deg=np.inf)
        x = stability.turn_state(st)
        S = stability.turn_state_matrices(model, x, stability.held_inputs(model, x), "speed")[0]
        gaps.append(np.abs(_eigs(S[0]) - _eigs(S0)).max())
    assert gaps[1] < gaps[0] / 2, gaps                  # converging as the roll shrinks
    assert gaps[1] < 0.05, gaps


def test_the_jacobian_does_not_depend_on_the_step(turns, monkeypatch):
    vehicle, st = turns
    model = stability.TurnModel.of(vehicle)
    x = stability.turn_state(st)
    torques = stability.held_inputs(model, x)
    first = stability.turn_state_matrices(model, x, torques)[0]
    monkeypatch.setattr(turn_linear, "STEP", 4 * turn_linear.STEP)
    second = stability.turn_state_matrices(model, x, torques)[0]
    for a, b in zip(first, second, strict=True):
        ea, eb = _eigs(a), _eigs(b)
        assert np.abs(ea - eb).max() < 1e-5 * np.abs(ea).max()


def test_modes_of_a_turn_are_named():
    vehicle = load_vehicle("grand_king")
    rows = stability.turn_rows(vehicle, 20.0, [60.0, 100.0])
    for kmh in (60.0, 100.0):
        names = [n for k, n, _, _ in rows if k == kmh]
        assert names.count("weave") == 2 and names.count("wobble") == 2, names
        assert names.count("speed") == 1 and len(names) == 9, names
        weave = [v for k, n, v, _ in rows if k == kmh and n == "weave" and v.imag > 0][0]
        wobble = [v for k, n, v, _ in rows if k == kmh and n == "wobble" and v.imag > 0][0]
        assert 1.0 < abs(weave.imag) / (2 * np.pi) < 4.0
        assert 4.0 < abs(wobble.imag) / (2 * np.pi) < 12.0
    held = stability.turn_rows(vehicle, 20.0, [60.0], hold="speed")
    assert len(held) == 8 and "speed" not in [n for _, n, _, _ in held]


def _rows(capsys, argv):
    assert main(argv) == 0
    captured = capsys.readouterr()
    return list(csv.DictReader(io.StringIO(captured.out))), captured.err


def test_cli_turn(capsys):
    rows, err = _rows(capsys, ["modes", "grand_king", "--speed", "20:140:60", "--roll", "20"])
    assert [float(r["speed_kmh"]) for r in rows] == [20.0] * 9 + [80.0] * 9 + [140.0] * 9
    assert {r["roll_deg"] for r in rows} == {"20"}
    for r in rows:
        s = complex(float(r["real"]), float(r["imag"]))
        assert float(r["damping_ratio"]) == pytest.approx(-s.real / abs(s))


def test_cli_invalid_turns_are_marked_not_numbered(capsys):
    rows, err = _rows(capsys, ["modes", "grand_king", "--speed", "20:140:60", "--roll", "45"])
    assert len(rows) == 3 and {r["mode"] for r in rows} == {"invalid"}
    assert all(r["real"] == "" and r["damping_ratio"] == "" for r in rows)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "roll 45 deg: no valid steady turn" in lines[0]


@pytest.mark.parametrize("argv, message", [
    (["--roll=-5"], "expected a roll >= 0"),
    (["--roll", "5", "--hold", "brake"], "invalid choice: 'brake'"),
])
def test_cli_bad_turn_input_is_one_line(capsys, argv, message):
    assert main(["modes", "grand_king", *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
