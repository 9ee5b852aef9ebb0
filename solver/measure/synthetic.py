"""Synthetic test files: a stated vehicle solved at stated inputs, plus stated Gaussian noise.

Only for the tests and the README example; the file name always contains `synthetic`, so the
report labels it (the project ships no invented measurements).
"""

from __future__ import annotations

import csv
import io

import numpy as np

from .files import OUTPUTS, SD_SUFFIX, SOLVER_FIELD, Measurement
from .overlay import predict

# Noise of a typical instrumented test (1 sigma): IMU roll, steer encoder, torque sensor.
DEFAULT_NOISE = {"roll_deg": 0.3, "steer_deg": 0.05, "steering_torque_Nm": 0.5}


def synthetic_points(vehicle, speed_kmh, radius_m, noise=None, seed=0, **options) -> dict:
    """Columns of a constant-speed/radius test: inputs exact, outputs = model + N(0, noise^2).

    Points the model reports invalid at these inputs are dropped (no one records them as steady).
    """
    noise = DEFAULT_NOISE if noise is None else noise
    speed, radius = np.broadcast_arrays(np.asarray(speed_kmh, float), np.asarray(radius_m, float))
    m = Measurement(path="<synthetic>", vehicle_id="", test="synthetic",
                    inputs=("speed_kmh", "radius_m"),
                    columns={"speed_kmh": speed.ravel(), "radius_m": radius.ravel()}, outputs=())
    fields = predict(vehicle, m, **options).table()
    keep = fields["valid"]
    rng = np.random.default_rng(seed)
    columns = {"speed_kmh": speed.ravel()[keep], "radius_m": radius.ravel()[keep]}
    for out in OUTPUTS:
        if out not in noise:
            continue
        true = np.asarray(fields[SOLVER_FIELD[out]], float)[keep]
        columns[out] = true + rng.normal(0.0, noise[out], true.size)
        columns[out + SD_SUFFIX] = np.full(true.size, float(noise[out]))
    return columns


def csv_text(columns: dict) -> str:
    """The columns as a measurement CSV (shortest round-trip float text)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    names = list(columns)
    writer.writerow(names)
    for row in zip(*(columns[n] for n in names), strict=True):
        writer.writerow([repr(float(v)) for v in row])
    return out.getvalue()
