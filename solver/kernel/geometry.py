"""Configuration of the rolled, steered vehicle: contact points, centres of mass, orientations.

Two placements (docs/MODEL.md §4):
- ``thesis``: equations (3.1)-(3.12) and (3.19)-(3.25) as printed, pitch mu = 0 (3.9);
- ``exact``: proper rotations - roll about the rear crown centre line, pitch mu found so the
  front torus touches the ground, steer about the steering axis.

All positions are relative to the rear contact point P_r, in the rotating road frame
(X1 forward along the rear wheel's heading, Y1 toward the turn centre, Z1 into the road).

The solver evaluates this thousands of times over large batches, so everything is written out
on component arrays: a vector is a tuple (x, y, z) of arrays, an orientation the tuple of its
three columns, and the rotations (roll about X1, pitch about Y1, steer about the steering axis)
are multiplied out by hand. Vehicle constants come from
`solver.kernel.constants.kernel_constants` and may themselves be arrays (a batch of vehicles).
`Geometry` also offers the stacked (n, 3) and (n, 3, 3) arrays for callers that want them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import kernel_constants, kernel_constants_from_params

GEOMETRIES = ("thesis", "exact")
PITCH_TOL = 1e-13          # m: height of the front contact above the road after the pitch solve
PITCH_ITERATIONS = 30


@dataclass
class Geometry:
    """Where everything is for given roll and steer (component tuples of shape (n,) arrays)."""

    dX: np.ndarray
    dY: np.ndarray
    cos_Delta: np.ndarray      # kinematic steering angle Delta (3.12), as cos and sin
    sin_Delta: np.ndarray
    beta: np.ndarray           # front camber (3.11)
    cos_beta: np.ndarray
    pitch: np.ndarray          # mu, nose up positive
    q: tuple                   # Q, G_r, G_f relative to P_r
    g_r: tuple
    g_f: tuple
    rear_axes: tuple           # columns of the rear-frame orientation in road axes
    front_axes: tuple          # columns of the front frame's (z along the steering axis)
    rolling_radius_r: np.ndarray
    rolling_radius_f: np.ndarray
    contact_error: np.ndarray  # height of the front contact above the road (m): 0 unless the
    #                            exact pitch solve failed
    a: tuple = None            # the aerodynamic pressure centre (rear frame), when air is on

    @property
    def Delta(self):
        return np.arctan2(self.sin_Delta, self.cos_Delta)

    @property
    def P_f(self):
        return np.stack([self.dX, self.dY, np.zeros_like(self.dX)], axis=-1)

    @property
    def Q(self):
        return _stack(self.q)

    @property
    def G_r(self):
        return _stack(self.g_r)

    @property
    def G_f(self):
        return _stack(self.g_f)

    @property
    def R_r(self):
        return np.stack([_stack(c) for c in self.rear_axes], axis=-1)

    @property
    def R_f(self):
        return np.stack([_stack(c) for c in self.front_axes], axis=-1)

    @property
    def axle_r(self):
        return _stack(self.rear_axes[1])

    @property
    def axle_f(self):
        """Front spin axis: the front frame's y axis."""
        return _stack(self.front_axes[1])

    @property
    def steer_axis(self):
        """u_zf (2.58): along the steering axis, downward (the front frame's z axis)."""
        return _stack(self.front_axes[2])

    def take(self, rows):
        """The geometry of some rows (an index array or a mask)."""
        def pick(value):
            if isinstance(value, tuple):
                return tuple(pick(v) for v in value)
            return value[rows] if np.ndim(value) else value
        return Geometry(**{k: pick(v) for k, v in self.__dict__.items()})


def _stack(vector):
    n = max(np.shape(c)[0] if np.ndim(c) else 1 for c in vector)
    return np.stack([np.broadcast_to(c, (n,)) for c in vector], axis=-1)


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


def _contact_offset(c, sp, cp, sd, cd):
    """(Delta X, Delta Y) of (3.1)-(3.7) from the sines and cosines of roll and steer."""
    se, ce = c["sin_eps"], c["cos_eps"]
    u = (sd * sp / cp - se * cd) / ce          # tan of beta' - eps (3.8)
    cbp = 1.0 / np.sqrt(1.0 + u * u)
    sbp = u * cbp
    l1 = c["l1"]
    a1 = l1 * se * (1 - cd) + c["t_r"] - c["t_f"]
    b1 = c["rho_f"] * (ce * cbp - cd * se * sbp - 1)
    c1 = l1 * sd + c["rho_f"] * sd * sbp
    d1 = c["p"] - l1 * ce * (1 - cd)
    e1 = c["rho_f"] * (se * cbp + cd * ce * sbp)
    return d1 + e1, c1 * cp + (b1 - a1) * sp


def contact_offset(phi, delta, v):
    """Front contact relative to the rear one, (Delta X, Delta Y) of (3.1)-(3.7)."""
    c = kernel_constants_from_params(v)
    return _contact_offset(c, np.sin(phi), np.cos(phi), np.sin(delta), np.cos(delta))


def _steered_columns(c, sd, cd):
    """Columns of Ry(eps) Rz(delta): the front frame in the rear frame's axes."""
    se, ce = c["sin_eps"], c["cos_eps"]
    return ((ce * cd, sd, -se * cd), (-ce * sd, cd, se * sd), (se, 0.0, ce))


def _roll(sp, cp, vec):
    """Rx(phi) vec: a positive roll leans the vehicle toward +Y1."""
    x, y, z = vec
    return (x, cp * y - sp * z, sp * y + cp * z)


def thesis_placement(c, sp, cp, sd, cd, phi):
    """Placements (3.19)-(3.25): rear-frame points rolled about the ground line, mu = 0."""
    dX, dY = _contact_offset(c, sp, cp, sd, cd)
    se, ce = c["sin_eps"], c["cos_eps"]
    x, y = cp * cd - sp * sd * se, sd * ce            # Delta (3.12) as a direction
    h = np.sqrt(x * x + y * y)
    cD, sD = x / h, y / h
    sb = cd * sp + cp * sd * se                       # beta (3.11)
    beta = np.arcsin(sb)
    cb = np.sqrt(1.0 - sb * sb)
    # (3.21), with Q on the steering axis so that tau is the moment about the axis itself
    q = _roll(sp, cp, (c["q_x"], 0.0, c["q_z"]))
    g_r = _roll(sp, cp, c["com_r"])                                         # (3.22)
    b_f, h_f = c["b_f"], c["h_f"]
    g_f = (dX - b_f * cD - h_f * sD * sb, dY - b_f * sD + h_f * cD * sb, -h_f * cb)   # (3.25)
    rear_axes = ((1.0, 0.0, 0.0), (0.0, cp, sp), (0.0, -sp, cp))
    front_axes = tuple(_roll(sp, cp, col) for col in _steered_columns(c, sd, cd))
    zero = np.zeros_like(dX)
    a = _roll(sp, cp, c["pressure_centre"]) if c.get("aero") else None   # like G_r (3.22)
    return Geometry(dX=dX, dY=dY, cos_Delta=cD, sin_Delta=sD, beta=beta, cos_beta=cb,
                    pitch=zero, q=q, g_r=g_r, g_f=g_f, rear_axes=rear_axes,
                    front_axes=front_axes,
                    rolling_radius_r=c["rho_r"] + c["t_r"] * cp,
                    rolling_radius_f=c["rho_f"] + c["t_f"] * cb, contact_error=zero, a=a)


class _Front:
    """The upright front wheel for one steer: axle centre and spin axis in rear-frame axes."""

    def __init__(self, c, sd, cd):
        se, ce = c["sin_eps"], c["cos_eps"]
        gt = c["ground_trail"]                     # a_n is the normal trail (Cossalter)
        # S = Ry(eps) Rz(delta) Ry(-eps): the steer rotation about the steering axis
        s00, s02, s10 = ce * ce * cd + se * se, se * ce * (1 - cd), sd * ce
        s12, s20, s22 = -sd * se, se * ce * (1 - cd), se * se * cd + ce * ce
        self.steer = ((s00, s10, s20), (-ce * sd, cd, se * sd), (s02, s12, s22))   # columns
        # axle centre = ground point of the axis + S (-gt, 0, -r_f), relative to the rear axle
        self.axle = (c["p"] + gt - gt * s00 - c["r_f"] * s02,
                     -gt * s10 - c["r_f"] * s12,
                     -gt * s20 - c["r_f"] * s22 + c["r_r"])
        self.spin = (-ce * sd, cd, se * sd)        # front y axis before pitch and roll


def _pitch(sm, cm, vec):
    """Ry(mu) vec: positive mu lifts the nose (Z1 points down)."""
    x, y, z = vec
    return (cm * x + sm * z, y, cm * z - sm * x)


def _front_height(c, sp, cp, front, sm, cm):
    """Height error of the front contact for pitch mu, its derivative, and the spin axis z."""
    v0, v1, v2 = front.axle
    u0, u1, u2 = front.spin
    ez = sp * u1 + cp * (cm * u2 - sm * u0)
    k = np.sqrt(1.0 - ez * ez)
    z = c["t_f"] - c["t_r"] + sp * v1 + cp * (cm * v2 - sm * v0 - c["rho_r"]) + c["rho_f"] * k
    dz = -cp * (sm * v2 + cm * v0) + c["rho_f"] * ez / k * cp * (sm * u2 + cm * u0)
    return z, dz


def exact_pitch_angle(c, sp, cp, front):
    """Pitch mu that puts the front torus on the ground (Newton with the exact derivative)."""
    mu = np.zeros(np.broadcast_shapes(np.shape(sp), np.shape(front.axle[0])))
    sm, cm = np.zeros_like(mu), np.ones_like(mu)
    for _ in range(PITCH_ITERATIONS):
        z, dz = _front_height(c, sp, cp, front, sm, cm)
        off = ~(np.abs(z) < PITCH_TOL)
        if not off.any():
            break
        # rows on the ground stay put, so a row's pitch does not depend on its batch
        mu = np.where(off, mu - z / dz, mu)
        sm, cm = np.sin(mu), np.cos(mu)
    return mu, sm, cm


def exact_placement(c, sp, cp, sd, cd, phi):
    """Every point placed by proper rotations; the front contact found on the steered torus."""
    front = _Front(c, sd, cd)
    mu, sm, cm = exact_pitch_angle(c, sp, cp, front)
    rho_r = c["rho_r"]

    def place(d):          # d: body point minus the rear axle (0, 0, -r_r), upright
        # pitch about the rear axle, then roll about the rear crown centre line
        w0, w1, w2 = _pitch(sm, cm, d)
        return (w0, cp * w1 - sp * (w2 - rho_r), sp * w1 + cp * (w2 - rho_r) - c["t_r"])

    r_r = c["r_r"]
    cx, cy, cz = c["com_r"]
    qs = (c["q_x"], 0.0, c["q_z"] + r_r)
    qa = (c["q_axis_x"], 0.0, c["q_z"] + r_r)       # G_f is placed from the axis point
    gx, gz = c["gf_axis_x"], c["gf_axis_z"]         # l_z along the axis + e_f normal to it
    s = front.steer
    gf = tuple(qa[i] + s[0][i] * gx + s[2][i] * gz for i in range(3))
    centre = place(front.axle)
    front_axes = tuple(_roll(sp, cp, _pitch(sm, cm, col)) for col in _steered_columns(c, sd,
                                                                                        cd))
    ex, ey, ez = front_axes[1]
    k = np.sqrt(1.0 - ez * ez)
    # the contact: from the wheel centre along the wheel plane toward the road, then the crown
    dX = centre[0] - c["rho_f"] * ex * ez / k
    dY = centre[1] - c["rho_f"] * ey * ez / k
    contact_z = centre[2] + c["rho_f"] * k + c["t_f"]
    rear_axes = ((cm, sp * sm, -cp * sm), (0.0, cp, sp), (sm, -sp * cm, cp * cm))   # Rx Ry(mu)
    a = None
    if c.get("aero"):              # the pressure centre, a rear-frame point placed like G_r
        ax, ay, az = c["pressure_centre"]
        a = place((ax, ay, az + r_r))
    return Geometry(dX=dX, dY=dY, cos_Delta=ey / k, sin_Delta=-ex / k,
                    beta=np.arcsin(np.clip(ez, -1.0, 1.0)), cos_beta=k, pitch=mu,
                    q=place(qs), g_r=place((cx, cy, cz + r_r)), g_f=place(gf),
                    rear_axes=rear_axes, front_axes=front_axes,
                    rolling_radius_r=rho_r + c["t_r"] * cp,
                    rolling_radius_f=c["rho_f"] + c["t_f"] * k,
                    contact_error=np.abs(contact_z), a=a)


PLACEMENTS = {"thesis": thesis_placement, "exact": exact_placement}


def placement(option, c, phi, delta, trig_phi=None):
    """The geometry for roll and steer arrays (rad) under one option; `trig_phi` = (sin, cos)."""
    if option not in PLACEMENTS:
        raise ValueError(f"geometry {option!r}: expected one of {', '.join(GEOMETRIES)}")
    sp, cp = trig_phi if trig_phi is not None else (np.sin(phi), np.cos(phi))
    return PLACEMENTS[option](c, sp, cp, np.sin(delta), np.cos(delta), phi)


def vehicle_geometry(vehicle, phi, delta, option="exact") -> Geometry:
    """The geometry of one vehicle (docs/MODEL.md §4) for arrays of roll and steer (rad)."""
    phi, delta = np.broadcast_arrays(np.asarray(phi, float), np.asarray(delta, float))
    return placement(option, kernel_constants(vehicle), phi, delta)


def thesis_geometry(vehicle, phi, delta) -> Geometry:
    return vehicle_geometry(vehicle, phi, delta, "thesis")


def exact_geometry(vehicle, phi, delta) -> Geometry:
    return vehicle_geometry(vehicle, phi, delta, "exact")


def exact_pitch(v, phi, delta):
    """Pitch mu that puts the front torus on the ground, for a parameter mapping."""
    c = kernel_constants_from_params(v)
    front = _Front(c, np.sin(delta), np.cos(delta))
    return exact_pitch_angle(c, np.sin(phi), np.cos(phi), front)[0]


def _exact_front(v, phi, delta, mu):
    """(None, None, None, spin axis, front contact (n, 3), None) at a given pitch mu."""
    c = kernel_constants_from_params(v)
    sp, cp, sm, cm = np.sin(phi), np.cos(phi), np.sin(mu), np.cos(mu)
    front = _Front(c, np.sin(delta), np.cos(delta))
    z, _ = _front_height(c, sp, cp, front, sm, cm)
    geom = exact_placement(c, sp, cp, np.sin(delta), np.cos(delta), phi)
    contact = np.stack([geom.dX, geom.dY, z], axis=-1)
    return None, None, None, geom.axle_f, contact, None
