"""Exact limits a solved state can be checked against."""

from __future__ import annotations

import numpy as np

from ..kernel.equilibrium import G


def point_mass_law(vehicle, record):
    """(V_G^2, g R_G tan(phi_G)) of one state record: for thin tyres and no wheel inertia the
    two agree up to the bodies' own inertia terms. phi_G is the lean of the whole centre of
    mass G about the line joining the contact points."""
    pts = {k: np.array(v) for k, v in record["points"].items()}
    m_r, m_f = vehicle.rear.mass, vehicle.params["m_f"]
    com = (m_r * pts["G_r"] + m_f * pts["G_f"]) / (m_r + m_f)
    line = (pts["P_f"] - pts["P_r"])[:2]
    normal = np.array([-line[1], line[0]]) / np.hypot(*line)      # toward the centre
    tan_lean = normal @ (com - pts["P_r"])[:2] / -com[2]
    radius = np.hypot(com[0], com[1])
    return (record["yaw_rate"] * radius) ** 2, G * radius * tan_lean
