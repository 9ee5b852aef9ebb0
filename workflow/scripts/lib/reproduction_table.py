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

from solver import load_vehicle, phi10, solve
from solver.io import write_json, write_rows
from solver.studies.reproduction import PROGRAM_OPTIONS, program_nominal_load, program_vehicle
from solver.vehicle.variants import build_variant

COLUMNS = ["variant", "phi10_ours_deg", "speed_ours_kmh", "phi10_thesis_program_deg",
           "speed_thesis_program_kmh"]


def rows_and_n0(cfg, variants):
    """variants: only the vehicles the thesis publishes phi10 for (id -> plan record)."""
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
        values = []
        for built, options in ((ours, {}), (theirs, PROGRAM_OPTIONS)):
            speed = solve(built, roll_deg=roll, radius_m=radius, phi10_deg=90.0,
                          **options).fields["speed_kmh"][0]
            values += [phi10(built, **options), float(speed)]
        rows.append([item["id"], *(x if math.isfinite(x) else None for x in values)])
    return rows, n0


def main(inputs, outputs, params):
    cfg = params.reproduction
    rows, n0 = rows_and_n0(cfg, params.variants)
    write_rows(outputs.table, COLUMNS, rows)
    write_json(outputs.meta, {"N0_thesis_program_N": round(n0, 2), "calibration": cfg,
                              "options": {**PROGRAM_OPTIONS, "q_at_tabled_b_q": True}})
