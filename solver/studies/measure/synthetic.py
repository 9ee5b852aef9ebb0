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


def main(argv=None):
    """python -m solver.studies.measure.synthetic VEHICLE --radius R --speed A:B:STEP --seed N
    --out F"""
    import argparse
    import sys
    from decimal import InvalidOperation
    from pathlib import Path

    from ...base.errors import InputError
    from ...base.grids import grid_values
    from ...vehicle import load_vehicle

    parser = argparse.ArgumentParser(prog="python -m solver.studies.measure.synthetic",
                                     description="Write a synthetic constant-radius test file: "
                                     "the model plus stated Gaussian noise on the outputs.")
    parser.add_argument("vehicle")
    parser.add_argument("--radius", type=float, required=True, help="circle radius (m)")
    parser.add_argument("--speed", required=True, help="speeds start:stop:step (km/h)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", required=True, help="file name; must contain 'synthetic'")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="change a vehicle key of the stated truth, e.g. N0_f=250")
    args = parser.parse_args(argv)
    try:
        if "synthetic" not in Path(args.out).name:
            raise InputError(f"--out {args.out}: expected a file name containing 'synthetic'")
        vehicle = load_vehicle(args.vehicle)
        changes = {}
        for item in args.set:
            key, _, value = item.partition("=")
            if key not in vehicle.params:
                raise InputError(f"--set {item}: {key!r} is not a vehicle key")
            changes[key] = float(value)
        start, stop, step = args.speed.split(":")
        if float(step) <= 0 or float(stop) < float(start):
            raise InputError(f"--speed {args.speed}: expected start:stop:step, step > 0")
        speeds = grid_values(start, stop, step)
        columns = synthetic_points(vehicle.with_params(**changes), speeds, args.radius,
                                   seed=args.seed)
    except (InputError, ValueError, InvalidOperation) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(csv_text(columns), encoding="utf-8")
    print(f"{args.out}: {len(columns['radius_m'])} points, noise (1 sigma) {DEFAULT_NOISE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
