"""Handling metrics a designer reads first (issue 8's dashboard, issue 9's study outputs).

One implementation for one vehicle and for a batch of samples: `batch_metrics(vehicle, ...)`
takes a Vehicle or a solver.kernel.batch.VehicleBatch of shape (n,) and returns one array per
metric, every sample at once (no Python loop over samples). `vehicle_metrics(vehicle, **options)` is
that for one vehicle, as structured values (one dict per metric: quantity, corner, value, unit,
valid); the sensitivity and placement studies (solver.studies.sensitivity.vehicle_outputs) read the
arrays. Options are those `solve()` accepts (geometry, equations, bank_deg, tyres, tol,
rear_d0_typo). A metric whose state is invalid (beyond the tyres' envelope, not converged) or
whose line does not exist is NaN in the arrays and value None, valid False in the records: it is
never reported as a number.

Definitions (also printed in the report's model chapter, from DEFINITIONS):
- phi10: the largest valid roll at R_c = 10 m (thesis Fig 4-8), where a tyre reaches its slip
  limit lambda_max: the edge of the model's validity, not the grip limit.
- torque / ratio at a reference corner: steering torque tau and steering ratio xi of the
  steady state at that corner; a corner is (radius, roll) or (radius, speed).
- tau0_speed / delta0_speed: the lowest speed at which the tau = 0 (resp. delta = 0) line
  crosses R_c = line_radius_m: the first sign change between two valid states of a 0.5 deg roll
  scan up to phi10, then the root in roll on that bracket (regula falsi with the Illinois
  halving, to 1e-7 deg), and the speed of the state there.
- torque_gradient: d tau / d a_y at R_c = gradient_radius_m, a_y = V^2 / R_c in g, by central
  difference over roll gradient_roll_deg +- gradient_step_deg (N m per g).
- roll_gradient: d phi / d a_y there, the same way (deg per g).
"""

from __future__ import annotations

import numpy as np

from ..kernel.batch import VehicleBatch, as_batch, kernel_constants, map_arrays, stack_vehicles
from ..kernel.equilibrium import G
from ..states import phi10, solve

# The reference corners of the dashboard, the tornado and the studies (issue 8): a slow tight
# turn given by roll and radius, and a fast open one given by speed and radius, as a rider would
# set them; `text` is how the report names them.
REFERENCE_CORNERS = (
    {"key": "R30_phi15", "radius_m": 30.0, "roll_deg": 15.0, "text": "R 30 m, φ 15°"},
    {"key": "R100_V80", "radius_m": 100.0, "speed_kmh": 80.0, "text": "R 100 m, 80 km/h"},
)
LINE_RADIUS_M = 50.0          # where the tau0 and delta0 line speeds are read
GRADIENT_RADIUS_M = 30.0      # where d tau / d a_y and d phi / d a_y are read
DEFINITIONS = {
    "phi10": ("φ10", "deg", "roll at R_c = 10 m where a tyre reaches its slip limit λ_max: "
              "the edge of the model's validity, not the grip limit"),
    "torque": ("τ", "N m", "steering torque of the steady state at the reference corner"),
    "ratio": ("ξ", "–", "steering ratio R_O / R_C of the steady state at the reference corner"),
    "tau0_speed": ("V(τ0)", "km/h", "lowest speed at which the τ = 0 line crosses R_c"),
    "delta0_speed": ("V(δ0)", "km/h", "lowest speed at which the δ = 0 (ξ∞) line crosses R_c"),
    "torque_gradient": ("dτ/da_y", "N m/g", "steering-torque gradient with lateral "
                        "acceleration a_y = V²/R_c at fixed R_c (central difference in roll)"),
    "roll_gradient": ("dφ/da_y", "deg/g", "roll-angle gradient with lateral acceleration at "
                      "fixed R_c (central difference in roll)"),
}
QUANTITIES = tuple(DEFINITIONS)
CORNER_QUANTITIES = ("torque", "ratio")          # one value per reference corner
LINE_FIELDS = {"tau0_speed": "steering_torque", "delta0_speed": "steer_deg"}
SOLVE_OPTIONS = ("bank_deg", "geometry", "equations", "tyres", "tol", "rear_d0_typo")
LINE_SCAN_STEP_DEG = 0.5
LINE_BLOCK = 8              # scan rolls solved per block (4 deg)
LINE_ITERATIONS = 30        # Illinois steps on the bracket; stops earlier at LINE_TOL_DEG
LINE_TOL_DEG = 1e-7


def samples_of(vehicle) -> VehicleBatch:
    """A batch of shape (n,): a VehicleBatch as it is (flattened), a Vehicle as one sample."""
    batch = as_batch(vehicle)
    return batch.take(np.arange(max(batch.size, 1)))


def as_column(batch: VehicleBatch) -> VehicleBatch:
    """The same samples as shape (n, 1), to broadcast against a row of inputs."""
    n = batch.size
    return VehicleBatch(batch.base, {k: a.reshape(n, 1) for k, a in batch.arrays.items()},
                        (n, 1), batch.reasons.reshape(n, 1),
                        map_arrays(batch.constants, lambda a: a.reshape(n, 1)))


def check_options(options, caller="metrics"):
    """TypeError naming the options `solve()` does not take."""
    unknown = set(options) - set(SOLVE_OPTIONS)
    if unknown:
        raise TypeError(f"{caller}: unknown option(s) {', '.join(sorted(unknown))}")


def batch_metrics(vehicle, *, quantities=QUANTITIES, corners=REFERENCE_CORNERS,
                  line_radius_m=LINE_RADIUS_M, gradient_radius_m=GRADIENT_RADIUS_M,
                  gradient_roll_deg=15.0,
                  gradient_step_deg=1.0, phi10_resolution_deg=1e-3, **options) -> dict:
    """{(quantity, corner key or ''): array (n,)} for the samples of `vehicle`, NaN where the
    metric has no valid value; only the `quantities` asked for are solved."""
    check_options(options)
    batch = samples_of(vehicle)
    out = {}
    p10 = phi10(batch, resolution_deg=phi10_resolution_deg, **options)
    if "phi10" in quantities:
        out[("phi10", "")] = p10
    if any(q in quantities for q in CORNER_QUANTITIES):
        for corner in corners:
            inputs = {k: corner[k] for k in ("radius_m", "roll_deg", "speed_kmh") if k in corner}
            f = solve(batch, **inputs, phi10_deg=np.inf, **options).fields
            for q, field in (("torque", "steering_torque"), ("ratio", "steering_ratio")):
                if q in quantities:
                    out[(q, corner["key"])] = np.where(f["valid"], f[field], np.nan)
    lines = [q for q in LINE_FIELDS if q in quantities]
    if lines:
        top = np.where(np.isfinite(p10), p10, 0.0)
        speeds = line_speeds(batch, [LINE_FIELDS[q] for q in lines], line_radius_m, top,
                              options)
        out.update({(q, ""): v for q, v in zip(lines, speeds, strict=True)})
    if "torque_gradient" in quantities or "roll_gradient" in quantities:
        rolls = gradient_roll_deg + np.array([-gradient_step_deg, gradient_step_deg])
        st = solve(as_column(batch), roll_deg=rolls[None, :], radius_m=gradient_radius_m,
                   phi10_deg=np.inf, **options)
        a_y = st["speed_mps"] ** 2 / gradient_radius_m / G
        da = a_y[:, 1] - a_y[:, 0]
        ok = st["valid"].all(axis=1) & (da > 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            dtau = (st["steering_torque"][:, 1] - st["steering_torque"][:, 0]) / da
            dphi = 2 * gradient_step_deg / da
        for q, v in (("torque_gradient", dtau), ("roll_gradient", dphi)):
            if q in quantities:
                out[(q, "")] = np.where(ok, v, np.nan)
    return {k: np.asarray(v, dtype=float).reshape(batch.size) for k, v in out.items()}


def line_speeds(batch, fields, radius_m, top_deg, options):
    """For each field, the speed (km/h) at its first sign change along R_c = radius_m.

    The 0.5 deg roll scan is solved in blocks of LINE_BLOCK rolls, each for the samples whose
    first sign change of some field is still to be found: the first change on the scan is the
    same as with the whole scan solved at once, and the rolls past it are never solved (the
    lines of the thesis's vehicles lie well below phi10)."""
    rolls = np.arange(0.0, float(np.max(top_deg, initial=0.0)) + 1e-9, LINE_SCAN_STEP_DEG)
    n, k = batch.size, rolls.size
    if k < 2:
        return [np.full(n, np.nan) for _ in fields]
    valid = np.zeros((n, k), dtype=bool)
    z = {f: np.full((n, k), np.nan) for f in fields}
    found = {f: np.zeros(n, dtype=bool) for f in fields}
    first = {f: np.zeros(n, dtype=int) for f in fields}
    open_ = np.arange(n)
    start = 0
    while start < k - 1 and open_.size:
        stop = min(k, start + LINE_BLOCK + 1)          # one roll of overlap: pairs span blocks
        part = rolls[start:stop]
        st = solve(as_column(batch.take(open_)), roll_deg=part[None, :], radius_m=radius_m,
                   phi10_deg=np.inf, **options)
        valid[open_, start:stop] = st["valid"] & (part[None, :] <= top_deg[open_, None] + 1e-9)
        for f in fields:
            z[f][open_, start:stop] = st[f]
            v, zz = valid[open_, start:stop], z[f][open_, start:stop]
            pair = v[:, :-1] & v[:, 1:] & (np.sign(zz[:, :-1]) != np.sign(zz[:, 1:]))
            new = pair.any(axis=1) & ~found[f][open_]
            first[f][open_[new]] = start + np.argmax(pair[new], axis=1)
            found[f][open_[new]] = True
        start = stop - 1
        open_ = open_[~np.all([found[f][open_] for f in fields], axis=0)
                      & (top_deg[open_] >= rolls[min(start, k - 1)])]
    results = []
    for f in fields:
        who = np.flatnonzero(found[f])
        speed = np.full(n, np.nan)
        if who.size:
            i = first[f][who]
            ok, v = _illinois(batch.take(who), f, radius_m, rolls[i], rolls[i + 1],
                              z[f][who, i], z[f][who, i + 1], options)
            speed[who] = np.where(ok, v, np.nan)
        results.append(speed)
    return results


def _illinois(part, field, radius_m, lo, hi, zlo, zhi, options):
    """Roots in roll of `field` along R_c = radius_m for each sample of `part`, bracketed
    [lo, hi] with values of opposite sign (regula falsi with the Illinois halving, batched).
    Returns (valid at the root, speed there)."""
    side = np.zeros(lo.size, dtype=int)
    speed = np.full(lo.size, np.nan)
    ok = np.ones(lo.size, dtype=bool)
    active = np.ones(lo.size, dtype=bool)
    # a root exactly on the scan (z = 0 at its low end) is that state
    at_lo = zlo == 0
    if at_lo.any():
        st = solve(part.take(np.flatnonzero(at_lo)), roll_deg=lo[at_lo], radius_m=radius_m,
                   phi10_deg=np.inf, **options).fields
        speed[at_lo], ok[at_lo] = st["speed_kmh"], st["valid"]
        active &= ~at_lo
    for _ in range(LINE_ITERATIONS):
        rows = np.flatnonzero(active)
        if not rows.size:
            break
        with np.errstate(invalid="ignore", divide="ignore"):
            x = np.where(zhi != zlo, hi - zhi * (hi - lo) / (zhi - zlo), 0.5 * (lo + hi))
        # only the rows still searching are solved (a row's state does not depend on its
        # batch); the others keep their root, and their brackets are no longer read
        st = solve(part if rows.size == lo.size else part.take(rows), roll_deg=x[rows],
                   radius_m=radius_m, phi10_deg=np.inf, **options).fields
        z = np.full(lo.size, np.nan)
        z[rows] = st[field]
        speed[rows], ok[rows] = st["speed_kmh"], st["valid"]
        exact = z == 0
        left = np.sign(z) == np.sign(zlo)
        # Illinois: halve the retained end's value when the same end is kept twice
        keep_hi = left & ~exact
        zhi = np.where(keep_hi & (side == 1), 0.5 * zhi, zhi)
        zlo = np.where(~left & ~exact & (side == -1), 0.5 * zlo, zlo)
        lo, zlo = np.where(keep_hi, x, lo), np.where(keep_hi, z, zlo)
        hi, zhi = np.where(~left & ~exact, x, hi), np.where(~left & ~exact, z, zhi)
        side = np.where(keep_hi, 1, np.where(exact, 0, -1))
        active &= ~exact & (hi - lo > LINE_TOL_DEG)
    return ok, speed


def _record(quantity, value, corner="", radius_m=None):
    ok = bool(np.isfinite(value))
    return {"quantity": quantity, "corner": corner, "radius_m": radius_m,
            "value": float(value) if ok else None, "unit": DEFINITIONS[quantity][1],
            "valid": ok}


def metric_records(values: dict, i: int, corners=REFERENCE_CORNERS, line_radius_m=LINE_RADIUS_M,
                   gradient_radius_m=GRADIENT_RADIUS_M) -> list[dict]:
    """Sample i of batch_metrics' arrays as the dashboard's records (quantity, corner,
    radius_m, value, unit, valid), in the order of DEFINITIONS."""
    out = [_record("phi10", values[("phi10", "")][i], radius_m=10.0)]
    for c in corners:
        for q in CORNER_QUANTITIES:
            out.append(_record(q, values[(q, c["key"])][i], c["key"], c["radius_m"]))
    for q in LINE_FIELDS:
        out.append(_record(q, values[(q, "")][i], radius_m=line_radius_m))
    for q in ("torque_gradient", "roll_gradient"):
        out.append(_record(q, values[(q, "")][i], radius_m=gradient_radius_m))
    return out


def vehicle_metrics(vehicle, *, corners=REFERENCE_CORNERS, line_radius_m=LINE_RADIUS_M,
                    gradient_radius_m=GRADIENT_RADIUS_M, gradient_roll_deg=15.0,
                    gradient_step_deg=1.0,
                    **options) -> list[dict]:
    """The dashboard metrics of one vehicle under `options` (those `solve()` accepts); of
    sample 0 for a VehicleBatch."""
    values = batch_metrics(vehicle, corners=corners, line_radius_m=line_radius_m,
                           gradient_radius_m=gradient_radius_m,
                           gradient_roll_deg=gradient_roll_deg,
                           gradient_step_deg=gradient_step_deg, **options)
    return metric_records(values, 0, corners, line_radius_m, gradient_radius_m)


def fleet_metrics(vehicles, *, corners=REFERENCE_CORNERS, line_radius_m=LINE_RADIUS_M,
                  gradient_radius_m=GRADIENT_RADIUS_M, gradient_roll_deg=15.0,
                  gradient_step_deg=1.0,
                  **options) -> list[list[dict]]:
    """The dashboard metrics of several vehicles under the same options, solved as one batch
    (solver.kernel.batch.stack_vehicles; vehicles with air keys as a second one): one list of
    records per vehicle, in order, each with the bits the vehicle gets on its own (states are solved
    independently; tests/test_report_metrics.py checks it)."""
    vehicles = list(vehicles)
    groups: dict[bool, list[int]] = {}
    for i, v in enumerate(vehicles):
        groups.setdefault(bool(kernel_constants(v)["aero"]), []).append(i)
    out: list = [None] * len(vehicles)
    for members in groups.values():
        part = [vehicles[i] for i in members]
        batch = part[0] if len(part) == 1 else stack_vehicles(part)
        values = batch_metrics(batch, corners=corners, line_radius_m=line_radius_m,
                               gradient_radius_m=gradient_radius_m,
                               gradient_roll_deg=gradient_roll_deg,
                               gradient_step_deg=gradient_step_deg, **options)
        for j, i in enumerate(members):
            out[i] = metric_records(values, j, corners, line_radius_m, gradient_radius_m)
    return out
