"""Solve one variant's map; write its map CSV, characteristic lines and region table."""

import numpy as np

from solver import SCALAR_FIELDS, load_vehicle, phi10, solve
from solver.io import TABLE_DIGITS, Map, write_columns, write_json, write_rows
from solver.vehicle.variants import build_variant

from . import maplib as lib


def main(inputs, outputs, params):
    """inputs.vehicle: the vehicle file; params.variant: the SOLVE record; params.id: its id.

    Returns the line for the job's log.
    """
    job = params.variant
    grid = job["grid"]
    options = {"bank_deg": job["bank_deg"], "geometry": job["geometry"],
               "equations": job["equations"]}
    veh = build_variant(load_vehicle(inputs.vehicle), job["spec"])
    # phi10: the largest valid roll at R = 10 m; passed on so solve() need not compute it again.
    f10 = float(phi10(veh, **options))
    roll = np.asarray(grid["roll_deg"], float)
    radii = np.asarray(grid["radius_m"], float)
    roll2d, radius2d = np.meshgrid(roll, radii, indexing="ij")   # sorted by roll, then radius
    table = solve(veh, roll_deg=roll2d, radius_m=radius2d, phi10_deg=f10, **options).table()
    columns = {k: np.asarray(table[k]).ravel() for k in SCALAR_FIELDS}
    write_columns(outputs.map, columns)

    # The phi10 line: states solved at roll = phi10 over the radius grid.
    phi_states = None
    if np.isfinite(f10):
        line = solve(veh, roll_deg=np.full(radii.shape, f10), radius_m=radii, phi10_deg=f10,
                     **options).table()
        ok = np.asarray(line["converged"], bool) & np.isfinite(line["speed_kmh"])
        phi_states = (radii, np.asarray(line["speed_kmh"], float), np.full(radii.shape, f10), ok)

    m = Map(columns)
    lines = lib.characteristic_lines(m, phi_states)
    write_json(outputs.lines, lib.lines_json(params.id, f10 if np.isfinite(f10) else None, lines))
    write_rows(outputs.regions, lib.REGION_COLUMNS, lib.region_rows(m, lines), TABLE_DIGITS)
    valid = columns["valid"]
    residual = columns["residual"][valid]
    return (f"{params.id}: {valid.size} states, {int(valid.sum())} valid, phi10 = {f10:.3f} deg, "
            f"largest residual of a valid state = "
            f"{(residual.max() if residual.size else float('nan')):.3g}")
