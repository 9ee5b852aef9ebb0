"""Where the upright vehicle's points are, from its flat parameters (floats or arrays).

These relations read the vehicle's own keys only (p, a_n, the caster, h_q, e_f, l_z), so the
loader's consistency checks and the kernel's constants use the same ones.
"""

from __future__ import annotations

import numpy as np


def front_com_upright(v):
    """G_f upright from Q, e_f and l_z (docs/MODEL.md §3.3): (forward, height) of the front mass.

    Q is taken on the steering axis at the height h_q: e_f is a distance from the axis, and
    some tables' b_q lie off the axis that p, a_n and the caster define (see axis_offset_of_q).
    """
    eps = np.radians(v["epsilon_deg"])
    x = steering_axis_x(v, v["h_q"]) + v["l_z"] * np.sin(eps) + v["e_f"] * np.cos(eps)
    h = v["h_q"] - v["l_z"] * np.cos(eps) + v["e_f"] * np.sin(eps)
    return x, h


def steering_axis_x(v, height):
    """Where the steering axis is, at a height, ahead of the rear contact (a_n = normal trail)."""
    eps = np.radians(v["epsilon_deg"])
    return v["p"] + v["a_n"] / np.cos(eps) - height * np.tan(eps)


def q_upright_x(v):
    """Q ahead of the rear contact, upright: on the steering axis at the height h_q, or at the
    tabled b_q when the vehicle asks for it (`q_at_tabled_b_q`, set only by
    solver.vehicle.with_q_at_tabled_b_q: the appendix program's `Xq=Xpr+bq`)."""
    return v["b_q"] if v.get("q_at_tabled_b_q") else steering_axis_x(v, v["h_q"])


def axis_offset_of_q(v):
    """How far the tabled b_q lies ahead of the steering axis at the height h_q (m)."""
    return v["b_q"] - steering_axis_x(v, v["h_q"])
