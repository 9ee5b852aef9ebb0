"""Steady-turn equilibrium (3.26)-(3.33) and the steering torque (3.35)-(3.42), in vector form.

The balances are written once as vectors about the turn centre C (forces, r x F, and the rate of
change of angular momentum omega x (J omega) plus the wheels' spin momentum). With a flat road
they expand term by term to the printed (3.27)-(3.33) and (3.36)-(3.42); the tests check this.
For a road banked by gamma the turn is a rigid rotation about the vertical: in road axes the
angular velocity is psi_n (0, tan gamma, 1) and gravity g (0, sin gamma, cos gamma), where psi_n
is the yaw rate about the road normal (so V = psi_n R_c in the road plane).

Everything inertial is proportional to psi_n^2 and every tyre force or moment is linear in
(N_f, N_r, F_f, F_r, S_r), so for a given configuration the six balances are a linear system
in y = (N_f, N_r, F_f, F_r, S_r, psi_n^2). The three force balances have unit coefficients on
N_r, F_r and S_r, and two of the moment balances do not contain F_f: eliminating in that order
leaves a 2 x 2 system in (N_f, psi_n^2), then F_f, then the rear forces, in closed form.

Vectors are component tuples (x, y, z) of arrays (see solver.kernel.geometry), for speed over
batches.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..base.rotations import cross
from . import quasi_steady
from .tyre import pneumatic_trail

G = 9.81
TORQUE_PARTS = ("gravity", "centripetal", "normal", "lateral", "longitudinal", "tyre_moment",
                "gyroscopic")


def centripetal(omega, r):
    """Acceleration per unit psi_n^2 of a point at r rotating with omega: w x (w x r)."""
    return cross(omega, cross(omega, r))


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@dataclass
class Placed:
    """The configuration placed about the turn centre C (component tuples)."""

    r_pr: tuple
    r_pf: tuple
    r_q: tuple
    r_gr: tuple
    r_gf: tuple
    spin_r: np.ndarray         # rear wheel spin rate per unit psi_n (negative forward)
    spin_f: np.ndarray
    tan_bank: float            # omega per unit psi_n is (0, tan_bank, 1)
    gravity: tuple             # g K
    r_a: tuple = None          # the aerodynamic pressure centre, when air is on

    def points(self):
        """The five points as stacked (n, 3) arrays."""
        names = {"P_r": self.r_pr, "P_f": self.r_pf, "Q": self.r_q, "G_r": self.r_gr,
                 "G_f": self.r_gf}
        if self.r_a is not None:
            names["A"] = self.r_a
        out = {}
        for name, vec in names.items():
            n = np.shape(vec[0])
            out[name] = np.stack([np.broadcast_to(c, n) for c in vec], axis=-1)
        return out


def place(geom, radius, sin_lam_r, cos_lam_r, bank):
    """Positions about C (3.19)-(3.25) and the kinematic rates (3.14)-(3.16), kappa = 0."""
    xr, yr = radius * sin_lam_r, -radius * cos_lam_r
    xf, yf = xr + geom.dX, yr + geom.dY
    # the front contact's in-plane velocity per unit psi_n is (-y, x): along the heading it rolls
    spin_f = (yf * geom.cos_Delta - xf * geom.sin_Delta) / geom.rolling_radius_f
    spin_r = -radius * cos_lam_r / geom.rolling_radius_r

    def about_c(vec):
        return (xr + vec[0], yr + vec[1], vec[2])

    return Placed(r_pr=(xr, yr, 0.0), r_pf=(xf, yf, 0.0), r_q=about_c(geom.q),
                  r_gr=about_c(geom.g_r), r_gf=about_c(geom.g_f), spin_r=spin_r,
                  spin_f=spin_f, tan_bank=float(np.tan(bank)),
                  gravity=(0.0, G * float(np.sin(bank)), G * float(np.cos(bank))),
                  r_a=None if geom.a is None else about_c(geom.a))


def _centripetal(tb, r):
    """w x (w x r) for w = (0, tb, 1), written out."""
    if tb == 0.0:
        return (-r[0], -r[1], 0.0)
    return (-(1 + tb * tb) * r[0], tb * r[2] - r[1], tb * r[1] - tb * tb * r[2])


def _omega_cross(tb, a):
    """w x a for w = (0, tb, 1)."""
    if tb == 0.0:
        return (-a[1], a[0], 0.0)
    return (tb * a[2] - a[1], a[0], -tb * a[0])


def body_momentum(axes, J, tb):
    """R J R^T w per unit psi_n (the body's angular momentum), R given by its columns and J by
    (J_xx, J_yy, J_zz, J_xy, J_xz, J_yz) in the body's axes."""
    w = [col[2] if tb == 0.0 else col[1] * tb + col[2] for col in axes]     # R^T w
    jxx, jyy, jzz, jxy, jxz, jyz = J
    jw = [jxx * w[0] + jxz * w[2], jyy * w[1], jxz * w[0] + jzz * w[2]]
    if not (isinstance(jxy, float) and jxy == 0.0 and isinstance(jyz, float) and jyz == 0.0):
        jw[0] = jw[0] + jxy * w[1]
        jw[1] = jw[1] + jxy * w[0] + jyz * w[2]
        jw[2] = jw[2] + jyz * w[1]
    return tuple(axes[0][i] * jw[0] + axes[1][i] * jw[1] + axes[2][i] * jw[2] for i in range(3))


def front_momentum(geom, pl, c, body=None):
    """Front body and front wheel spin angular momenta per unit psi_n (component tuples);
    `body` is the front body's, when already known (body_momenta)."""
    if body is None:
        body = body_momentum(geom.front_axes, c["J_f"], pl.tan_bank)
    spin = tuple(c["I_wf"] * pl.spin_f * a for a in geom.front_axes[1])
    return body, spin


def body_momenta(geom, c, tan_bank):
    """(rear body, front body) angular momenta per unit psi_n: they depend on the configuration
    only, so a caller evaluating several slips on one geometry computes them once."""
    return (body_momentum(geom.rear_axes, c["J_r"], tan_bank),
            body_momentum(geom.front_axes, c["J_f"], tan_bank))


def wheel_moment_coefficients(slip, camber, tyre):
    """Tyre moments (2.25)-(2.29) per unit load and force: M_y = a N, M_z = b F + c N."""
    return (-tyre["f_w"] * tyre["radius"],           # M_y = -f_w R N
            -pneumatic_trail(slip, tyre),            # -t_p F
            -tyre["M1"] * camber)                    # -M_Tz = -M1 gamma, M1 per unit N


@dataclass
class Balance:
    """The six balances' coefficients for one configuration (enough to solve and check)."""

    rows: tuple        # per balance: coefficients of (N_f, N_r, F_f, F_r, S_r, psi_n^2)
    rhs: tuple
    aero: tuple = None  # (force per unit psi_n^2 at A, drag and lift magnitudes per unit)


def balance(c, geom, pl, phi, lam_f, lam_r, accel=None, air_density=None, momenta=None):
    """A y = b: three forces (3.27)-(3.29) and three moments about C (3.31)-(3.33).

    Columns: N_f (with S_f = mu_f N_f and the moments M_yf, M_Tz), N_r, F_f, F_r, S_r and
    psi_n^2 (all inertial terms). The contact points lie in the road plane (z = 0), which
    leaves the moment columns of the tyre forces in the short closed forms below.
    `accel` (a_x per row) and the air (when the vehicle has it, at `air_density`) add the
    terms of solver.kernel.quasi_steady; without them the coefficients are exactly the thesis's.
    `momenta` is body_momenta(geom, c, pl.tan_bank), when already known.
    """
    tf, tr = c["tyre_f"], c["tyre_r"]
    my_f, mzF_f, mzN_f = wheel_moment_coefficients(lam_f, geom.beta, tf)
    my_r, mzF_r, mzN_r = wheel_moment_coefficients(lam_r, phi, tr)
    m_r, m_f, mu = c["m_r"], c["m_f"], c["mu_f"]
    cD, sD = geom.cos_Delta, geom.sin_Delta
    xf, yf = pl.r_pf[0], pl.r_pf[1]
    xr, yr = pl.r_pr[0], pl.r_pr[1]
    tb = pl.tan_bank
    a_r, a_f = _centripetal(tb, pl.r_gr), _centripetal(tb, pl.r_gf)
    acc = tuple(m_r * a + m_f * b for a, b in zip(a_r, a_f, strict=True))
    rear_body, front_body = body_momenta(geom, c, tb) if momenta is None else momenta
    front_body, front_spin = front_momentum(geom, pl, c, front_body)
    momentum = tuple(rear_body[i] + front_body[i] + front_spin[i]
                     + c["I_wr"] * pl.spin_r * geom.rear_axes[1][i] for i in range(3))
    linear = _cross(pl.r_gr, tuple(m_r * a for a in a_r))
    linear_f = _cross(pl.r_gf, tuple(m_f * a for a in a_f))
    spin_term = _omega_cross(tb, momentum)
    K = tuple(linear[i] + linear_f[i] + spin_term[i] for i in range(3))
    g = pl.gravity
    weight = -(m_r + m_f)
    moment_of = tuple(m_r * a + m_f * b for a, b in zip(pl.r_gr, pl.r_gf, strict=True))
    rows = (
        (mu * cD, 0.0, -sD, 0.0, 1.0, -acc[0]),
        (mu * sD, 0.0, cD, 1.0, 0.0, -acc[1]),
        (1.0, 1.0, 0.0, 0.0, 0.0, -acc[2]),
        (yf - my_f * sD, yr, 0.0, 0.0, 0.0, -K[0]),
        (-xf + my_f * cD, -xr + my_r, 0.0, 0.0, 0.0, -K[1]),
        (mu * (xf * sD - yf * cD) + mzN_f, mzN_r, xf * cD + yf * sD + mzF_f, xr + mzF_r, -yr,
         -K[2]),
    )
    # b: -(m g) for the forces, -(sum m r_G) x g for the moments
    rhs = (weight * g[0], weight * g[1], weight * g[2],
           -(moment_of[1] * g[2] - moment_of[2] * g[1]), moment_of[0] * g[2],
           -moment_of[0] * g[1])
    aero = None
    if pl.r_a is not None:        # external forces per unit psi_n^2 enter the s column with +
        force, drag, lift = quasi_steady.aero_force(c, pl, air_density)
        moment = _cross(pl.r_a, force)
        rows = tuple(row[:5] + (row[5] + extra,)
                     for row, extra in zip(rows, (*force, *moment), strict=True))
        aero = (force, drag, lift)
    if accel is not None:
        rhs = tuple(b + d for b, d in zip(rhs, quasi_steady.dalembert_rhs(c, pl, accel),
                                          strict=True))
    return Balance(rows=rows, rhs=rhs, aero=aero)


def solve_balance(bal):
    """(N_f, N_r, F_f, F_r, S_r, psi_n^2); rows with a singular system come back NaN."""
    (x0, _, x2, _, _, x5), (y0, _, y2, _, y4, y5), (_, _, _, _, _, z5) = bal.rows[:3]
    (a0, a1, _, _, _, a5), (b0, b1, _, _, _, b5), (c0, c1, c2, c3, c4, c5) = bal.rows[3:]
    rx, ry, rz, r3, r4, r5 = bal.rhs
    if not (isinstance(y4, float) and y4 == 0.0):
        # a front share of the longitudinal force (solver.kernel.quasi_steady): y row -= y4 x row
        y0, y2, y5, ry = y0 - y4 * x0, y2 - y4 * x2, y5 - y4 * x5, ry - y4 * rx
    # N_r = rz - N_f - z5 s, F_r = ry - y0 N_f - y2 F_f - y5 s, S_r = rx - x0 N_f - x2 F_f - x5 s
    p0, p2, q = a0 - a1, a5 - a1 * z5, r3 - a1 * rz
    s0, s2, t = b0 - b1, b5 - b1 * z5, r4 - b1 * rz
    with np.errstate(divide="ignore", invalid="ignore"):
        det = p0 * s2 - p2 * s0
        N_f = (q * s2 - p2 * t) / det
        s = (p0 * t - q * s0) / det
        rest = (c0 * N_f + c1 * (rz - N_f - z5 * s) + c3 * (ry - y0 * N_f - y5 * s)
                + c4 * (rx - x0 * N_f - x5 * s) + c5 * s)
        F_f = (r5 - rest) / (c2 - c3 * y2 - c4 * x2)
    N_r = rz - N_f - z5 * s
    F_r = ry - y0 * N_f - y2 * F_f - y5 * s
    S_r = rx - x0 * N_f - x2 * F_f - x5 * s
    y = [N_f, N_r, F_f, F_r, S_r, s]
    bad = ~np.isfinite(N_f + N_r + F_f + F_r + S_r + s)
    if bad.any():
        y = [np.where(bad, np.nan, v) for v in y]
    return y


def balance_residual(bal, y, weight, wheelbase):
    """Largest residual of (3.27)-(3.33) at y: forces over m g, moments over m g p."""
    worst = 0.0
    for i, (row, b) in enumerate(zip(bal.rows, bal.rhs, strict=True)):
        r = sum(a * v for a, v in zip(row, y, strict=True)) - b
        scale = weight if i < 3 else weight * wheelbase
        worst = np.maximum(worst, np.abs(r) / scale)
    return worst


def steering_torque_parts(c, geom, pl, N_f, F_f, s, lam_f, flip_tyre_moment=False, S_f=None):
    """The seven parts of tau (3.36)-(3.42): u_zf . M_tau, with moments taken about Q.

    `S_f` is the front longitudinal force (default mu_f N_f, the thesis's (2.23))."""
    u = geom.front_axes[2]
    m_f = c["m_f"]
    if S_f is None:
        S_f = c["mu_f"] * N_f
    arm_G = tuple(a - b for a, b in zip(pl.r_gf, pl.r_q, strict=True))
    arm_P = tuple(a - b for a, b in zip(pl.r_pf, pl.r_q, strict=True))
    a, b, cz = wheel_moment_coefficients(lam_f, geom.beta, c["tyre_f"])
    M_yf, M_zf = a * N_f, b * F_f + cz * N_f
    cD, sD = geom.cos_Delta, geom.sin_Delta
    e_lon, e_lat = (cD, sD, 0.0), (-sD, cD, 0.0)
    tb = pl.tan_bank
    body, spin = front_momentum(geom, pl, c)
    # about Q instead of C: the front's dK/dt less r_Q x (m_f a_Gf)
    inertial = tuple(x + y for x, y in zip(
        _cross(arm_G, tuple(m_f * v for v in _centripetal(tb, pl.r_gf))),
        _omega_cross(tb, body), strict=True))
    tyre_moment = -_dot(u, tuple(M_yf * e + (M_zf if i == 2 else 0.0)
                                 for i, e in enumerate(e_lat)))

    def along_u(force):
        return -_dot(u, _cross(arm_P, force))

    return {
        "gravity": -_dot(u, _cross(arm_G, tuple(m_f * gv for gv in pl.gravity))),   # (3.36)
        "centripetal": s * _dot(u, inertial),                                          # (3.37)
        "normal": along_u((0.0, 0.0, N_f)),                                            # (3.38)
        "lateral": along_u(tuple(F_f * e for e in e_lat)),                             # (3.39)
        "longitudinal": along_u(tuple(S_f * e for e in e_lon)),                        # (3.40)
        "tyre_moment": -tyre_moment if flip_tyre_moment else tyre_moment,              # (3.41)
        "gyroscopic": s * _dot(u, _omega_cross(tb, spin)),                             # (3.42)
    }


def quasi_steady_torque_parts(c, geom, pl, s, accel, bal):
    """The two parts the thesis has no use for (solver.kernel.quasi_steady), u_zf . M_tau about Q:
    `aerodynamic`, the front assembly's share of drag and lift at A, and `acceleration`, the
    d'Alembert force -m_f a_x X1 at G_f. Zero without air and at a_x = 0."""
    u = geom.front_axes[2]
    zeros = np.zeros(np.shape(s))
    parts = {"aerodynamic": zeros, "acceleration": zeros}
    if bal.aero is not None and np.any(np.asarray(c["aero_front_share"]) > 0):
        arm_A = tuple(a - b for a, b in zip(pl.r_a, pl.r_q, strict=True))
        share = tuple(c["aero_front_share"] * s * f for f in bal.aero[0])
        parts["aerodynamic"] = -_dot(u, _cross(arm_A, share)) + zeros
    if accel is not None:
        arm_G = tuple(a - b for a, b in zip(pl.r_gf, pl.r_q, strict=True))
        parts["acceleration"] = -_dot(u, _cross(arm_G, (-c["m_f"] * accel, 0.0, 0.0))) + zeros
    return parts


def with_brake_split(bal, geom, pl, brake):
    """The balance with the front share `brake` (per row) of the net longitudinal force."""
    k, (y4, c4) = quasi_steady.split_column(geom, pl, brake)
    rows = list(bal.rows)
    rows[1] = rows[1][:4] + (y4,) + rows[1][5:]
    rows[5] = rows[5][:4] + (c4,) + rows[5][5:]
    return Balance(rows=tuple(rows), rhs=bal.rhs), k
