"""The steady turn and its modes in the knife-edge, no-slip limit against an independent
reference (issue 26, part 3; docs/MODEL.md §14.6).

The reference (tests/reference/whipple_sympy.py) is the Whipple benchmark bicycle of Meijaard
et al. (2007) derived with sympy.physics.mechanics: four bodies with the parameters of the
paper's Table 1 written in that file, Kane's equations with the rolling constraints, its
nonlinear steady turn at a roll and speed (steer angle and steer torque solved so that every
acceleration vanishes) and the state matrix about it with the steer torque held (free rolling).
The project's side: the vehicle file tests/data/whipple_benchmark.yaml (the same machine lumped
into two assemblies), the solver's steady turn with rigid tyres, and the turn dynamics of
solver/studies/stability/turn_dynamics.py with rigid tyres (no lateral slip: the side forces are
constraint forces, the linearisation a pencil with 5 finite roots), torques held.

Measured (9 turns, 5/15/30 deg x 4/6/8 m/s): steer within 2e-8 deg, steer torque within 2e-9 N m
of the reference, the dynamics' own held steer torque within 1.1e-8 N m, eigenvalues within
2.7e-6 1/s (central differences of the geometry and of the residual, steps 1e-4). A 5 % change
of any one of 19 parameters of the vehicle file (masses, inertias, geometry) moves the
eigenvalues by at least 1.4e-3 1/s (I_xzf; most by 1e-2 to 0.4) and a 1 deg change of roll by
0.07 1/s. The elastic model with stiff tyres tends to the same limit, its errors falling as 1/k
with the stiffness factor k.
"""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
import yaml

from solver import load_vehicle
from solver.studies import stability
from solver.studies.stability import turn_dynamics, turn_linear
from solver.vehicle import vehicle_from_mapping

pytestmark = pytest.mark.slow         # the derivation takes 10-30 s

HERE = Path(__file__).parent
FILE = HERE / "data" / "whipple_benchmark.yaml"
ROLLS_DEG = (5.0, 15.0, 30.0)
SPEEDS = (4.0, 6.0, 8.0)
STEER_TOL_DEG = 1e-6      # measured 1.6e-8
TORQUE_TOL = 1e-7         # N m, measured 1.9e-9 (solver), 1.1e-8 (the dynamics' held torque)
EIG_TOL = 2e-5            # 1/s, measured 2.7e-6
# Meijaard et al. (2007), Table 2: weave (re, im), capsize, castering
TABLE_2 = {
    1.0: ((3.52696170990070, 0.80774027519930), -3.13423125066578, -7.11008014637442),
    5.0: ((-0.77534188219585, 4.46486771378823), -0.32286642900409, -14.07838969279822),
    10.0: ((-3.72016840437287, 10.90681139476287), 0.16105338653172, -24.62459635017404),
}


def _reference_module():
    spec = importlib.util.spec_from_file_location("whipple_sympy",
                                                  HERE / "reference" / "whipple_sympy.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def ref_module():
    return _reference_module()


@pytest.fixture(scope="module")
def whipple(ref_module):
    return ref_module.Whipple()


@pytest.fixture(scope="module")
def reference(whipple, ref_module):
    """The reference's steady turns: {(roll deg, V): (steer rad, torque, eigenvalues)}."""
    out = {}
    for roll in ROLLS_DEG:
        for V in SPEEDS:
            phi = np.radians(roll)
            guess = np.arctan(ref_module.W * 9.81 * np.tan(phi) / V**2) / np.cos(ref_module.LAM)
            steer, torque, x, _ = whipple.steady_turn(phi, V, guess)
            # solved for the roll and steer rows only: a free-rolling turn needs no drive, so
            # the rear wheel's acceleration vanishes by itself
            assert np.abs(whipple.rates(x, torque)).max() < 1e-10
            out[roll, V] = steer, torque, whipple.eigenvalues(x, torque)
    return out


@pytest.fixture(scope="module")
def bike():
    return load_vehicle(FILE)


def project(vehicle, roll_deg, speed):
    """The project's steady turn with rigid tyres and its modes, torques held: (steer deg,
    solver's steer torque, the dynamics' held steer torque, 5 eigenvalues)."""
    st = stability.steady_turns(vehicle, roll_deg, np.array([speed]), 90.0, tyres="rigid")
    assert st.fields["valid"].all()
    model = stability.TurnModel.of(vehicle, tyres="rigid")
    x = stability.turn_state(st)
    torques = stability.held_inputs(model, x)
    values = stability.turn_eigenvalues(model, x, torques)[0]
    return st.fields["steer_deg"][0], st.fields["steering_torque"][0], torques[0][0], values


def nearest_gap(want, got):
    """The largest distance from a wanted eigenvalue to the nearest one got (both ways)."""
    want, got = np.asarray(want), np.asarray(got)
    assert want.size == got.size
    return max(max(np.abs(got - w).min() for w in want), max(np.abs(want - g).min() for g in got))


@pytest.mark.parametrize("speed", sorted(TABLE_2))
def test_reference_upright_is_table_2(whipple, ref_module, speed):
    """At zero roll the reference's modes are the benchmark's, plus the speed's exact zero."""
    x = np.array([0.0, 0.0, 0.0, -speed / ref_module.R_R, 0.0])
    assert np.abs(whipple.rates(x, 0.0)).max() < 1e-12          # upright is an equilibrium
    weave, capsize, castering = TABLE_2[speed]
    want = [complex(*weave), complex(weave[0], -weave[1]), capsize, castering, 0.0]
    assert nearest_gap(want, whipple.eigenvalues(x, 0.0)) < 1e-7


def test_reference_state_matrix_does_not_depend_on_the_step(whipple):
    phi = np.radians(30.0)
    steer, torque, x, _ = whipple.steady_turn(phi, 6.0, 0.15)
    values = whipple.eigenvalues(x, torque)
    coarse = np.linalg.eigvals(whipple.state_matrix(x, torque, h=1e-5))
    assert nearest_gap(values, coarse) < 1e-7


def test_reference_yaw_drops_out(whipple):
    x = np.array([0.3, 0.2, 0.4, -15.0, -0.3])
    np.testing.assert_allclose(whipple.rates(x, 0.7, yaw=1.3), whipple.rates(x, 0.7),
                               rtol=0, atol=1e-11)


@pytest.mark.parametrize("roll", ROLLS_DEG)
@pytest.mark.parametrize("speed", SPEEDS)
def test_steady_turn_and_modes_are_the_references(bike, reference, roll, speed):
    steer, torque, want = reference[roll, speed]
    got_steer, got_torque, held_torque, got = project(bike, roll, speed)
    assert abs(got_steer - np.degrees(steer)) < STEER_TOL_DEG
    assert abs(got_torque - torque) < TORQUE_TOL
    assert abs(held_torque - torque) < TORQUE_TOL
    assert nearest_gap(want, got) < EIG_TOL, (want, got)
    # free rolling: one exact zero (the family of turns at this torque) in both
    assert np.abs(want).min() < 1e-8 and np.abs(got).min() < 1e-7


def test_the_modes_move_with_roll_and_speed(reference):
    """The comparison above is not passing because the modes hardly change: one roll's or one
    speed's modes are far (beyond 1000 x the tolerance) from every other's."""
    keys = sorted(reference)
    for i, a in enumerate(keys):
        for b in keys[i + 1:]:
            assert nearest_gap(reference[a][2], reference[b][2]) > 1000 * EIG_TOL, (a, b)


def test_a_wrong_roll_is_caught(bike, reference):
    got = project(bike, 14.0, 6.0)
    assert nearest_gap(reference[15.0, 6.0][2], got[3]) > 100 * EIG_TOL


@pytest.mark.parametrize("key", ["m_f", "I_xr", "I_xzf", "I_wf", "e_f", "a_n", "h_r",
                                 "epsilon_deg"])
def test_a_parameter_off_by_5_percent_is_caught(reference, key):
    data = yaml.safe_load(FILE.read_text(encoding="utf-8"))
    data[key] *= 1.05
    vehicle = vehicle_from_mapping(data)
    for roll in (5.0, 30.0):
        steer, torque, want = reference[roll, 6.0]
        got = project(vehicle, roll, 6.0)
        assert nearest_gap(want, got[3]) > 50 * EIG_TOL, (key, roll)


def nearest_split(want, got):
    """(the got eigenvalue nearest each wanted one, in order; the rest)."""
    rest, picked = list(got), []
    for w in want:
        picked.append(rest.pop(int(np.argmin(np.abs(np.array(rest) - w)))))
    return np.array(picked), np.array(rest)


@pytest.mark.parametrize("roll, speed", [(15.0, 6.0), (5.0, 8.0)])
def test_stiff_elastic_tyres_tend_to_the_reference(bike, reference, monkeypatch, roll, speed):
    """The limit from the model the CLI uses: Magic-Formula tyres whose cornering stiffness is
    k times the default (C_lambda_scale, camber stiffness kept, so the camber's slip shift
    falls as 1/k too) with the default relaxation length. The slips, the steady steer's error
    and the slow modes' errors fall as 1/k; the four other roots are the tyres' fast
    oscillations. Beyond k of about 100 the residual's default relative difference step (1e-4)
    is too coarse for the stiff force law (the error grows again, 2.3 1/s at k = 1000), so the
    step is 1e-6 here. Measured at 15 deg, 6 m/s (k = 30, 300): steer 4.8e-2, 4.8e-3 deg;
    eigenvalues 2.2e-2, 2.2e-3 1/s; at 5 deg, 8 m/s: 1.5e-2, 1.5e-3 deg; 5.9e-2, 5.9e-3 1/s."""
    monkeypatch.setattr(turn_linear, "STEP", 1e-6)
    steer, _, want = reference[roll, speed]
    steer_err, eig_err = [], []
    for k in (30.0, 300.0):
        vehicle = bike.with_params(C_lambda_scale_f=k, C_lambda_scale_r=k)
        st = stability.steady_turns(vehicle, roll, np.array([speed]), 90.0)
        assert st.fields["valid"].all()
        model = stability.TurnModel.of(vehicle)
        x = stability.turn_state(st)
        values = stability.turn_eigenvalues(model, x, stability.held_inputs(model, x))[0]
        slow, fast = nearest_split(want, values)
        assert np.abs(fast).min() > 5 * np.abs(want).max()          # the tyres' own modes
        steer_err.append(abs(st.fields["steer_deg"][0] - np.degrees(steer)))
        eig_err.append(np.abs(slow - want).max())
    assert 8 < steer_err[0] / steer_err[1] < 12, steer_err
    assert 6 < eig_err[0] / eig_err[1] < 14, eig_err
    assert eig_err[1] < 1e-2 and steer_err[1] < 1e-2


def test_rigid_tyres_are_an_equilibrium_without_slip(bike):
    """The solver's rigid-tyre turn satisfies every row of the rigid dynamics, the side forces
    being the constraint's (the contacts' lateral velocities vanish)."""
    st = stability.steady_turns(bike, 20.0, np.array([5.0, 7.0]), 90.0, tyres="rigid")
    model = stability.TurnModel.of(bike, tyres="rigid")
    x = stability.turn_state(st)
    torques = stability.held_inputs(model, x)
    R = turn_dynamics.residual(model, x, np.zeros_like(x), torques)[0]
    assert np.abs(R[:, 2:7]).max() < 1e-8 * 94 * 9.81
    assert np.abs(R[:, 7:]).max() < 1e-9
    held = stability.turn_eigenvalues(model, x, torques, "speed")
    assert held.shape == (2, 4)
    with pytest.raises(ValueError, match="expected one of elastic, rigid"):
        stability.TurnModel.of(bike, tyres="magic_formula")
