"""Vehicle parameters as the flat numbers the solver kernel reads: one vehicle or a batch.

`kernel_constants(vehicle)` turns a validated `Vehicle` into a dict of floats (derived
quantities included: caster sines, crown radii, the rear body's centre of mass and tensor, the
tyre coefficients). A batch is the same dict with arrays in place of some floats: every
expression of the kernel is elementwise, so arrays that broadcast against the state arrays
solve many vehicles in one call. `vehicle_batch` builds such a batch from a base vehicle and
parameter arrays and checks every sample with the rules of `solver.vehicle`, vectorised.
"""

from __future__ import annotations

import numpy as np

from . import quasi_steady

TYRE_KEYS = ("d1", "d2", "d4", "d5", "d6", "d7", "C", "N0", "C_phi", "t0", "M1", "lambda_max")


def tyre_constants(v, wheel):
    """The Magic-Formula and moment coefficients of one wheel ('f' or 'r')."""
    tyre = {k: v[f"{k}_{wheel}"] for k in TYRE_KEYS}
    tyre["scale"] = v[f"C_lambda_scale_{wheel}"]
    tyre["f_w"] = v[f"f_w_{wheel}"]
    tyre["radius"] = v[f"r_{wheel}"]
    return tyre


def kernel_constants_from_params(v, rear_extra=None):
    """Constants from a parameter mapping (floats or arrays). `rear_extra` gives what the flat
    keys cannot hold for an edited rear body: (y of the centre of mass, J_xy, J_yz)."""
    from .geometry import front_com_upright, q_upright_x, steering_axis_x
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


UNPHYSICAL = "unphysical_vehicle"


class VehicleBatch:
    """A base vehicle with some numeric parameters replaced by arrays (one sample per element).

    The arrays broadcast together to `shape`, and that shape broadcasts against the state
    inputs of `solve` (e.g. samples (4096, 1) against rolls (20,)). Samples that break a rule
    of the vehicle schema or of the consistency checks are kept, marked in `reasons` (empty
    string = physical); they are solved with the base vehicle's values in their place and every
    state of theirs is reported invalid with the reason `unphysical_vehicle`.
    """

    def __init__(self, base, arrays, shape, reasons, constants):
        self.base, self.arrays, self.shape = base, arrays, shape
        self.reasons = reasons          # object array of `shape`: the rule a sample breaks
        self.constants = constants      # kernel constants, arrays of `shape`

    @property
    def size(self):
        return int(np.prod(self.shape))

    @property
    def physical(self):
        return self.reasons == ""

    def flat_constants(self, shape):
        """The constants with every array broadcast to the state shape and flattened."""
        return _map_arrays(self.constants, lambda a: np.broadcast_to(a, shape).ravel())

    def flat_reasons(self, shape):
        return np.broadcast_to(self.reasons, shape).ravel()

    def take(self, samples):
        """The batch of some samples (flat indices), as a batch of shape (len(samples),)."""
        samples = np.asarray(samples)
        return VehicleBatch(
            self.base, {k: np.broadcast_to(a, self.shape).ravel()[samples]
                        for k, a in self.arrays.items()}, samples.shape,
            self.reasons.ravel()[samples],
            _map_arrays(self.constants, lambda a: a.ravel()[samples]))


def _map_arrays(value, fn):
    if isinstance(value, dict):
        return {k: _map_arrays(v, fn) for k, v in value.items()}
    if isinstance(value, tuple):
        return tuple(_map_arrays(v, fn) for v in value)
    return fn(value) if np.ndim(value) else value


def as_batch(vehicle):
    """A VehicleBatch (returned as is) or a plain Vehicle as a batch of shape ()."""
    if isinstance(vehicle, VehicleBatch):
        return vehicle
    return VehicleBatch(vehicle, {}, (), np.array("", dtype=object), kernel_constants(vehicle))


def _stack(values):
    """One kernel constant of several vehicles as one array (dicts and tuples part by part)."""
    first = values[0]
    if isinstance(first, dict):
        if "aero" in first and len({v["aero"] for v in values}) > 1:
            # the air's terms would be evaluated, as zeros, for vehicles without air keys:
            # not always their own bits (the sign of a zero), so such vehicles are not mixed
            raise ValueError("stack_vehicles: vehicles with and without air keys")
        return {k: (first[k] if k == "aero" else _stack([v[k] for v in values])) for k in first}
    if isinstance(first, tuple):
        return tuple(_stack(list(parts)) for parts in zip(*values, strict=True))
    return np.array(values, dtype=float)


def stack_vehicles(vehicles):
    """Validated vehicles (any bodies, tyres and air keys) as one VehicleBatch of shape (n,), so
    that n vehicles solve in one call: sample i is vehicles[i] exactly, each already checked by
    solver.vehicle when it was loaded or built. The first is the batch's base (its name is the
    one a batch-wide message gives). Vehicles with air keys (CxA, CzA) and vehicles without are
    stacked separately (ValueError)."""
    vehicles = list(vehicles)
    if not vehicles:
        raise ValueError("stack_vehicles: no vehicles")
    n = len(vehicles)
    return VehicleBatch(vehicles[0], {}, (n,), np.full(n, "", dtype=object),
                        _stack([kernel_constants(v) for v in vehicles]))


# What the flat rear keys cannot hold, batchable too (a battery pack moved sideways): the rear
# assembly's centre-of-mass y and its products of inertia I_xy, I_yz (J_xy = -I_xy, as I_xzr)
REAR_EXTRA_KEYS = ("y_r", "I_xyr", "I_yzr")


def vehicle_batch(base, **arrays):
    """A batch of vehicles: the base vehicle with each named parameter replaced by an array.

    Every key must be a numeric parameter of the base vehicle (tyre keys included) or one of
    REAR_EXTRA_KEYS. Samples are checked with the vehicle schema's bounds and the cross-key
    rules of solver.vehicle (crown radius, inertia tensors, rider below the rear mass),
    elementwise; the tensor check covers the flat keys (I_xr, I_yr, I_zr, I_xzr), not the
    REAR_EXTRA_KEYS products.
    """
    unknown = [k for k in arrays if k not in REAR_EXTRA_KEYS and (
        k not in base.params or isinstance(base.params[k], str)
        or isinstance(base.params[k], bool))]
    if unknown:
        raise ValueError(f"vehicle_batch: {unknown[0]!r} is not a numeric parameter of "
                         f"{base.name}")
    values = {k: np.asarray(v, dtype=float) for k, v in arrays.items()}
    shape = np.broadcast_shapes(*(a.shape for a in values.values())) if values else ()
    flat = {k: a for k, a in values.items() if k not in REAR_EXTRA_KEYS}
    params = {**base.params, **{k: np.broadcast_to(a, shape) for k, a in flat.items()}}
    reasons = np.full(shape, "", dtype=object)
    for rule, bad in sample_problems(params, shape):
        reasons[bad & (reasons == "")] = rule
    physical = reasons == ""
    # unphysical samples are solved with the base values (then marked), so nothing downstream
    # sees a negative mass or a non-finite length
    solved = {k: (np.where(physical, a, base.params[k]) if k in flat else a)
              for k, a in params.items()}
    # the flat rear keys follow an edited body exactly (Vehicle.with_rear); what they cannot
    # hold is the base vehicle's unless given as REAR_EXTRA_KEYS
    rear = base.rear
    J = rear.inertia_array
    base_extra = {"y_r": rear.com[1], "I_xyr": -J[0, 1], "I_yzr": -J[1, 2]}
    extra = tuple(np.broadcast_to(values[k], shape) if k in values else base_extra[k]
                  for k in REAR_EXTRA_KEYS)
    constants = kernel_constants_from_params(solved, extra)
    constants = _map_arrays(constants, lambda a: np.broadcast_to(a, shape))
    return VehicleBatch(base, values, shape, reasons, constants)


def _schema_bounds():
    from .vehicle import _schema
    schema = _schema()
    bounds = {}
    for key, prop in schema["properties"].items():
        ref = prop.get("$ref", "")
        if ref.startswith("#/$defs/"):
            prop = {**schema["$defs"][ref.split("/")[-1]], **prop}
        bounds[key] = {k: prop[k] for k in ("minimum", "maximum", "exclusiveMinimum",
                                            "exclusiveMaximum") if k in prop}
    return bounds


def sample_problems(params, shape):
    """(rule, mask of the samples breaking it) for every rule of solver.vehicle, elementwise."""
    out = []
    for key, rule in _schema_bounds().items():
        if key not in params or np.ndim(params[key]) == 0:
            continue
        a = params[key]
        bad = ~np.isfinite(a)
        if "minimum" in rule:
            bad |= a < rule["minimum"]
        if "exclusiveMinimum" in rule:
            bad |= a <= rule["exclusiveMinimum"]
        if "maximum" in rule:
            bad |= a > rule["maximum"]
        if "exclusiveMaximum" in rule:
            bad |= a >= rule["exclusiveMaximum"]
        out.append((f"{key} out of the schema's range", np.broadcast_to(bad, shape)))
    for wheel in ("f", "r"):
        bad = np.asarray(params[f"rho_{wheel}"] > params[f"r_{wheel}"])
        out.append((f"rho_{wheel} > r_{wheel}", np.broadcast_to(bad, shape)))
    # as solver.vehicle: accept_triangle_violation covers the front tensor only, up to
    # TRIANGLE_TOLERANCE of its largest moment
    from .vehicle import TRIANGLE_TOLERANCE
    front_allowance = TRIANGLE_TOLERANCE if params.get("accept_triangle_violation") else 0.0
    for label, keys, allowance in (("front", ("I_xf", "I_yf", "I_zf", "I_xzf"), front_allowance),
                                   ("rear", ("I_xr", "I_yr", "I_zr", "I_xzr"), 0.0)):
        if not any(np.ndim(params[k]) for k in keys):
            continue
        bad = ~tensor_is_physical(*(np.broadcast_to(params[k], shape) for k in keys),
                                  triangle_allowance=allowance)
        out.append((f"{label} inertia not physical", bad))
    if "m_b" in params:
        bad = np.asarray(params["m_b"] >= params["m_r"])
        out.append(("m_b >= m_r", np.broadcast_to(bad, shape)))
    return out


def tensor_is_physical(ixx, iyy, izz, pxz, triangle=True, tol=1e-9, triangle_allowance=0.0):
    """Positive definite and (optionally) the triangle inequality of the principal moments,
    as solver.bodies.physical_problems, for arrays of tensors with one product of inertia; a
    violation up to `triangle_allowance` of the largest moment is accepted (solver.vehicle's
    accept_triangle_violation)."""
    J = np.zeros(np.shape(ixx) + (3, 3))
    J[..., 0, 0], J[..., 1, 1], J[..., 2, 2] = ixx, iyy, izz
    J[..., 0, 2] = J[..., 2, 0] = -pxz
    finite = np.isfinite(J).all(axis=(-1, -2))
    moments = np.linalg.eigvalsh(np.where(finite[..., None, None], J, np.eye(3)))
    a, b, c = moments[..., 0], moments[..., 1], moments[..., 2]
    ok = finite & (a > tol)
    if triangle:
        ok &= ~(a + b < c - tol * np.maximum(c, 1.0) - triangle_allowance * c)
    return ok
