"""One issue 14 study (params kind `aero` or `accel`, solver.studies.aero): its per-state table
and its summary."""

import os
import sys
from pathlib import Path

ROOT = Path(os.getcwd()) if "snakemake" in globals() else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from solver.io import write_columns, write_json  # noqa: E402
from solver.studies import aero as aero_studies  # noqa: E402
from solver.vehicle import load_vehicle  # noqa: E402


def run(kind, vehicle, p):
    if kind == "aero":
        return aero_studies.aero_study(vehicle, p["air"], p["speed_kmh"], p["radius_m"],
                                       p["check"], p["options"], p["air_density_kg_m3"])
    return aero_studies.accel_study(vehicle, p["radius_m"], p["accel_mps2"], p["speeds_kmh"],
                                    p["report_accel_mps2"], p["options"])


def main(inputs, outputs, params):
    vehicle = load_vehicle(inputs["vehicle"])
    columns, summary = run(params["kind"], vehicle, params["study"])
    write_columns(outputs["table"], columns)
    write_json(outputs["summary"], {"vehicle": Path(inputs["vehicle"]).stem,
                                    "vehicle_name": vehicle.name, **summary}, indent=1)


if "snakemake" in globals():
    sm = snakemake  # noqa: F821 (injected by Snakemake)
    main(dict(sm.input), dict(sm.output), dict(sm.params))
