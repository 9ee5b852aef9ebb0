"""Overlay one test: the model at the measured inputs; predicted outputs, residuals, RMS, bias."""

from solver import io, load_vehicle
from solver.studies.measure import read_measurement
from solver.studies.measure.overlay import overlay_table, residual_stats


def main(inputs, outputs, params):
    """inputs: csv, vehicle; outputs: table, stats; params: vehicle_id, geometry, equations."""
    vehicle = load_vehicle(inputs["vehicle"])
    m = read_measurement(inputs["csv"], params["vehicle_id"])
    options = {"geometry": params["geometry"], "equations": params["equations"]}
    table = overlay_table(vehicle, m, **options)
    io.write_columns(outputs["table"], table)
    io.write_json(outputs["stats"], {
        "vehicle": m.vehicle_id, "vehicle_name": vehicle.name, "test": m.test, "file": m.path,
        "synthetic": m.synthetic,
        "vehicle_file": inputs["vehicle"], "inputs": list(m.inputs), "outputs": list(m.outputs),
        "n_points": m.n_points, "warnings": list(m.warnings), **options,
        "estimated": [r["key"] for r in vehicle.estimated],
        "stats": residual_stats(table, m.outputs)}, indent=1)
