"""One issue 14 study (params kind `aero` or `accel`, solver.studies.aero): its per-state table
and its summary."""

from pathlib import Path

from solver.io import write_columns, write_json
from solver.studies import aero as aero_studies
from solver.vehicle import load_vehicle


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
