"""Many vehicles in one solve: the kernel constants (solver constants module) with arrays in
place of some floats; every expression of the kernel is elementwise, so arrays that broadcast
against the state arrays solve many vehicles in one call. `vehicle_batch` builds such a batch
from a base vehicle and parameter arrays and checks every sample with the vehicle rules,
vectorised.
"""

from __future__ import annotations

import numpy as np

from ..vehicle.rules import sample_problems as rule_problems
from .constants import kernel_constants, kernel_constants_from_params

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
        return map_arrays(self.constants, lambda a: np.broadcast_to(a, shape).ravel())

    def flat_reasons(self, shape):
        return np.broadcast_to(self.reasons, shape).ravel()

    def take(self, samples):
        """The batch of some samples (flat indices), as a batch of shape (len(samples),)."""
        samples = np.asarray(samples)
        return VehicleBatch(
            self.base, {k: np.broadcast_to(a, self.shape).ravel()[samples]
                        for k, a in self.arrays.items()}, samples.shape,
            self.reasons.ravel()[samples],
            map_arrays(self.constants, lambda a: a.ravel()[samples]))


def map_arrays(value, fn):
    if isinstance(value, dict):
        return {k: map_arrays(v, fn) for k, v in value.items()}
    if isinstance(value, tuple):
        return tuple(map_arrays(v, fn) for v in value)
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
    constants = map_arrays(constants, lambda a: np.broadcast_to(a, shape))
    return VehicleBatch(base, values, shape, reasons, constants)


def sample_problems(params, shape):
    """(reason, mask of the samples breaking it) for every schema bound and every cross-key
    rule of solver.vehicle.rules (the rules the vehicle loader applies), elementwise over the
    samples; rules whose keys do not vary are skipped. A reason is the rule's code and keys,
    e.g. "rear_com_behind_rear_contact (b_r)"."""
    return [(reason, np.broadcast_to(bad, shape)) for reason, bad in rule_problems(params)]
