"""Linearising the steady turn: the state the solver returns as a point of the dynamics of
solver/studies/stability/turn_dynamics.py, the inputs held there, and the state matrix by
central differences of the nonlinear residual (docs/MODEL.md §14.6).

Conventions. `hold="torque"` (the default, free rolling): the steer torque and both wheels'
torques keep their steady values and the speed is free, x = STATE (9). `hold="speed"`: the
rear wheel's torque is whatever keeps the speed (a drive that holds it), x = STATE less u (8),
the structure of straight running (solver/studies/stability/linear_tyres.py).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from .turn_dynamics import STATE, TurnModel, kane_at_loads, residual

HOLDS = ("torque", "speed")
INFINITE = 1e6       # 1/s: a root of the rigid-tyre pencil beyond this is one of its infinite ones
STEP = 1e-4          # central-difference step, times each variable's scale (see variable_scales)


def straight_state(speeds_mps):
    """x of running straight and upright at each speed (no side force, no slip)."""
    V = np.atleast_1d(np.asarray(speeds_mps, float))
    x = np.zeros((V.size, 9))
    x[:, 2] = V
    return x


def turn_state(states):
    """x of the solver's steady turns (solver.states.States, flat): roll and steer as
    reported, the rear contact's velocity V (cos, sin) of its slip (the slip angle's sign from
    where the contact lies about the turn centre), the yaw rate and the side forces."""
    f = states.fields
    P = states.points["P_r"]
    lam_r = np.arctan2(P[:, 0], -P[:, 1])
    V = f["speed_mps"]
    zeros = np.zeros_like(V)
    return np.stack([np.radians(f["roll_deg"]), np.radians(f["steer_deg"]), V * np.cos(lam_r),
                     V * np.sin(lam_r), f["yaw_rate"], zeros, zeros, f["F_f"], f["F_r"]],
                    axis=1)


def held_inputs(model: TurnModel, x):
    """(tau, T_r, T_f) per row that make x an equilibrium: the u and steer rows vanish and the
    front wheel's longitudinal force is the solver's mu_f N_f (2.23). Everything is affine in
    the three torques, so four evaluations give the 3 x 3 system."""
    n = x.shape[0]
    xdot = np.zeros_like(x)

    def rows(torques):
        Q, (tyre, loads) = kane_at_loads(model, x, xdot, torques)
        return np.stack([Q[:, 0], Q[:, 4], tyre["f"]["S"] - model.c["mu_f"] * loads[0]], 1)

    zero, one = np.zeros(n), np.ones(n)
    base = rows([zero, zero, zero])
    K = np.stack([rows(t) - base for t in ([one, zero, zero], [zero, one, zero],
                                           [zero, zero, one])], axis=-1)
    solved = np.linalg.solve(K, -base[..., None])[..., 0]
    return solved[:, 0], solved[:, 1], solved[:, 2]


def variable_scales(x, model):
    """A natural size per variable, so one relative step suits them all."""
    V = np.maximum(np.abs(x[:, 2]), 1.0)
    weight = (model.c["m_r"] + model.c["m_f"]) * 9.81
    one = np.ones_like(V)
    return np.stack([one, one, V, V, one, one, one, weight * one, weight * one], axis=1)


def jacobians(model, x, torques, hold="torque"):
    """(A, E) of E dx' + A dx = 0 about each equilibrium row of x: (n, 9, 9) each, the
    derivatives of residual() in x and in x' by central differences (all 36 perturbed
    evaluations of all rows in one batch)."""
    if hold not in HOLDS:
        raise ValueError(f"hold {hold!r}: expected one of {', '.join(HOLDS)}")
    n, m = x.shape
    steps = STEP * variable_scales(x, model)
    xdot = np.zeros_like(x)
    X = np.repeat(x[:, None, :], 4 * m, axis=1)
    Xd = np.repeat(xdot[:, None, :], 4 * m, axis=1)
    for i in range(m):
        X[:, i, i] += steps[:, i]
        X[:, m + i, i] -= steps[:, i]
        Xd[:, 2 * m + i, i] += steps[:, i]
        Xd[:, 3 * m + i, i] -= steps[:, i]
    held = [np.repeat(np.asarray(t, float)[:, None], 4 * m, axis=1).ravel() for t in torques]
    R = residual(model, X.reshape(-1, m), Xd.reshape(-1, m), held,
                 hold_speed=hold == "speed")[0].reshape(n, 4 * m, m)
    A = np.swapaxes((R[:, :m] - R[:, m:2 * m]) / (2 * steps[:, :, None]), 1, 2)
    E = np.swapaxes((R[:, 2 * m:3 * m] - R[:, 3 * m:]) / (2 * steps[:, :, None]), 1, 2)
    return A, E


def state_matrices(model, x, torques, hold="torque"):
    """State matrices (n, k, k) of dx' = S dx and the names of x: all of STATE when the
    torques are held, STATE less u (its row and column) when the speed is held."""
    A, E = jacobians(model, x, torques, hold)
    keep = [i for i in range(9) if hold == "torque" or STATE[i] != "u"]
    A, E = A[:, keep][:, :, keep], E[:, keep][:, :, keep]
    return -np.linalg.solve(E, A), tuple(STATE[i] for i in keep)


def eigenvalues(model, x, torques, hold="torque"):
    """Eigenvalues (n, k) about each equilibrium row of x. Elastic tyres: those of
    state_matrices (k = 9 with the torques held, 8 with the speed held). Rigid tyres: the
    finite roots of det(A + s E) = 0; the side forces and the lateral and yaw speeds they fix
    give the pencil's four infinite roots, so k = 5 (torques held) or 4 (speed held), the
    states of the Whipple bicycle (roll, steer, their rates, and the speed when it is free)."""
    return eigenpairs(model, x, torques, hold)[0]


def eigenpairs(model, x, torques, hold="torque"):
    """(eigenvalues (n, k), right eigenvectors (n, m, k) over the m variables of x kept, as
    named by state_matrices), k as in eigenvalues()."""
    if not model.rigid:
        pairs = [scipy.linalg.eig(S) for S in state_matrices(model, x, torques, hold)[0]]
        return np.stack([p[0] for p in pairs]), np.stack([p[1] for p in pairs])
    A, E = jacobians(model, x, torques, hold)
    keep = [i for i in range(9) if hold == "torque" or STATE[i] != "u"]
    A, E = A[:, keep][:, :, keep], E[:, keep][:, :, keep]
    k = 5 if hold == "torque" else 4
    values = np.empty((x.shape[0], k), complex)
    vectors = np.empty((x.shape[0], len(keep), k), complex)
    for i, (a, e) in enumerate(zip(A, E, strict=True)):
        with np.errstate(divide="ignore", invalid="ignore"):
            roots, vec = scipy.linalg.eig(a, -e)
        finite = np.isfinite(roots) & (np.abs(roots) < INFINITE)
        if finite.sum() != k:
            raise ArithmeticError(f"rigid tyres: {finite.sum()} finite roots, expected {k}")
        values[i], vectors[i] = roots[finite], vec[:, finite]
    return values, vectors
