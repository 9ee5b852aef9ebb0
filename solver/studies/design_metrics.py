"""The designer's metrics at corners every vehicle reaches (issue 22): one table names them all.

A fixed radius and speed (R 100 m at 80 km/h, about 0.5 g) lies beyond some vehicles' limit,
so they compare at speed and lateral acceleration a_y = V^2 / (R g) instead, the pair of
solve(speed_kmh=, lateral_accel_g=). Every name states the quantity, its unit and its
condition; the same names serve every study, the advisor and the tables:

- phi10_deg: the roll at R 10 m where a tyre reaches its slip limit lambda_max (thesis Fig
  4-8): the edge of the model's validity, not the grip limit;
- max_lateral_accel_g_R<R>: the a_y of that same limit state at radius R (the largest roll at
  R whose state is valid, at 1e-3 deg, then a_y = V psi' / g of its state);
- roll_deg_V<V>_ay<A>, steer_deg_V<V>_ay<A>, torque_Nm_V<V>_ay<A>: the steady state at speed V
  (km/h) and lateral acceleration A (g);
- torque_gradient_Nm_per_g_V<V>, steer_gradient_deg_per_g_V<V>: d tau / d a_y and
  d delta / d a_y at speed V, the slope between GRADIENT_ACCELS_G (R varying), divided by the
  difference of the two states' own a_y;
- tau0_speed_kmh_R<R>, delta0_speed_kmh_R<R>: the lowest speed at which the tau = 0 (delta = 0)
  line crosses R (solver.studies.metrics' line search).

`design_metrics(vehicle, **options)` solves them for every sample of a Vehicle or a VehicleBatch
at once and returns {name: values (n,)} with NaN where there is no valid value, and the reason
for each such value (the invalid state's reason, or why the metric does not exist).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kernel.batch import VehicleBatch
from ..states import PHI10_RADIUS_M, phi10, solve
from .metrics import LINE_RADIUS_M, as_column, check_options, line_speeds, samples_of

SPEEDS_KMH = (30.0, 50.0, 80.0)
ACCELS_G = (0.1, 0.2, 0.3)
LIMIT_RADII_M = (10.0, 50.0)
GRADIENT_ACCELS_G = (0.05, 0.15)
NO_LINE = "no_line"                  # the line does not cross the radius below phi10


@dataclass(frozen=True)
class Metric:
    """One designer metric: what it is called, printed as and measured in, and where."""

    name: str
    symbol: str
    unit: str
    text: str
    kind: str            # phi10, max_accel, corner, gradient, line
    field: str = ""      # the state field a corner, gradient or line reads
    speed_kmh: float | None = None
    accel_g: float | None = None
    radius_m: float | None = None


def _number(x: float) -> str:
    return f"{x:g}"


def metric_table(speeds_kmh=SPEEDS_KMH, accels_g=ACCELS_G, limit_radii_m=LIMIT_RADII_M,
                 line_radius_m=LINE_RADIUS_M) -> tuple[Metric, ...]:
    """Every designer metric for the given corners, in print order."""
    out = [Metric("phi10_deg", "φ10", "deg", "roll at R 10 m where a tyre reaches its slip "
                  "limit λ_max (the edge of the model's validity, not the grip limit)",
                  "phi10", radius_m=PHI10_RADIUS_M)]
    for r in limit_radii_m:
        out.append(Metric(f"max_lateral_accel_g_R{_number(r)}", "a_y,max", "g",
                          f"largest lateral acceleration at R {_number(r)} m before a tyre "
                          "reaches its slip limit", "max_accel", radius_m=float(r)))
    for v in speeds_kmh:
        out.append(Metric(f"torque_gradient_Nm_per_g_V{_number(v)}", "dτ/da_y", "N m/g",
                          f"steering-torque gradient at {_number(v)} km/h", "gradient",
                          "steering_torque", speed_kmh=float(v)))
        out.append(Metric(f"steer_gradient_deg_per_g_V{_number(v)}", "dδ/da_y", "deg/g",
                          f"steer-angle gradient at {_number(v)} km/h", "gradient",
                          "steer_deg", speed_kmh=float(v)))
    for v in speeds_kmh:
        for a in accels_g:
            where = f"{_number(v)} km/h, {_number(a)} g"
            for field, prefix, symbol, unit in (("roll_deg", "roll_deg", "φ", "deg"),
                                                ("steer_deg", "steer_deg", "δ", "deg"),
                                                ("steering_torque", "torque_Nm", "τ", "N m")):
                out.append(Metric(f"{prefix}_V{_number(v)}_ay{_number(a)}", symbol, unit,
                                  f"{symbol} of the steady state at {where}", "corner", field,
                                  speed_kmh=float(v), accel_g=float(a)))
    r = _number(line_radius_m)
    out.append(Metric(f"tau0_speed_kmh_R{r}", "V(τ0)", "km/h", f"lowest speed at which the "
                      f"τ = 0 line crosses R {r} m", "line", "steering_torque",
                      radius_m=float(line_radius_m)))
    out.append(Metric(f"delta0_speed_kmh_R{r}", "V(δ0)", "km/h", f"lowest speed at which the "
                      f"δ = 0 line crosses R {r} m", "line", "steer_deg",
                      radius_m=float(line_radius_m)))
    names = [m.name for m in out]
    assert len(set(names)) == len(names), "metric names must be unique"
    return tuple(out)


METRICS = metric_table()
BY_NAME = {m.name: m for m in METRICS}


def design_metrics(vehicle, *, table=METRICS, phi10_resolution_deg=1e-3,
                   **options) -> tuple[dict, dict]:
    """({name: values (n,)}, {name: reasons (n,) object, '' where valid}) for the samples of a
    Vehicle (n = 1) or a VehicleBatch, every metric of `table` solved for all samples at once."""
    check_options(options, "design_metrics")
    batch: VehicleBatch = samples_of(vehicle)
    n = batch.size
    values, reasons = {}, {}

    def put(metric, value, reason):
        value = np.asarray(value, dtype=float).reshape(n)
        reason = np.asarray(reason, dtype=object).reshape(n)
        bad = ~np.isfinite(value)
        reason = np.where(bad & (reason == ""), "no_valid_state", reason)
        values[metric.name] = np.where(bad, np.nan, value)
        reasons[metric.name] = np.where(bad, reason, "")

    limits = {}
    # the line scans run up to phi10, as the characteristic chart's lines do
    radii = {m.radius_m for m in table if m.kind in ("phi10", "max_accel")}
    if any(m.kind == "line" for m in table):
        radii.add(PHI10_RADIUS_M)
    for r in sorted(radii):
        limits[r] = np.asarray(phi10(batch, radius_m=r, resolution_deg=phi10_resolution_deg,
                                     **options), dtype=float).reshape(n)
    for m in table:
        if m.kind == "phi10":
            put(m, limits[m.radius_m], np.where(np.isfinite(limits[m.radius_m]), "",
                                                 "no_valid_roll"))
        elif m.kind == "max_accel":
            roll = limits[m.radius_m]
            ok = np.isfinite(roll)
            f = solve(batch, roll_deg=np.where(ok, roll, 0.0), radius_m=m.radius_m,
                      phi10_deg=np.inf, **options).fields
            put(m, np.where(ok & f["valid"], f["lateral_accel_g"], np.nan),
                np.where(ok, f["invalid_reason"], "no_valid_roll"))
    corners = [m for m in table if m.kind == "corner"]
    if corners:
        pairs = sorted({(m.speed_kmh, m.accel_g) for m in corners})
        f = solve(as_column(batch), speed_kmh=np.array([p[0] for p in pairs])[None, :],
                  lateral_accel_g=np.array([p[1] for p in pairs])[None, :], phi10_deg=np.inf,
                  **options)
        for m in corners:
            j = pairs.index((m.speed_kmh, m.accel_g))
            valid = f["valid"][:, j]
            put(m, np.where(valid, f[m.field][:, j], np.nan), f["invalid_reason"][:, j])
    gradients = [m for m in table if m.kind == "gradient"]
    if gradients:
        speeds = sorted({m.speed_kmh for m in gradients})
        low, high = GRADIENT_ACCELS_G
        f = solve(as_column(batch), speed_kmh=np.repeat(speeds, 2)[None, :],
                  lateral_accel_g=np.tile([low, high], len(speeds))[None, :],
                  phi10_deg=np.inf, **options)
        for m in gradients:
            j = 2 * speeds.index(m.speed_kmh)
            both = f["valid"][:, j] & f["valid"][:, j + 1]
            da = f["lateral_accel_g"][:, j + 1] - f["lateral_accel_g"][:, j]
            with np.errstate(divide="ignore", invalid="ignore"):
                slope = (f[m.field][:, j + 1] - f[m.field][:, j]) / da
            reason = np.where(f["valid"][:, j], f["invalid_reason"][:, j + 1],
                              f["invalid_reason"][:, j])
            put(m, np.where(both, slope, np.nan), reason)
    lines = [m for m in table if m.kind == "line"]
    for r in sorted({m.radius_m for m in lines}):
        here = [m for m in lines if m.radius_m == r]
        top = np.where(np.isfinite(limits[PHI10_RADIUS_M]), limits[PHI10_RADIUS_M], 0.0)
        speeds = line_speeds(batch, [m.field for m in here], r, top, options)
        for m, speed in zip(here, speeds, strict=True):
            put(m, speed, np.where(np.isfinite(speed), "", NO_LINE))
    return values, reasons

