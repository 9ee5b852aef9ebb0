"""Vehicle parameters as the flat numbers the solver kernel reads.

`kernel_constants(vehicle)` turns a validated `Vehicle` into a dict of floats (derived
quantities included: caster sines, crown radii, the rear body's centre of mass and tensor, the
tyre coefficients). A batch is the same dict with arrays in place of some floats: every
expression of the kernel is elementwise, so arrays that broadcast against the state arrays
solve many vehicles in one call (solver.kernel.batch).
"""

from __future__ import annotations

import numpy as np

from ..vehicle.upright import front_com_upright, q_upright_x, steering_axis_x
from . import quasi_steady
from .tyre import tyre_constants


def kernel_constants_from_params(v, rear_extra=None):
    """Constants from a parameter mapping (floats or arrays). `rear_extra` gives what the flat
    keys cannot hold for an edited rear body: (y of the centre of mass, J_xy, J_yz)."""
    eps = np.radians(v["epsilon_deg"])
    se, ce = np.sin(eps), np.cos(eps)
    cy, jxy, jyz = rear_extra if rear_extra is not None else (0.0, 0.0, 0.0)
    x_gf, h_f = front_com_upright(v)
    c = {
        "sin_eps": se, "cos_eps": ce, "p": v["p"], "r_f": v["r_f"], "r_r": v["r_r"],
        "rho_f": v["rho_f"], "rho_r": v["rho_r"], "t_f": v["r_f"] - v["rho_f"],
        "t_r": v["r_r"] - v["rho_r"], "l1": v["r_f"] * se - v["a_n"],
        "ground_trail": v["a_n"] / ce,
        "q_x": q_upright_x(v), "q_axis_x": steering_axis_x(v, v["h_q"]), "q_z": -v["h_q"],
        "b_f": v["p"] - x_gf, "h_f": h_f,
        # G_f from Q: l_z along the steering axis (se, 0, ce), e_f normal to it (ce, 0, -se)
        "gf_axis_x": v["l_z"] * se + v["e_f"] * ce, "gf_axis_z": v["l_z"] * ce - v["e_f"] * se,
        "m_f": v["m_f"], "m_r": v["m_r"], "com_r": (v["b_r"], cy, -v["h_r"]),
        # central tensors in their own frames (off-diagonal = minus the product of inertia)
        "J_r": (v["I_xr"], v["I_yr"], v["I_zr"], -jxy, -v["I_xzr"], -jyz),
        "J_f": (v["I_xf"], v["I_yf"], v["I_zf"], 0.0, -v["I_xzf"], 0.0),
        "I_wf": v["I_wf"], "I_wr": v["I_wr"], "mu_f": v["mu_f"],
        "tyre_f": tyre_constants(v, "f"), "tyre_r": tyre_constants(v, "r"),
        **quasi_steady.constants(v),       # air and braking (issue 14): off by default
    }
    return c


def kernel_constants(vehicle):
    """Constants of one validated vehicle (its edited rear body included)."""
    rear = vehicle.rear
    J = rear.inertia_array
    v = {**vehicle.params, "m_r": rear.mass, "b_r": rear.com[0], "h_r": -rear.com[2],
         "I_xr": J[0, 0], "I_yr": J[1, 1], "I_zr": J[2, 2], "I_xzr": -J[0, 2]}
    return kernel_constants_from_params(v, (rear.com[1], -J[0, 1], -J[1, 2]))
