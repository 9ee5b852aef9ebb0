"""Rigid bodies and their aggregation by the parallel-axis theorem.

Positions are in the upright rear-frame axes with the origin at the rear contact point:
x forward, y to the right, z *down* (so a point 0.7 m above the ground has z = -0.7).
Inertia tensors are about the body's own centre of mass, in the same axes, with the
usual sign convention (off-diagonal entries are minus the products of inertia).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..base.errors import InputError


@dataclass(frozen=True)
class Body:
    """A rigid body: mass (kg), centre of mass (m) and central inertia tensor (kg m^2)."""

    mass: float
    com: tuple[float, float, float]
    inertia: tuple[tuple[float, float, float], ...]
    name: str = ""

    @property
    def com_array(self) -> np.ndarray:
        return np.asarray(self.com, dtype=float)

    @property
    def inertia_array(self) -> np.ndarray:
        return np.asarray(self.inertia, dtype=float)


def make_body(mass, x, y, height, inertia=None, name=""):
    """Body from a mass, an upright position (height above ground) and an optional tensor."""
    tensor = np.zeros((3, 3)) if inertia is None else np.asarray(inertia, dtype=float)
    if tensor.shape == (3,):
        tensor = np.diag(tensor)
    return Body(float(mass), (float(x), float(y), -float(height)), _tuple(tensor), name)


def tensor_from_products(ixx, iyy, izz, pxz=0.0, pxy=0.0, pyz=0.0):
    """Inertia tensor from moments and products of inertia (products = +integral of x z dm)."""
    return np.array([[ixx, -pxy, -pxz], [-pxy, iyy, -pyz], [-pxz, -pyz, izz]], dtype=float)


def _tuple(tensor):
    return tuple(tuple(float(v) for v in row) for row in np.asarray(tensor))


def steiner(mass, offset):
    """Parallel-axis term m (|d|^2 E - d d^T) for a body displaced by `offset` from a point."""
    d = np.asarray(offset, dtype=float)
    return mass * (d @ d * np.eye(3) - np.outer(d, d))


def combine(bodies, name=""):
    """One body equivalent to several (negative masses subtract a part)."""
    mass = sum(b.mass for b in bodies)
    if abs(mass) < 1e-12:
        raise InputError(f"combining {[b.name for b in bodies]} leaves no mass")
    com = sum(b.mass * b.com_array for b in bodies) / mass
    tensor = sum(b.inertia_array + steiner(b.mass, b.com_array - com) for b in bodies)
    return Body(float(mass), tuple(float(c) for c in com), _tuple(tensor), name)


def negated(body):
    """The same body with negative mass and inertia, so `combine` removes it."""
    return Body(-body.mass, body.com, _tuple(-body.inertia_array), body.name)


def rotated_about(body, pivot, rotation):
    """The body turned rigidly by `rotation` (3x3) about the point `pivot`."""
    pivot = np.asarray(pivot, dtype=float)
    com = pivot + rotation @ (body.com_array - pivot)
    tensor = rotation @ body.inertia_array @ rotation.T
    return Body(body.mass, tuple(float(c) for c in com), _tuple(tensor), body.name)


# the problem codes of body_problems that concern the inertia tensor alone
INERTIA_CODES = ("inertia_not_positive_definite", "inertia_triangle_inequality")
TENSOR_TOL = 1e-9     # kg m^2: the smallest principal moment must exceed it


def classify_moments(moments, allowance=0.0, tol=TENSOR_TOL):
    """(not positive definite, violates the triangle inequality) of ascending principal
    moments (..., 3), elementwise: the one tensor test of bodies, vehicle files and batches
    (solver.vehicle.rules). A violation up to `allowance` of the largest moment passes."""
    a, b, c = moments[..., 0], moments[..., 1], moments[..., 2]
    not_definite = ~(a > tol)
    triangle = ~not_definite & (a + b < c - tol * np.maximum(c, 1.0) - allowance * c)
    return not_definite, triangle


def body_problems(body, tol=TENSOR_TOL):
    """Why a body cannot exist, as (code, text) pairs (empty if it can): it needs a positive
    mass, a centre of mass above the ground and a positive-definite inertia tensor whose
    principal moments obey the triangle inequality."""
    problems = []
    if not body.mass > 0:
        problems.append(("mass_not_positive", f"mass {body.mass:.4g} kg is not positive"))
    if not -body.com[2] > 0:
        problems.append(("com_below_ground", f"centre-of-mass height {-body.com[2]:.4g} m is "
                                             "not above the ground"))
    tensor = body.inertia_array
    moments = np.linalg.eigvalsh(0.5 * (tensor + tensor.T))
    not_definite, triangle = classify_moments(moments, tol=tol)
    if not_definite:
        problems.append(("inertia_not_positive_definite",
                         f"inertia tensor is not positive definite (principal moments "
                         f"{', '.join(f'{m:.4g}' for m in moments)} kg m^2)"))
    elif triangle:
        a, b, c = moments
        problems.append(("inertia_triangle_inequality",
                         f"principal moments {a:.4g}, {b:.4g}, {c:.4g} kg m^2 violate the "
                         "triangle inequality"))
    return problems


def physical_problems(body, tol=TENSOR_TOL):
    """Why a body cannot exist (empty list if it can), as text: see `body_problems`."""
    return [text for _, text in body_problems(body, tol)]
