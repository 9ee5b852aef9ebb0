"""Air and longitudinal acceleration in the steady-turn balances (issue 14).

The thesis holds speed constant and has no air. Both enter the same linear system of
solver.kernel.equilibrium, y = (N_f, N_r, F_f, F_r, X, s = psi_n^2), without changing its shape:

- **Aerodynamic forces** act at the pressure centre A, a point of the rear frame placed like
  G_r (`b_a` ahead of the rear contact, `h_a` up, upright). A moves with psi_n (w x r_A),
  w = (0, tan bank, 1) per unit psi_n, in still air. Per unit s the drag is
  -1/2 rho CxA |w x r_A| (w x r_A) and the lift 1/2 rho CzA |w x r_A|^2 along the road normal
  (up, -z): both go into the s column, the forces into the force rows and r_A x F into the
  moment rows. The whole-vehicle balance does not depend on which body carries them; the
  steering torque does. The rear frame carries all of it unless the vehicle key
  `aero_front_share` (default 0) gives the front assembly a share (acting at A as well: a
  fairing on the fork), which is then the `aerodynamic` part of the steering torque.
- **Longitudinal acceleration** a_x (m/s^2, negative = braking) along the rear frame's heading
  X1: quasi-steady, so the d'Alembert forces -m_i a_x X1 at each centre of mass enter the
  right-hand side (constant, not per psi_n^2). Left out: the angular accelerations a changing
  speed implies (d psi_n/dt, the wheels' spin acceleration and its reaction torque), and the
  small angle between X1 and each centre of mass's own velocity. This is the model in which
  the load transfer is exactly m a_x h_G / p (tests/test_solver_quasi_steady.py).
- **Braking split.** Column 4 is the net longitudinal tyre force X (beyond the front rolling
  resistance mu_f N_f). Where a_x < 0 and the state needs a net retarding force (X < 0), the
  front takes `brake_front_fraction` b of it: S_f = mu_f N_f + b X along the front heading,
  S_r = (1 - b) X. Otherwise the rear alone drives or holds (b = 0: engine braking, as at
  constant speed). A horizontal force at a contact point only has a yaw moment, so the x, y
  force rows and the yaw row change; the column is normalised to 1 in the x row
  (X' = k X, k = 1 - b + b cos Delta), which leaves a y-row coefficient that
  solver.kernel.equilibrium.solve_balance eliminates.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..vehicle.keys import properties
from .tyre import peak_force

AIR_DENSITY_KG_M3 = 1.2      # dry air at 20 deg C, 1013 hPa (the config schema's default too)
VEHICLE_KEYS = ("CxA", "CzA", "b_a", "h_a", "aero_front_share", "brake_front_fraction")
EXTRA_TORQUE_PARTS = ("aerodynamic", "acceleration")


@lru_cache(maxsize=1)
def vehicle_defaults():
    """The defaults of the optional aerodynamic and braking keys: the vehicle schema's."""
    props = properties()
    return {k: float(props[k]["default"]) for k in VEHICLE_KEYS if "default" in props[k]}


def constants(v):
    """The kernel constants of the aerodynamic and braking keys of a parameter mapping."""
    d = vehicle_defaults()
    get = {k: v.get(k, d.get(k, 0.0)) for k in VEHICLE_KEYS}
    on = bool(np.any(np.asarray(get["CxA"]) > 0) or np.any(np.asarray(get["CzA"]) > 0))
    return {"aero": on, "CxA": get["CxA"], "CzA": get["CzA"],
            "pressure_centre": (get["b_a"], 0.0, -get["h_a"]),
            "aero_front_share": get["aero_front_share"],
            "brake_front_fraction": get["brake_front_fraction"]}


def aero_force(c, pl, air_density):
    """Drag plus lift per unit psi_n^2 at A, and drag and lift magnitudes per unit psi_n^2."""
    tb = pl.tan_bank
    r = pl.r_a
    v = (tb * r[2] - r[1], r[0], -tb * r[0]) if tb != 0.0 else (-r[1], r[0], 0.0)   # w x r_A
    speed2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    speed = np.sqrt(speed2)
    q_drag = 0.5 * air_density * c["CxA"]
    lift = 0.5 * air_density * c["CzA"] * speed2
    force = (-q_drag * speed * v[0], -q_drag * speed * v[1], -q_drag * speed * v[2] - lift)
    return force, q_drag * speed2, lift


def dalembert_rhs(c, pl, accel):
    """What -m_i a_x X1 at G_r and G_f adds to the six right-hand sides (moved to the right)."""
    m_r, m_f = c["m_r"], c["m_f"]
    m = m_r + m_f
    ry = m_r * pl.r_gr[1] + m_f * pl.r_gf[1]
    rz = m_r * pl.r_gr[2] + m_f * pl.r_gf[2]
    # b -= F_d and b -= r x F_d with F_d = -m a X1, r x X1 = (0, r_z, -r_y)
    return (m * accel, 0.0, 0.0, 0.0, accel * rz, -accel * ry)


def split_column(geom, pl, brake):
    """Column 4 of (x, y, yaw) rows for the front share `brake` of X, normalised to 1 in the
    x row, and the factor k with X' = k X."""
    cD, sD = geom.cos_Delta, geom.sin_Delta
    xf, yf = pl.r_pf[0], pl.r_pf[1]
    yr = pl.r_pr[1]
    k = 1.0 - brake + brake * cD
    return k, (brake * sD / k, (brake * (xf * sD - yf * cD) - (1.0 - brake) * yr) / k)


def friction_use(F, S, Fz, camber, tyre):
    """(F / D_y)^2 + (S / D_x)^2 per tyre, > 1 outside its friction ellipse.

    The semi-axes are the Magic Formula's own peaks at that load and camber: D_x = D0
    (2.32), the longitudinal force that leaves no lateral force (D = sqrt(D0^2 - S^2) = 0,
    (2.33)), and D_y = D0 + d6 F_z |camber|, the lateral peak with the camber shift S_V (2.36)
    at S = 0. D_x = D_y but for that shift (no longitudinal data in the thesis). Any state on
    the Magic-Formula curve is inside: |F| <= D + |S_V| = D D_y / D0 with D / D0 =
    sqrt(1 - (S / D0)^2); the check names the states whose forces no tyre can give.
    """
    D0 = peak_force(Fz, camber, tyre)
    D_y = D0 + tyre["d6"] * Fz * np.abs(camber)
    with np.errstate(invalid="ignore", divide="ignore"):
        return (F / D_y) ** 2 + (S / D0) ** 2


ELLIPSE_ROUNDING = 1e-9     # a state at the Magic Formula's peak sits on the ellipse


def accel_limit_mps2(c, G):
    """|a_x| no tyre pair can give at zero roll: the larger peak friction d4 times g."""
    return G * float(max(np.max(c["tyre_f"]["d4"]), np.max(c["tyre_r"]["d4"])))
