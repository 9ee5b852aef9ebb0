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
    return np.einsum("...ij,...j->...i", matrix, vector)


def congruence(matrix, tensor):
    """Express a body tensor in the frame the rotation maps into: R J R^T."""
    return np.einsum("...ij,...jk,...lk->...il", matrix, tensor, matrix)
