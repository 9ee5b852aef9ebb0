"""Battery placement as a design space (issue 9 section 4).

A powertrain variant (solver.variants: body edits of the GTR) carries its batteries as point
masses. The pack (those batteries as one rigid group, its own spread kept) is translated so its
centre of mass sits at (x, z) (y stays the pack's, symmetric in the thesis layouts), for every
point of a grid over a package envelope and for the positions an optimiser asks for. Each
position is a vehicle built with the project's body edits (physical checks included); all of
them are then solved in one batch: phi10, tau and xi at the reference corners
(solver.sensitivity.vehicle_outputs), and the static front-load share.

The objective (default): maximise phi10 with the static front-load share within bounds. The
share is linear in the pack's x, so the bounds become an x interval and the optimiser
(scipy.optimize.differential_evolution, the whole population solved in one batch per
generation) works inside a box.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import differential_evolution

from .sensitivity import vehicle_outputs
from .variants import build_variant

REAR_KEYS = ("m_r", "b_r", "h_r", "I_xr", "I_yr", "I_zr", "I_xzr")
OUTPUTS = ("phi10", "torque_R30_phi15", "ratio_R30_phi15", "torque_R100_V80", "ratio_R100_V80")


def is_battery(body):
    return str(body.get("name", "")).startswith("battery_")


def pack_centre(spec):
    """Mass and centre (x, y, z) of the spec's batteries."""
    cells = [b for b in spec["add"] if is_battery(b)]
    mass = sum(float(b["mass"]) for b in cells)
    centre = [sum(float(b["mass"]) * float(b[k]) for b in cells) / mass for k in "xyz"]
    return mass, centre


def moved_spec(spec, x, z):
    """The spec with its battery pack translated so that its centre is at (x, z)."""
    _, (cx, _, cz) = pack_centre(spec)
    add = [({**b, "x": float(b["x"]) + x - cx, "z": float(b["z"]) + z - cz}
            if is_battery(b) else b) for b in spec["add"]]
    return {**spec, "add": add}


def rear_params(vehicle):
    """The flat rear-assembly keys of a built vehicle (as solver.batch.kernel_constants)."""
    rear = vehicle.rear
    J = rear.inertia_array
    return [rear.mass, rear.com[0], -rear.com[2], J[0, 0], J[1, 1], J[2, 2], -J[0, 2]]


def front_share(vehicle, rear):
    """Static front-load share N_f / (N_f + N_r) on level ground: total centre of mass x over
    the wheelbase (rear = the flat rear keys)."""
    from .batch import kernel_constants
    c = kernel_constants(vehicle)
    x_front = c["p"] - c["b_f"]        # front assembly's centre of mass ahead of the rear contact
    m_r, b_r = rear[0], rear[1]
    return (m_r * b_r + c["m_f"] * x_front) / ((m_r + c["m_f"]) * c["p"])


def evaluate(gtr, spec, points, phi10_resolution_deg=0.01):
    """Outputs for the pack centre at each (x, z) of `points` (k, 2): dict of arrays (k,)."""
    points = np.atleast_2d(np.asarray(points, dtype=float))
    built = [build_variant(gtr, moved_spec(spec, x, z)) for x, z in points]  # bodies, no solve
    rear = np.array([rear_params(v) for v in built])
    nominal = build_variant(gtr, spec)
    out = vehicle_outputs(nominal, REAR_KEYS, rear, outputs=OUTPUTS,
                          phi10_resolution_deg=phi10_resolution_deg)
    out["front_share"] = np.array([front_share(nominal, r) for r in rear])
    out["x_m"], out["z_m"] = points[:, 0], points[:, 1]
    return out


def share_x_interval(gtr, spec, z, bounds):
    """The pack-x interval where the front share lies within `bounds` (share is linear in x)."""
    x0, x1 = 0.0, 1.0
    s0, s1 = (front_share(build_variant(gtr, spec), rear_params(build_variant(
        gtr, moved_spec(spec, x, z)))) for x in (x0, x1))
    slope = s1 - s0
    lo, hi = sorted(((bounds[0] - s0) / slope, (bounds[1] - s0) / slope))
    return lo, hi


def optimise(gtr, spec, envelope, share_bounds, seed=0, phi10_resolution_deg=0.01,
             popsize=8, maxiter=25, x0=None):
    """Best pack centre (x, z) in the envelope: maximise phi10 subject to the share bounds.

    `x0` (e.g. the best feasible grid point) joins the initial population, so the optimum is
    never worse than it (phi10 is a step function at its resolution: plateaus slow the search).

    Returns a dict with x_m, z_m, the outputs there, feasible (False when no x of the envelope
    meets the share bounds) and the number of positions solved.
    """
    zlo, zhi = envelope["z"]
    lo, hi = share_x_interval(gtr, spec, zlo, share_bounds)
    xlo, xhi = max(envelope["x"][0], lo), min(envelope["x"][1], hi)
    if not xlo < xhi:
        return {"feasible": False, "x_m": None, "z_m": None, "evaluations": 0}
    count = [0]

    def negative_phi10(pop):          # pop: (2, members), the whole generation at once
        count[0] += pop.shape[1]
        phi = evaluate(gtr, spec, pop.T, phi10_resolution_deg)["phi10"]
        return np.where(np.isfinite(phi), -phi, 0.0)     # an invalid vehicle scores 0 deg

    if x0 is not None:          # a hair inside: scipy's rescaling may round past the bound
        inset = 1e-9 * np.array([xhi - xlo, zhi - zlo])
        x0 = np.clip(x0, np.array([xlo, zlo]) + inset, np.array([xhi, zhi]) - inset)
    res = differential_evolution(negative_phi10, [(xlo, xhi), (zlo, zhi)], seed=seed,
                                 popsize=popsize, maxiter=maxiter, tol=1e-6, polish=False,
                                 vectorized=True, updating="deferred", x0=x0)
    best = evaluate(gtr, spec, [res.x], phi10_resolution_deg)
    return {"feasible": True, "x_m": float(res.x[0]), "z_m": float(res.x[1]),
            "x_interval_m": [float(xlo), float(xhi)], "evaluations": count[0],
            **{k: float(v[0]) for k, v in best.items() if k not in ("x_m", "z_m")}}
