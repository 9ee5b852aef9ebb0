"""Elementary rotations of the rotating frame (X1 forward, Y1 toward the turn centre, Z1 down).

Every function broadcasts over arrays of angles and returns (..., 3, 3) matrices.
"""

import numpy as np


def _elementary(angle, axis):
    angle = np.asarray(angle, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    out = np.zeros(angle.shape + (3, 3))
    i, j = [k for k in range(3) if k != axis]
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    # the sign pattern makes each rotation right-handed about its own axis
    sign = -1.0 if axis != 1 else 1.0
    out[..., i, j] = sign * s
    out[..., j, i] = -sign * s
    return out


def rot_x(angle):
    """Right-handed rotation about X1: a positive roll leans the vehicle toward +Y1."""
    return _elementary(angle, 0)


def rot_y(angle):
    """Right-handed rotation about Y1: positive angles lift the nose (Z1 points down)."""
    return _elementary(angle, 1)


def rot_z(angle):
    """Right-handed rotation about Z1 (down): positive angles turn to the right, into the turn."""
    return _elementary(angle, 2)


def apply(matrix, vector):
    """Rotate vectors (..., 3) by matrices (..., 3, 3)."""
    return (matrix @ np.asarray(vector)[..., None])[..., 0]


def cross(a, b):
    """Cross product of (..., 3) arrays (np.cross is slow for many short vectors)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a1 * b2 - a2 * b1
    out[..., 1] = a2 * b0 - a0 * b2
    out[..., 2] = a0 * b1 - a1 * b0
    return out


def dot(a, b):
    """Dot product over the last axis."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]
