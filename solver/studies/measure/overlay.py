"""Overlay: the model solved at a test's measured inputs, the predicted outputs and residuals.

One vectorised solve per test. Residual = measured - predicted. A point whose state the solver
reports invalid (outside the usable envelope, or no converged solution) keeps its numbers where
a solution exists but is flagged and left out of the RMS and bias, never counted as a fit.
"""

from __future__ import annotations

import numpy as np

from ...kernel.equilibrium import G
from ...states import solve
from .files import SOLVER_FIELD, Measurement


def predict(vehicle, measurement: Measurement, **options):
    """Solve the model at every measured point; returns the solver's States (flat rows)."""
    # phi10 only labels regions, which an overlay does not use: skip its extra solves
    return solve(vehicle, **measurement.solve_inputs(), phi10_deg=np.inf, **options)


def lateral_acceleration_g(speed_kmh, radius_m):
    """V^2 / (g R): the horizontal axis riders use for steady-cornering plots."""
    return (np.asarray(speed_kmh) / 3.6) ** 2 / (G * np.asarray(radius_m))


def overlay_table(vehicle, measurement: Measurement, **options) -> dict:
    """Columns of results/measurements/<vehicle>/<test>.csv (dict name -> 1-D array)."""
    fields = predict(vehicle, measurement, **options).table()
    m = measurement
    table = {"point": np.arange(1, m.n_points + 1)}
    for name in m.inputs:
        table[name] = m.columns[name]
    speed = m.columns["speed_kmh"] if "speed_kmh" in m.inputs else fields["speed_kmh"]
    if "speed_kmh" not in m.inputs:
        table["predicted_speed_kmh"] = fields["speed_kmh"]
    table["lateral_acceleration_g"] = lateral_acceleration_g(speed, m.columns["radius_m"])
    for out in m.outputs:
        measured = m.columns[out]
        predicted = np.asarray(fields[SOLVER_FIELD[out]], dtype=float)
        table[f"measured_{out}"] = measured
        sd = m.sd(out)
        table[f"sd_{out}"] = sd if sd is not None else np.full(m.n_points, np.nan)
        table[f"predicted_{out}"] = predicted
        table[f"residual_{out}"] = measured - predicted
    table["valid"] = fields["valid"]
    table["invalid_reason"] = fields["invalid_reason"]
    table["converged"] = fields["converged"]
    table["solver_residual"] = fields["residual"]
    return table


def residual_stats(table, outputs) -> list[dict]:
    """RMS and bias (mean residual) of every output over the valid points."""
    valid = np.asarray(table["valid"], bool)
    rows = []
    for out in outputs:
        r = np.asarray(table[f"residual_{out}"], float)[valid]
        rows.append({
            "output": out,
            "n_valid": int(valid.sum()),
            "n_invalid": int((~valid).sum()),
            "rms": float(np.sqrt(np.mean(r**2))) if r.size else float("nan"),
            "bias": float(np.mean(r)) if r.size else float("nan"),
        })
    return rows
