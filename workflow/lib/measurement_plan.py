"""Which measurement jobs a run has: read at parse time, so a bad file stops the run first.

`plan(measurement_dir, vehicle_files, calibration)` checks every
`<measurement_dir>/<vehicle_id>/<test>.csv` (solver.studies.measure.files) and returns the tests
and the vehicles to calibrate; InputError (one line) on the first bad file. No files, no jobs.
"""

from __future__ import annotations

from pathlib import Path

from solver.base.errors import InputError
from solver.studies.fitting import TIED
from solver.studies.measure import OUTPUTS, discover_measurements
from solver.vehicle.keys import crown_alternatives, vehicle_schema


def plan(measurement_dir, vehicle_files: dict, calibration: dict, config_file="config") -> dict:
    """{"tests": [...], "vehicles": {vehicle_id: [test records]}, "warnings": [...]}."""
    found = discover_measurements(Path(measurement_dir), set(vehicle_files))
    tests, by_vehicle, warnings = [], {}, []
    for m in found:
        record = {"vehicle": m.vehicle_id, "test": m.test, "file": m.path,
                  "synthetic": m.synthetic, "inputs": list(m.inputs), "outputs": list(m.outputs),
                  "n_points": m.n_points, "warnings": list(m.warnings)}
        tests.append(record)
        by_vehicle.setdefault(m.vehicle_id, []).append(record)
        warnings.extend(m.warnings)
    check_calibration(calibration, config_file)
    return {"tests": tests, "vehicles": by_vehicle, "warnings": warnings}


def check_calibration(block: dict, config_file="config"):
    """What the schema cannot say: parameter names are vehicle keys, bounds are in order."""
    properties = vehicle_schema()["properties"]
    # a crown radius t is an input form only (the loader keeps rho = r - t): fit rho or r
    input_forms = {t for _, t, _ in crown_alternatives().values()}
    numeric = sorted(k for k, v in properties.items() if v.get("type") != "string"
                     and v.get("type") != "boolean" and k not in input_forms)
    for name, bounds in block["parameters"].items():
        if name not in numeric and name not in TIED:
            raise InputError(f"{config_file}: key 'calibration.parameters.{name}' is not known: "
                             f"expected a numeric vehicle key or {', '.join(TIED)} "
                             f"(one of {', '.join(numeric)})")
        low, high = bounds
        if not low < high:
            raise InputError(f"{config_file}: key 'calibration.parameters.{name}' = "
                             f"[{low}, {high}]: expected [low, high] with low < high")
    for key in ("weights", "scales"):
        for name in block[key]:
            if name not in OUTPUTS:
                raise InputError(f"{config_file}: key 'calibration.{key}.{name}' is not known: "
                                 f"expected one of {', '.join(OUTPUTS)}")


def test_files(the_plan, vehicle) -> list[str]:
    """The test files of one vehicle (input of its calibration job)."""
    return [t["file"] for t in the_plan["vehicles"].get(vehicle, [])]
