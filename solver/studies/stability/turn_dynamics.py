"""The nonlinear equations of motion of the steady-turn model, as a residual R(x, x') = 0
(issue 26 part 3, docs/MODEL.md §14.6). The steady solver has only the equilibrium equations;
these add the dynamics, so that the turn can be linearised numerically about what it returns.

State x = (phi, delta, u, v, r, phi', delta', F_f, F_r): roll and steer, the velocity (u, v)
of the rear contact point along and across the rear heading, the yaw rate r, the roll and steer
rates and the two side forces. Positions are those of the solver's exact geometry
(solver/kernel/geometry.py: toroidal tyres, pitch found so both tyres touch the road), relative
to the rear contact point in axes that turn with the rear heading; x and y of the machine and
its heading are cyclic and left out.

Kane's equations, numerically: each body's velocity and angular velocity are linear in the
generalised speeds (u, v, r, phi', delta') with coefficients from the geometry (central
differences in roll and steer), and each wheel rolls without longitudinal slip, so its spin
follows from the motion of its frame. Two more directions that break the contact constraints
(a vertical lift, a pitch about the rear axle) give the equations that fix the normal loads,
which the tyre law needs. Momenta are those of the solver (each assembly's tensor with its
wheel, plus I_w times the spin relative to the frame), so the steady turn the solver returns is
an equilibrium here (tests/test_stability_turn.py). Terms quadratic in the roll and steer
rates (second derivatives of the geometry times rate x rate) are left out: they and their
first derivatives vanish where both rates are zero, as in every steady turn, so the Jacobian
there is exact.

Forces: gravity; at each contact the normal load N and the side force F (a state), the tyre
moments of the solver (rolling resistance -f_w r N about the lateral axis, -t_p F - M1 camber N
about the vertical); a torque T on each wheel from its frame (the drive, held or solved for);
the steer torque tau between the frames, and the steer damping. The longitudinal contact force
is the rolling constraint's; it is found from the wheel's spin balance and narrows the
Magic Formula's peak as in the solver. Each side force lags its steady value:
sigma F' = v_roll (F_ss(lambda, camber, N, S) - F), lambda the slip angle of the contact.

Rigid tyres (`TurnModel.of(..., tyres="rigid")`, the knife-edge no-slip limit): each contact
point's lateral velocity is zero instead, the side forces being the constraint's multipliers;
the residual is then a DAE (its two last rows hold no x'), linearised as a pencil
(turn_linear.eigenvalues).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...kernel.constants import kernel_constants
from ...kernel.equilibrium import G
from ...kernel.geometry import placement
from ...kernel.tyre import magic_formula, pneumatic_trail

TYRES = ("elastic", "rigid")
STATE = ("phi", "delta", "u", "v", "r", "phi_dot", "delta_dot", "F_f", "F_r")
GEOMETRY_STEP = 1e-4        # rad: central differences of the geometry in roll and steer
_Z = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class TurnModel:
    """A vehicle's constants for the dynamics, and the relaxation lengths and steer damping."""

    c: dict
    sigma_f: float
    sigma_r: float
    c_delta: float
    rigid: bool = False         # no lateral slip: the side forces are constraint forces

    @classmethod
    def of(cls, vehicle, steer_damping_Nms=0.0, tyres="elastic"):
        if tyres not in TYRES:
            raise ValueError(f"tyres {tyres!r}: expected one of {', '.join(TYRES)}")
        p = vehicle.params
        return cls(kernel_constants(vehicle), float(p.get("sigma_f", p["r_f"])),
                   float(p.get("sigma_r", p["r_r"])), float(steer_damping_Nms),
                   rigid=tyres == "rigid")


def _dot(a, b):
    return np.einsum("...i,...i->...", a, b)


def _matrix(J):
    xx, yy, zz, xy, xz, yz = (float(v) for v in J)
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


def _config(c, phi, delta):
    """Points (n, 3), frames (n, 3, 3) and each wheel's contact data for roll and steer."""
    geom = placement("exact", c, phi, delta)
    n = phi.shape[0]
    R_r, R_f = np.broadcast_to(geom.R_r, (n, 3, 3)), np.broadcast_to(geom.R_f, (n, 3, 3))
    a_r, a_f = R_r[:, :, 1], R_f[:, :, 1]
    P_r = np.zeros((n, 3))
    P_f = np.broadcast_to(geom.P_f, (n, 3))
    out = {"G_r": np.broadcast_to(geom.G_r, (n, 3)), "G_f": np.broadcast_to(geom.G_f, (n, 3)),
           "R_r": R_r, "R_f": R_f}
    for w, P, a in (("r", P_r, a_r), ("f", P_f, a_f)):
        k = np.sqrt(1.0 - a[:, 2] ** 2)
        down = (_Z - a[:, 2:3] * a) / k[:, None]        # in the wheel plane, toward the road
        W = P - c[f"rho_{w}"] * down - c[f"t_{w}"] * _Z  # the torus: centre line, then crown
        e_lon = np.stack([a[:, 1], -a[:, 0], np.zeros(n)], axis=-1) / k[:, None]
        d = P - W
        out.update({f"W_{w}": W, f"a_{w}": a, f"d_{w}": d, f"e_{w}": e_lon,
                    f"rho_{w}": _dot(e_lon, np.cross(a, d)),
                    f"camber_{w}": np.arcsin(np.clip(a[:, 2], -1.0, 1.0))})
    return out


def _with_derivatives(c, phi, delta, h=GEOMETRY_STEP):
    """The configuration and its derivatives in roll and steer (keys + '_phi', '_delta');
    for a frame R the derivative is its angular velocity per rate, vee(R' R^T)."""
    n = phi.shape[0]
    both = _config(c, np.concatenate([phi, phi + h, phi - h, phi, phi]),
                   np.concatenate([delta, delta, delta, delta + h, delta - h]))
    out = {}
    for key, value in both.items():
        base, pp, pm, dp, dm = (value[i * n:(i + 1) * n] for i in range(5))
        out[key] = base
        for name, hi, lo in (("phi", pp, pm), ("delta", dp, dm)):
            diff = (hi - lo) / (2 * h)
            if key.startswith("R_"):
                S = diff @ np.swapaxes(base, 1, 2)
                diff = 0.5 * np.stack([S[:, 2, 1] - S[:, 1, 2], S[:, 0, 2] - S[:, 2, 0],
                                       S[:, 1, 0] - S[:, 0, 1]], axis=-1)
            out[f"{key}_{name}"] = diff
    return out


def _zx(v):
    """z x v."""
    return np.stack([-v[..., 1], v[..., 0], np.zeros(v.shape[:-1])], axis=-1)


def generalised_forces(model, x, xdot, torques, loads=None):
    """Kane's generalised forces (n, 7) in the directions (u, v, r, phi', delta', lift, pitch),
    and the pieces the tyre law needs. `torques` = (tau, T_r, T_f) per row; `loads` (N_f, N_r)
    per row, default zero (the forces are affine in them)."""
    c = model.c
    phi, delta, u, v, r, pd, dd = (x[:, i] for i in range(7))
    ud, vd, rd, pdd, ddd = (xdot[:, i] for i in (2, 3, 4, 5, 6))
    F = {"f": x[:, 7], "r": x[:, 8]}
    tau, T = torques[0], {"r": torques[1], "f": torques[2]}
    n = phi.shape[0]
    loads = (np.zeros(n), np.zeros(n)) if loads is None else loads
    N = {"f": np.asarray(loads[0], float), "r": np.asarray(loads[1], float)}
    k = _with_derivatives(c, phi, delta)
    zero = np.zeros((n, 3))
    ex, ey = np.tile([1.0, 0.0, 0.0], (n, 1)), np.tile([0.0, 1.0, 0.0], (n, 1))
    z = np.tile(_Z, (n, 1))
    V_O = np.stack([u, v, np.zeros(n)], axis=-1)
    A_O = np.stack([ud, vd, np.zeros(n)], axis=-1) + r[:, None] * _zx(V_O)
    a_rear, W_rear = k["a_r"], k["W_r"]

    def point(key):
        X, Xp, Xd = k[key], k[f"{key}_phi"], k[f"{key}_delta"]
        rel = Xp * pd[:, None] + Xd * dd[:, None]
        vel = V_O + r[:, None] * _zx(X) + rel
        acc = (A_O + rd[:, None] * _zx(X) + 2 * r[:, None] * _zx(rel)
               + (r**2)[:, None] * _zx(_zx(X)) + Xp * pdd[:, None] + Xd * ddd[:, None])
        partial = [ex, ey, _zx(X), Xp, Xd, z, np.cross(a_rear, X - W_rear)]
        return vel, acc, partial

    def frame(w):
        Op, Od = k[f"R_{w}_phi"], k[f"R_{w}_delta"]
        rel = Op * pd[:, None] + Od * dd[:, None]
        omega = r[:, None] * z + rel
        omega_dot = rd[:, None] * z + Op * pdd[:, None] + Od * ddd[:, None] + r[:, None] * _zx(rel)
        return omega, omega_dot, [zero, zero, z, Op, Od, zero, a_rear]

    Q = np.zeros((n, 7))
    tyre = {}
    frames = {w: frame(w) for w in "rf"}
    for w, m, J, I_w in (("r", c["m_r"], c["J_r"], c["I_wr"]), ("f", c["m_f"], c["J_f"],
                                                                    c["I_wf"])):
        omega, omega_dot, Om = frames[w]
        _, a_G, V_G = point(f"G_{w}")
        v_W, a_W, V_W = point(f"W_{w}")
        a, d, e, rho = k[f"a_{w}"], k[f"d_{w}"], k[f"e_{w}"], k[f"rho_{w}"]
        # rolling without longitudinal slip: the wheel's contact point has no velocity along e
        v_P = v_W + np.cross(omega, d)
        spin = -_dot(e, v_P) / rho
        e_dot, d_dot = (k[f"{q}_{w}_phi"] * pd[:, None] + k[f"{q}_{w}_delta"] * dd[:, None]
                        + r[:, None] * _zx(vec) for q, vec in (("e", e), ("d", d)))
        rho_dot = k[f"rho_{w}_phi"] * pd + k[f"rho_{w}_delta"] * dd
        spin_dot = (-_dot(e_dot, v_P) - _dot(e, a_W + np.cross(omega_dot, d)
                                                + np.cross(omega, d_dot)) - spin * rho_dot) / rho
        spin_j = [-_dot(e, V_W[j] + np.cross(Om[j], d)) / rho for j in range(7)]
        R = k[f"R_{w}"]
        I = R @ _matrix(J) @ np.swapaxes(R, 1, 2)
        Iw = np.einsum("nij,nj->ni", I, omega)
        dH = (np.einsum("nij,nj->ni", I, omega_dot) + np.cross(omega, Iw)
              + I_w * (spin_dot[:, None] * a + spin[:, None] * np.cross(omega, a)))
        axial = I_w * (_dot(omega_dot, a) + spin_dot)      # the wheel's axial spin balance
        e_lat = _zx(e)
        camber = k[f"camber_{w}"]
        lam = np.arctan2(_dot(e_lat, v_P), _dot(e, v_P))
        tp = c[f"tyre_{w}"]
        M = ((-tp["f_w"] * tp["radius"] * N[w])[:, None] * e_lat
             + (-pneumatic_trail(lam, tp) * F[w] - tp["M1"] * camber * N[w])[:, None] * z)
        force = N[w][:, None] * z + F[w][:, None] * e_lat
        for j in range(7):
            P_j = V_W[j] + np.cross(Om[j], d) + spin_j[j][:, None] * np.cross(a, d)
            Q[:, j] += (_dot(m * G * z - m * a_G, V_G[j]) - _dot(dH, Om[j]) - axial * spin_j[j]
                        + _dot(force, P_j) + _dot(M, Om[j] + spin_j[j][:, None] * a)
                        + T[w] * spin_j[j])
        # the longitudinal force from the spin balance: I_w spin' = T + S rho + M . a
        tyre[w] = dict(lam=lam, camber=camber, v_roll=_dot(e, v_P), v_lat=_dot(e_lat, v_P),
                       S=(axial - T[w] - _dot(M, a)) / rho)
    axis = k["R_f"][:, :, 2]
    steer_rate = _dot(frames["f"][0] - frames["r"][0], axis)
    for j in range(7):
        Q[:, j] += (tau - model.c_delta * steer_rate) * _dot(frames["f"][2][j] - frames["r"][2][j],
                                                              axis)
    return Q, tyre


def _loads(model, x, xdot, torques):
    """Normal loads (N_f, N_r) from the two directions that break the contact constraints
    (the forces are affine in the loads: three evaluations give the 2 x 2 system)."""
    n = x.shape[0]
    Q0, _ = generalised_forces(model, x, xdot, torques)
    Qf, _ = generalised_forces(model, x, xdot, torques, (np.ones(n), np.zeros(n)))
    Qr, _ = generalised_forces(model, x, xdot, torques, (np.zeros(n), np.ones(n)))
    K = np.stack([Qf[:, 5:] - Q0[:, 5:], Qr[:, 5:] - Q0[:, 5:]], axis=-1)     # (n, 2, 2)
    loads = np.linalg.solve(K, -Q0[:, 5:, None])[..., 0]
    return loads[:, 0], loads[:, 1]


def residual(model, x, xdot, torques, hold_speed=False):
    """R(x, x') (n, 9): the two kinematic rows, Kane's five, the two tyre lags (with rigid
    tyres the two contacts' lateral velocities, m/s). With
    `hold_speed` the rear wheel's torque is whatever keeps u' as given (x' of u is then 0 by
    the caller), so the u row is used to find it and returns 0. Also returns the loads and the
    rear torque used."""
    torques = [np.broadcast_to(np.asarray(t, float), x.shape[:1]).copy() for t in torques]
    if hold_speed:
        # every force is affine in the rear torque: find the one that zeroes the u row
        Q0, _ = kane_at_loads(model, x, xdot, torques)
        shifted = [torques[0], torques[1] + 1.0, torques[2]]
        Q1, _ = kane_at_loads(model, x, xdot, shifted)
        torques[1] = torques[1] - Q0[:, 0] / (Q1[:, 0] - Q0[:, 0])
    Q, (tyre, loads) = kane_at_loads(model, x, xdot, torques)
    out = np.empty((x.shape[0], 9))
    out[:, 0] = xdot[:, 0] - x[:, 5]
    out[:, 1] = xdot[:, 1] - x[:, 6]
    out[:, 2:7] = Q[:, :5]
    for row, w, load, sigma in ((7, "f", loads[0], model.sigma_f), (8, "r", loads[1],
                                                                     model.sigma_r)):
        t = tyre[w]
        if model.rigid:
            out[:, row] = t["v_lat"]
            continue
        F_ss = magic_formula(-t["lam"], t["camber"], -load, t["S"], model.c[f"tyre_{w}"])[0]
        out[:, row] = sigma * xdot[:, row] - t["v_roll"] * (F_ss - x[:, row])
    return out, loads, torques[1]


def kane_at_loads(model, x, xdot, torques):
    """Generalised forces with the loads the constraint directions fix, and (tyre, loads)."""
    loads = _loads(model, x, xdot, torques)
    Q, tyre = generalised_forces(model, x, xdot, torques, loads)
    return Q, (tyre, loads)
