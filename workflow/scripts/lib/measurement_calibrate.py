"""Calibrate one vehicle to all its tests; write the calibrated vehicle file and the fit report."""

import os

import yaml

from solver import io, load_vehicle, vehicle_from_mapping
from solver.studies.fitting import calibrate, calibrated_yaml
from solver.studies.measure import read_measurement


def main(inputs, outputs, params):
    """inputs: tests (list), vehicle; outputs: vehicle (YAML), fit (JSON);
    params: vehicle_id, parameters, weights, scales, geometry, equations."""
    vehicle = load_vehicle(inputs["vehicle"])
    tests = [read_measurement(f, params["vehicle_id"]) for f in inputs["tests"]]
    options = {"geometry": params["geometry"], "equations": params["equations"]}
    parameters = {k: tuple(v) for k, v in params["parameters"].items()}
    fit = calibrate(vehicle, tests, parameters, params["weights"], params["scales"], **options)
    with open(inputs["vehicle"], encoding="utf-8") as fh:
        raw = yaml.safe_load(fh)
    text = calibrated_yaml(raw, fit, [os.path.basename(t.path) for t in tests])
    vehicle_from_mapping(yaml.safe_load(text), outputs["vehicle"])   # must load as written
    io.write_text(outputs["vehicle"], text)
    io.write_json(outputs["fit"], {
        "vehicle": params["vehicle_id"], "tests": [t.test for t in tests],
        "synthetic": any(t.synthetic for t in tests), **options,
        "parameters": fit.records(), "correlation": fit.correlation.tolist(),
        "condition_index": fit.condition_index, "warnings": fit.warnings,
        "chi2": fit.chi2, "n_residuals": fit.n_residuals, "nfev": fit.nfev,
        "success": fit.success, "message": fit.message,
        "estimated": [r["key"] for r in vehicle.estimated]}, indent=1)
