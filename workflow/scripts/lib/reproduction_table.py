"""results/tables/reproduction.csv: can the thesis's own numbers be reproduced?

For every flat-road variant of the vehicles the thesis gives phi10 for (config), phi10 and the
Fig 5-15 speed (R = 30 m, roll = 15 deg) with our model (the run's options) beside the same with
the appendix program's choices (solver.studies.reproduction: thesis geometry, appendix equations,
its rear Magic-Formula inversion with the front tyre's D0 (`Dyr/D0f`, docs/MODEL.md §8.3) and Q at
the tabled b_q). N0 is recalibrated on the same single published case (Grand King phi10 =
24.4 deg), so every other number is a prediction of "the thesis's program". A diagnostic of the
thesis, never used for our studies.
"""

import math

import numpy as np

from solver import load_vehicle, phi10, solve
from solver.io import write_json, write_rows
from solver.studies.line_speed import line_speeds, samples_of
from solver.studies.reproduction import PROGRAM_OPTIONS, program_nominal_load, program_vehicle
from solver.vehicle.variants import build_variant

# the tau0 and delta0 (xi-infinity) lines: their speeds at the line radii decide a line's
# direction in the validation, so the same under the program tells whether its choices
# explain a direction opposite to the thesis's (issue 24: the wheelbase study)
LINES = (("tau0", "steering_torque"), ("delta0", "steer_deg"))


def columns(radii):
    cols = ["variant", "phi10_ours_deg", "speed_ours_kmh", "phi10_thesis_program_deg",
            "speed_thesis_program_kmh"]
    for who in ("ours", "thesis_program"):
        cols += [f"{line}_{who}_R{r:g}_kmh" for line, _ in LINES for r in radii]
    return cols


def line_speeds_at(vehicle, top_deg, radii, options):
    """[tau0 at each radius, delta0 at each radius] (km/h; nan where the line misses it)."""
    fields = [field for _, field in LINES]
    out = {field: [] for field in fields}
    for r in radii:
        speeds = line_speeds(samples_of(vehicle), fields, float(r), np.array([top_deg]),
                             options)
        for field, v in zip(fields, speeds, strict=True):
            out[field].append(float(np.asarray(v).ravel()[0]))
    return [v for field in fields for v in out[field]]


def rows_and_n0(cfg, variants, radii=()):
    """variants: only the vehicles the thesis publishes phi10 for (id -> plan record); radii:
    the line radii (m) at which the tau0 and delta0 line speeds are given."""
    calibration = next(v for v in variants.values() if v["vehicle"] == cfg["calibration_vehicle"])
    n0 = program_nominal_load(load_vehicle(calibration["vehicle_file"]),
                              cfg["calibration_phi10_deg"])
    roll, radius = cfg["speed_check"]["roll_deg"], cfg["speed_check"]["radius_m"]
    rows = []
    for vid in sorted(variants):
        item = variants[vid]
        vehicle = load_vehicle(item["vehicle_file"])
        ours = build_variant(vehicle, item["spec"])
        theirs = build_variant(program_vehicle(vehicle, n0), item["spec"])
        values, lines = [], []
        for built, options in ((ours, {}), (theirs, PROGRAM_OPTIONS)):
            speed = solve(built, roll_deg=roll, radius_m=radius, phi10_deg=90.0,
                          **options).fields["speed_kmh"][0]
            top = phi10(built, **options)
            values += [top, float(speed)]
            lines += line_speeds_at(built, top, radii, options) if math.isfinite(top) else \
                [math.nan] * (len(LINES) * len(radii))
        rows.append([item["id"], *(x if math.isfinite(x) else None for x in values + lines)])
    return rows, n0


def main(inputs, outputs, params):
    cfg = params.reproduction
    radii = [float(r) for r in params.line_radii]
    rows, n0 = rows_and_n0(cfg, params.variants, radii)
    write_rows(outputs.table, columns(radii), rows)
    write_json(outputs.meta, {"N0_thesis_program_N": round(n0, 2), "calibration": cfg,
                              "options": {**PROGRAM_OPTIONS, "q_at_tabled_b_q": True}})
