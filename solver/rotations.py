"""Elementary rotations of the rotating frame (X1 forward, Y1 toward the turn centre, Z1 down).

Every function broadcasts over arrays of angles and returns (..., 3, 3) matrices.
"""

import numpy as np


def _stack(rows):
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def rot_x(angle):
    """Right-handed rotation about X1: a positive roll leans the vehicle toward +Y1."""
    c, s = np.cos(angle), np.sin(angle)
    o, z = np.ones_like(c), np.zeros_like(c)
    return _stack([[o, z, z], [z, c, -s], [z, s, c]])


def rot_y(angle):
    """Right-handed rotation about Y1: positive angles lift the nose (Z1 points down)."""
    c, s = np.cos(angle), np.sin(angle)
    o, z = np.ones_like(c), np.zeros_like(c)
    return _stack([[c, z, s], [z, o, z], [-s, z, c]])


def rot_z(angle):
    """Right-handed rotation about Z1 (down): positive angles turn to the right, into the turn."""
    c, s = np.cos(angle), np.sin(angle)
    o, z = np.ones_like(c), np.zeros_like(c)
    return _stack([[c, -s, z], [s, c, z], [z, z, o]])


def apply(matrix, vector):
    """Rotate vectors (..., 3) by matrices (..., 3, 3)."""
    return (matrix @ np.asarray(vector)[..., None])[..., 0]


def congruence(matrix, tensor):
    """Express a body tensor in the frame the rotation maps into: R J R^T."""
    return matrix @ tensor @ np.swapaxes(matrix, -1, -2)


def cross(a, b):
    """Cross product of (..., 3) arrays (np.cross is slow for many short vectors)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def dot(a, b):
    """Dot product over the last axis."""
    return (a * b).sum(axis=-1)
