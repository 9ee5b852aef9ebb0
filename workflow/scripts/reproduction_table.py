"""results/tables/reproduction.csv: can the thesis's own numbers be reproduced?

For every flat-road variant of the vehicles the thesis gives phi10 for (config), phi10 and the
Fig 5-15 speed (R = 30 m, roll = 15 deg) with our model (the run's options) beside the same with
the appendix program's choices (solver.reproduction: thesis geometry, appendix equations, its rear
Magic-Formula inversion with the front tyre's D0 (`Dyr/D0f`, SPEC section 7) and Q at the tabled
b_q). N0 is recalibrated on the same single published case
(Grand King phi10 = 24.4 deg), so every other number is a prediction of "the thesis's
program". A diagnostic of the thesis, never used for our studies.
"""

import csv
import json
import math
from pathlib import Path

import maplib as lib

lib.use_workdir_solver()

from solver import load_vehicle, phi10, solve  # noqa: E402
from solver.reproduction import PROGRAM_OPTIONS, program_nominal_load, program_vehicle  # noqa: E402
from solver.variants import build_variant  # noqa: E402

sm = snakemake  # noqa: F821 (injected by Snakemake)
cfg = sm.params.reproduction
variants = sm.params.variants          # only the vehicles the thesis publishes phi10 for
THESIS = PROGRAM_OPTIONS

calibration = next(v for v in variants.values() if v["vehicle"] == cfg["calibration_vehicle"])
base = load_vehicle(calibration["vehicle_file"])
n0 = program_nominal_load(base, cfg["calibration_phi10_deg"])
roll, radius = cfg["speed_check"]["roll_deg"], cfg["speed_check"]["radius_m"]

rows = []
for vid in sorted(variants):
    item = variants[vid]
    vehicle = load_vehicle(item["vehicle_file"])
    ours = build_variant(vehicle, item["spec"])
    theirs = build_variant(program_vehicle(vehicle, n0), item["spec"])
    values = []
    for vehicle, options in ((ours, {}), (theirs, THESIS)):
        f10 = phi10(vehicle, **options)
        speed = solve(vehicle, roll_deg=roll, radius_m=radius, phi10_deg=90.0,
                      **options).fields["speed_kmh"][0]
        values += [f10, float(speed)]
    rows.append([item["id"], *("" if not math.isfinite(x) else f"{x:.4f}" for x in values)])

Path(sm.output.table).parent.mkdir(parents=True, exist_ok=True)
with open(sm.output.table, "w", newline="", encoding="utf-8") as handle:
    writer = csv.writer(handle, lineterminator="\n")
    writer.writerow(["variant", "phi10_ours_deg", "speed_ours_kmh", "phi10_thesis_program_deg",
                     "speed_thesis_program_kmh"])
    writer.writerows(rows)
with open(sm.output.meta, "w", encoding="utf-8") as handle:
    json.dump({"N0_thesis_program_N": round(n0, 2), "calibration": cfg,
               "options": THESIS}, handle, indent=1, sort_keys=True)
    handle.write("\n")
