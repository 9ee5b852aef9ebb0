"""Configuration of the rolled, steered vehicle: contact points, centres of mass, tensors.

Two placements (SPEC section 5):
- ``thesis``: equations (3.1)-(3.12) and (3.19)-(3.25) as printed, pitch mu = 0 (3.9);
- ``exact``: proper rotations - roll about the rear crown centre line, pitch mu found so the
  front torus touches the ground, steer about the steering axis.

All positions are relative to the rear contact point P_r, in the rotating road frame
(X1 forward along the rear wheel's heading, Y1 toward the turn centre, Z1 into the road).
Functions take arrays of roll ``phi`` and steer ``delta`` (rad) of one shape.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .rotations import apply, rot_x, rot_y, rot_z

GEOMETRIES = ("thesis", "exact")


@dataclass
class Geometry:
    """Where everything is for given roll and steer (arrays of shape (n,) or (n, 3))."""

    dX: np.ndarray
    dY: np.ndarray
    Delta: np.ndarray          # kinematic steering angle (3.12)
    beta: np.ndarray           # front camber (3.11)
    pitch: np.ndarray          # mu, nose up positive
    P_f: np.ndarray
    Q: np.ndarray
    G_r: np.ndarray
    G_f: np.ndarray
    R_r: np.ndarray            # rear-frame axes -> road axes (n, 3, 3)
    R_f: np.ndarray            # front-frame axes (z along the steering axis) -> road axes
    axle_r: np.ndarray         # rear spin axis (unit)
    axle_f: np.ndarray         # front spin axis (unit)
    steer_axis: np.ndarray     # u_zf (2.58): along the steering axis, downward
    rolling_radius_r: np.ndarray
    rolling_radius_f: np.ndarray
    contact_error: np.ndarray  # height of the front contact above the road (m): 0 unless the
    #                            exact pitch solve failed


def lever_l1(r_f, caster, a_n):
    """l1 = r_f sin(eps) - a_n (3.10)."""
    return r_f * np.sin(caster) - a_n


def front_contact_angle(phi, delta, caster):
    """beta' (3.8): angle the front contact moves round the tyre crown."""
    return caster + np.arctan((np.sin(delta) * np.tan(phi) - np.sin(caster) * np.cos(delta))
                              / np.cos(caster))


def front_camber(phi, delta, caster):
    """Front wheel camber beta (3.11)."""
    return np.arcsin(np.cos(delta) * np.sin(phi) + np.cos(phi) * np.sin(delta) * np.sin(caster))


def kinematic_steer_angle(phi, delta, caster):
    """Kinematic steering angle Delta (3.12)."""
    return np.arctan2(np.sin(delta) * np.cos(caster),
                      np.cos(phi) * np.cos(delta) - np.sin(phi) * np.sin(delta) * np.sin(caster))


def steer_from_kinematic(phi, Delta, caster):
    """Steering angle delta from the kinematic steering angle, the inverse of (3.12)."""
    return np.arctan2(np.cos(phi) * np.sin(Delta),
                      np.cos(caster) * np.cos(Delta) + np.sin(phi) * np.sin(caster) * np.sin(Delta))


def contact_offset(phi, delta, v):
    """Front contact relative to the rear one, (Delta X, Delta Y) of (3.1)-(3.7)."""
    eps = np.radians(v["epsilon_deg"])
    l1 = lever_l1(v["r_f"], eps, v["a_n"])
    bp = front_contact_angle(phi, delta, eps) - eps
    a1 = l1 * np.sin(eps) * (1 - np.cos(delta)) + (v["r_r"] - v["rho_r"]) - (v["r_f"] - v["rho_f"])
    b1 = v["rho_f"] * (np.cos(eps) * np.cos(bp) - np.cos(delta) * np.sin(eps) * np.sin(bp) - 1)
    c1 = l1 * np.sin(delta) + v["rho_f"] * np.sin(delta) * np.sin(bp)
    d1 = v["p"] - l1 * np.cos(eps) * (1 - np.cos(delta))
    e1 = v["rho_f"] * (np.sin(eps) * np.cos(bp) + np.cos(delta) * np.cos(eps) * np.sin(bp))
    return d1 + e1, c1 * np.cos(phi) + (b1 - a1) * np.sin(phi)


def front_com_upright(v):
    """G_f upright from Q, e_f and l_z (SPEC decision): (forward, height) of the front mass.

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


def axis_offset_of_q(v):
    """How far the tabled b_q lies ahead of the steering axis at the height h_q (m)."""
    return v["b_q"] - steering_axis_x(v, v["h_q"])


def _front_orientation(rear_rotation, caster, delta):
    return (rear_rotation @ rot_y(np.float64(caster))) @ rot_z(delta)


def thesis_geometry(vehicle, phi, delta) -> Geometry:
    """Placements (3.19)-(3.25): rear-frame points rolled about the ground line, mu = 0."""
    v = vehicle.params
    eps = np.radians(v["epsilon_deg"])
    dX, dY = contact_offset(phi, delta, v)
    Delta = kinematic_steer_angle(phi, delta, eps)
    beta = front_camber(phi, delta, eps)
    Rr = rot_x(phi)
    P_f = np.stack([dX, dY, np.zeros_like(dX)], axis=-1)
    # (3.21), with Q on the steering axis so that tau is the moment about the axis itself
    Q = Rr @ np.array([steering_axis_x(v, v["h_q"]), 0.0, -v["h_q"]])
    G_r = Rr @ np.asarray(vehicle.rear.com)                                   # (3.22)
    x_gf, h_f = front_com_upright(v)
    b_f = v["p"] - x_gf
    G_f = P_f + np.stack([-b_f * np.cos(Delta) - h_f * np.sin(Delta) * np.sin(beta),   # (3.25)
                          -b_f * np.sin(Delta) + h_f * np.cos(Delta) * np.sin(beta),
                          -h_f * np.cos(beta)], axis=-1)
    Rf = _front_orientation(Rr, eps, delta)
    return Geometry(
        dX=dX, dY=dY, Delta=Delta, beta=beta, pitch=np.zeros_like(phi), P_f=P_f, Q=Q,
        G_r=G_r, G_f=G_f,
        R_r=Rr, R_f=Rf,
        # the frames' y axes are the spin axes, the front z axis is the steering axis
        axle_r=Rr[..., :, 1], axle_f=Rf[..., :, 1], steer_axis=Rf[..., :, 2],
        rolling_radius_r=v["rho_r"] + (v["r_r"] - v["rho_r"]) * np.cos(phi),
        rolling_radius_f=v["rho_f"] + (v["r_f"] - v["rho_f"]) * np.cos(beta),
        contact_error=np.zeros_like(phi),
    )


class _ExactPose:
    """Maps upright rear-frame points to the road frame for roll phi and pitch mu."""

    def __init__(self, v, phi, mu):
        self.axle = np.array([0.0, 0.0, -v["r_r"]])
        self.crown = np.array([0.0, 0.0, -(v["r_r"] - v["rho_r"])])
        self.roll = rot_x(phi)
        self.pitch = rot_y(mu)
        self.R = self.roll @ self.pitch

    def point(self, body_point):
        # pitch about the rear axle, then roll about the rear crown centre line
        pitched = self.axle + apply(self.pitch, body_point - self.axle)
        return self.crown + apply(self.roll, pitched - self.crown)


def _exact_front(v, phi, delta, mu):
    eps = np.radians(v["epsilon_deg"])
    pose = _ExactPose(v, phi, mu)
    axis = np.array([np.sin(eps), 0.0, np.cos(eps)])
    ground_trail = v["a_n"] / np.cos(eps)      # a_n is the normal trail (Cossalter)
    ground = np.array([v["p"] + ground_trail, 0.0, 0.0])
    steer = rot_y(np.full_like(delta, eps)) @ rot_z(delta) @ rot_y(np.full_like(delta, -eps))
    axle_centre = ground + apply(steer, np.array([-ground_trail, 0.0, -v["r_f"]]))
    Rf = _front_orientation(pose.R, eps, delta)
    e = apply(Rf, np.array([0.0, 1.0, 0.0]))
    down = np.array([0.0, 0.0, 1.0])
    radial = down - e * e[..., 2:3]
    radial /= np.linalg.norm(radial, axis=-1, keepdims=True)
    centre = pose.point(axle_centre)
    contact = centre + v["rho_f"] * radial + (v["r_f"] - v["rho_f"]) * down
    return pose, steer, Rf, e, contact, axis


def exact_pitch(v, phi, delta, iterations=30, tol=1e-13):
    """Pitch mu that puts the front torus on the ground (Newton, vectorised)."""
    mu = np.zeros_like(phi)
    h = 1e-7
    for _ in range(iterations):
        z0 = _exact_front(v, phi, delta, mu)[4][..., 2]
        if np.all(np.abs(z0) < tol):
            break
        z1 = _exact_front(v, phi, delta, mu + h)[4][..., 2]
        mu = mu - z0 * h / (z1 - z0)
    return mu


def exact_geometry(vehicle, phi, delta) -> Geometry:
    """Every point placed by proper rotations; the front contact found on the steered torus."""
    v = vehicle.params
    mu = exact_pitch(v, phi, delta)
    pose, steer, Rf, e, contact, axis = _exact_front(v, phi, delta, mu)
    eps = np.radians(v["epsilon_deg"])
    heading = np.stack([e[..., 1], -e[..., 0], np.zeros_like(phi)], axis=-1)
    Delta = np.arctan2(heading[..., 1], heading[..., 0])
    beta = np.arcsin(np.clip(e[..., 2], -1.0, 1.0))
    q_upright = np.array([steering_axis_x(v, v["h_q"]), 0.0, -v["h_q"]])
    normal = np.array([np.cos(eps), 0.0, -np.sin(eps)])
    gf_upright = q_upright + apply(steer, v["l_z"] * axis + v["e_f"] * normal)
    P_f = contact * np.array([1.0, 1.0, 0.0])
    return Geometry(
        dX=P_f[..., 0], dY=P_f[..., 1], Delta=Delta, beta=beta, pitch=mu, P_f=P_f,
        Q=pose.point(q_upright), G_r=pose.point(np.asarray(vehicle.rear.com)),
        G_f=pose.point(gf_upright),
        R_r=pose.R, R_f=Rf,
        axle_r=apply(pose.R, np.array([0.0, 1.0, 0.0])), axle_f=e,
        steer_axis=apply(Rf, np.array([0.0, 0.0, 1.0])),
        rolling_radius_r=v["rho_r"] + (v["r_r"] - v["rho_r"]) * np.cos(phi),
        rolling_radius_f=v["rho_f"] + (v["r_f"] - v["rho_f"]) * np.cos(beta),
        contact_error=np.abs(contact[..., 2]),
    )


def vehicle_geometry(vehicle, phi, delta, option="thesis") -> Geometry:
    """Dispatch on the geometry option (SPEC section 5)."""
    if option == "thesis":
        return thesis_geometry(vehicle, phi, delta)
    if option == "exact":
        return exact_geometry(vehicle, phi, delta)
    raise ValueError(f"geometry {option!r}: expected one of {', '.join(GEOMETRIES)}")
