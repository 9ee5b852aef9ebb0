"""Steady-turn equilibrium (3.26)-(3.33) and the steering torque (3.35)-(3.42), in vector form.

The balances are written once as vectors about the turn centre C (forces, r x F, and the rate of
change of angular momentum omega x (J omega) plus the wheels' spin momentum). With a flat road
they expand term by term to the printed (3.27)-(3.33) and (3.36)-(3.42); the tests check this.
For a road banked by gamma the turn is a rigid rotation about the vertical: in road axes the
angular velocity is psi_n (0, tan gamma, 1) and gravity g (0, sin gamma, cos gamma), where psi_n
is the yaw rate about the road normal (so V = psi_n R_c in the road plane).

Everything inertial is proportional to psi_n^2 and every tyre force or moment is linear in
(N_f, N_r, F_f, F_r, S_r), so for a given configuration the six balances are a linear system
in y = (N_f, N_r, F_f, F_r, S_r, psi_n^2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .rotations import cross, dot
from .tyre import pneumatic_trail

G = 9.81
Z = np.array([0.0, 0.0, 1.0])
Y = np.array([0.0, 1.0, 0.0])
X = np.array([1.0, 0.0, 0.0])


@dataclass
class Placed:
    """The configuration placed about the turn centre, with per-unit-yaw-rate inertial terms."""

    r_Pr: np.ndarray
    r_Pf: np.ndarray
    r_Q: np.ndarray
    r_Gr: np.ndarray
    r_Gf: np.ndarray
    e_lon: np.ndarray          # front wheel heading in the road plane
    e_lat: np.ndarray          # front wheel lateral direction in the road plane
    omega: np.ndarray          # angular velocity per unit psi_n
    gravity: np.ndarray        # g K
    spin_r: np.ndarray         # rear wheel spin rate per unit psi_n (negative forward)
    spin_f: np.ndarray


def place(geom, radius, lam_f, lam_r, bank):
    """Positions about C (3.19)-(3.25) and the kinematic rates (3.14)-(3.16), kappa = 0."""
    n = radius.shape
    r_Pr = np.stack([radius * np.sin(lam_r), -radius * np.cos(lam_r), np.zeros(n)], axis=-1)
    e_lon = np.stack([np.cos(geom.Delta), np.sin(geom.Delta), np.zeros(n)], axis=-1)
    e_lat = np.stack([-np.sin(geom.Delta), np.cos(geom.Delta), np.zeros(n)], axis=-1)
    omega = np.stack([np.zeros(n), np.full(n, np.tan(bank)), np.ones(n)], axis=-1)
    gravity = G * np.array([0.0, np.sin(bank), np.cos(bank)])
    r_Pf = r_Pr + geom.P_f
    in_plane_velocity_f = np.stack([-r_Pf[..., 1], r_Pf[..., 0], np.zeros(n)], axis=-1)
    spin_f = -dot(in_plane_velocity_f, e_lon) / geom.rolling_radius_f
    spin_r = -radius * np.cos(lam_r) / geom.rolling_radius_r
    return Placed(r_Pr=r_Pr, r_Pf=r_Pf, r_Q=r_Pr + geom.Q, r_Gr=r_Pr + geom.G_r,
                  r_Gf=r_Pr + geom.G_f, e_lon=e_lon, e_lat=e_lat, omega=omega,
                  gravity=np.broadcast_to(gravity, r_Pr.shape), spin_r=spin_r, spin_f=spin_f)


def centripetal(omega, r):
    """Acceleration per unit psi_n^2 of a point at r rotating with omega: w x (w x r)."""
    return cross(omega, cross(omega, r))


def body_rate_of_momentum(omega, R, J_body):
    """omega x (J omega) per unit psi_n^2 with J = R J_body R^T: the central part of dK/dt
    (2.47)-(2.50), evaluated as matrix-vector products."""
    in_body = (np.swapaxes(R, -1, -2) @ omega[..., None])
    return cross(omega, (R @ (J_body @ in_body))[..., 0])


def front_inertial_moment(pl, geom, m_f, I_wf, J_front):
    """The front assembly's dK/dt about C per unit psi_n^2, split (body, wheel spin)."""
    body = (cross(pl.r_Gf, m_f * centripetal(pl.omega, pl.r_Gf))
            + body_rate_of_momentum(pl.omega, geom.R_f, J_front))
    spin = cross(pl.omega, I_wf * pl.spin_f[..., None] * geom.axle_f)
    return body, spin


def wheel_moment_coefficients(slip, camber, tyre):
    """Tyre moments (2.25)-(2.29) per unit load and force: M_y = a N, M_z = b F + c N."""
    return (-tyre["f_w"] * tyre["radius"],           # M_y = -f_w R N
            -pneumatic_trail(slip, tyre),            # -t_p F
            -tyre["M1"] * camber)                    # -M_Tz = -M1 gamma, M1 per unit N


def tyre_moment_coefficients(geom, phi, lam_f, lam_r, tf, tr):
    """The coefficients of both wheels, front camber beta, rear camber phi."""
    my_f, mzF_f, mzN_f = wheel_moment_coefficients(lam_f, geom.beta, tf)
    my_r, mzF_r, mzN_r = wheel_moment_coefficients(lam_r, phi, tr)
    return {"My_f": my_f, "Mz_f_F": mzF_f, "Mz_f_N": mzN_f,
            "My_r": my_r, "Mz_r_F": mzF_r, "Mz_r_N": mzN_r}


def balance_system(vehicle, geom, pl, phi, lam_f, lam_r, tf, tr):
    """A y = b: three forces (3.27)-(3.29) and three moments about C (3.31)-(3.33).

    Columns: N_f (with S_f = mu_f N_f and the moments M_yf, M_Tz), N_r, F_f, F_r, S_r and
    psi_n^2 (all inertial terms). The contact points lie in the road plane (z = 0), which
    leaves the moment columns of the tyre forces in the short closed forms filled in below.
    """
    v = vehicle.params
    m_r, m_f, mu_f = vehicle.rear.mass, v["m_f"], v["mu_f"]
    k = tyre_moment_coefficients(geom, phi, lam_f, lam_r, tf, tr)
    n = phi.shape[0]
    cD, sD = pl.e_lon[:, 0], pl.e_lon[:, 1]
    xf, yf = pl.r_Pf[:, 0], pl.r_Pf[:, 1]
    xr, yr = pl.r_Pr[:, 0], pl.r_Pr[:, 1]
    A = np.zeros((n, 6, 6))
    # N_f: force (mu cD, mu sD, 1); moment r_Pf x that + M_yf e_lat + M_zf,N k
    A[:, 0, 0], A[:, 1, 0], A[:, 2, 0] = mu_f * cD, mu_f * sD, 1.0
    A[:, 3, 0] = yf - k["My_f"] * sD
    A[:, 4, 0] = -xf + k["My_f"] * cD
    A[:, 5, 0] = mu_f * (xf * sD - yf * cD) + k["Mz_f_N"]
    # N_r
    A[:, 2, 1] = 1.0
    A[:, 3, 1], A[:, 4, 1], A[:, 5, 1] = yr, -xr + k["My_r"], k["Mz_r_N"]
    # F_f along e_lat = (-sD, cD, 0)
    A[:, 0, 2], A[:, 1, 2] = -sD, cD
    A[:, 5, 2] = xf * cD + yf * sD + k["Mz_f_F"]
    # F_r along Y, S_r along X (rear heading)
    A[:, 1, 3], A[:, 5, 3] = 1.0, xr + k["Mz_r_F"]
    A[:, 0, 4], A[:, 5, 4] = 1.0, -yr
    acc = m_r * centripetal(pl.omega, pl.r_Gr) + m_f * centripetal(pl.omega, pl.r_Gf)
    front_body, front_spin = front_inertial_moment(pl, geom, m_f, v["I_wf"],
                                                   vehicle.front_tensor())
    rear = (cross(pl.r_Gr, m_r * centripetal(pl.omega, pl.r_Gr))
            + body_rate_of_momentum(pl.omega, geom.R_r, vehicle.rear.inertia_array)
            + cross(pl.omega, v["I_wr"] * pl.spin_r[..., None] * geom.axle_r))
    A[:, :3, 5] = -acc
    A[:, 3:, 5] = -(rear + front_body + front_spin)
    b = np.empty((n, 6))
    b[:, :3] = -(m_r + m_f) * pl.gravity
    b[:, 3:] = -(cross(pl.r_Gr, m_r * pl.gravity) + cross(pl.r_Gf, m_f * pl.gravity))
    return A, b


def solve_balance(A, b):
    """The six unknowns y (n, 6); rows with a singular system come back NaN.

    The force rows have unit coefficients on N_r (Z), F_r (Y) and S_r (X), so those three are
    eliminated exactly and the moments leave a 3x3 system in (N_f, F_f, psi_n^2), solved by
    Cramer's rule: much cheaper over a batch than one LAPACK call per state.
    """
    f, m = A[:, :3, :], A[:, 3:, :]
    bf, bm = b[:, :3], b[:, 3:]
    # columns of the rear unknowns: N_r -> index 1 (Z row), F_r -> 3 (Y row), S_r -> 4 (X row)
    rear = {1: 2, 3: 1, 4: 0}
    keep = (0, 2, 5)
    reduced = [m[:, :, j] - sum(m[:, :, c] * f[:, row, j, None] for c, row in rear.items())
               for j in keep]
    rhs = bm - sum(m[:, :, c] * bf[:, row, None] for c, row in rear.items())
    c0, c1, c2 = reduced
    with np.errstate(divide="ignore", invalid="ignore"):
        det = dot(c0, cross(c1, c2))
        solution = [dot(rhs, cross(c1, c2)) / det, dot(c0, cross(rhs, c2)) / det,
                    dot(c0, cross(c1, rhs)) / det]
    y = np.empty(b.shape)
    for j, value in zip(keep, solution, strict=True):
        y[:, j] = value
    for c, row in rear.items():
        y[:, c] = bf[:, row] - sum(f[:, row, j] * y[:, j] for j in keep)
    y[~np.isfinite(y).all(axis=1)] = np.nan
    return y


def steering_torque_parts(vehicle, geom, pl, forces, s, lam_f, tf, flip_tyre_moment=False):
    """The seven parts of tau (3.36)-(3.42): u_zf . M_tau, with moments taken about Q."""
    v = vehicle.params
    u = geom.steer_axis
    m_f = v["m_f"]
    N_f, F_f = forces["N_f"], forces["F_f"]
    S_f = v["mu_f"] * N_f
    arm_G = pl.r_Gf - pl.r_Q
    arm_P = pl.r_Pf - pl.r_Q
    a, b, c = wheel_moment_coefficients(lam_f, geom.beta, tf)
    M_yf, M_zf = a * N_f, b * F_f + c * N_f
    s_ = s[..., None]
    # about Q instead of C: take away r_Q x (m_f a_Gf) from the front's dK/dt
    body, spin = front_inertial_moment(pl, geom, m_f, v["I_wf"], vehicle.front_tensor())
    inertial = s_ * (body - cross(pl.r_Q, m_f * centripetal(pl.omega, pl.r_Gf)))
    spin = s_ * spin
    tyre_moment = -dot(u, M_yf[..., None] * pl.e_lat + M_zf[..., None] * Z)
    parts = {
        "gravity": -dot(u, cross(arm_G, m_f * pl.gravity)),                 # (3.36)
        "centripetal": dot(u, inertial),                                       # (3.37)
        "normal": -dot(u, cross(arm_P, N_f[..., None] * Z)),                # (3.38)
        "lateral": -dot(u, cross(arm_P, F_f[..., None] * pl.e_lat)),       # (3.39)
        "longitudinal": -dot(u, cross(arm_P, S_f[..., None] * pl.e_lon)),  # (3.40)
        "tyre_moment": -tyre_moment if flip_tyre_moment else tyre_moment,      # (3.41)
        "gyroscopic": dot(u, spin),                                            # (3.42)
    }
    return parts
