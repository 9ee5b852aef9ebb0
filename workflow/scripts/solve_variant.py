"""Solve one variant's map; write its map CSV, characteristic lines and region table."""

import maplib as lib

lib.use_workdir_solver()

import numpy as np  # noqa: E402

from solver import SCALAR_FIELDS, load_vehicle, phi10, solve  # noqa: E402
from solver.variants import build_variant  # noqa: E402

sm = snakemake  # noqa: F821 (injected by Snakemake)
job = sm.params.variant
grid = job["grid"]
options = {"bank_deg": job["bank_deg"], "geometry": job["geometry"],
           "equations": job["equations"]}

veh = build_variant(load_vehicle(job["vehicle_file"]), job["spec"])
# phi10: the largest valid roll at R = 10 m; passed on so solve() need not compute it again.
f10 = float(phi10(veh, **options))
roll2d, radius2d = np.meshgrid(np.asarray(grid["roll_deg"], float),
                               np.asarray(grid["radius_m"], float), indexing="ij")
table = solve(veh, roll_deg=roll2d, radius_m=radius2d, phi10_deg=f10, **options).table()
columns = {k: np.asarray(table[k]).ravel() for k in SCALAR_FIELDS}

# Sorted by roll then radius (CONTRACT); the (ij) meshgrid already is, this makes it explicit.
order = np.lexsort((columns["radius_m"], columns["roll_deg"]))
lib.write_csv(sm.output.map, list(SCALAR_FIELDS),
              zip(*(columns[k][order] for k in SCALAR_FIELDS), strict=True))

# The phi10 line: states solved at roll = phi10 over the radius grid.
radii = np.asarray(grid["radius_m"], float)
phi_states = None
if np.isfinite(f10):
    line = solve(veh, roll_deg=np.full(radii.shape, f10), radius_m=radii, phi10_deg=f10,
                 **options).table()
    ok = np.asarray(line["converged"], bool) & np.isfinite(np.asarray(line["speed_kmh"], float))
    phi_states = (radii, np.asarray(line["speed_kmh"], float), np.full(radii.shape, f10), ok)

m = lib.Map(columns)
lines = lib.characteristic_lines(m, phi_states)
lib.write_json(sm.output.lines, lib.lines_json(sm.wildcards.variant,
                                               f10 if np.isfinite(f10) else None, lines))
lib.write_csv(sm.output.regions, lib.REGION_COLUMNS, lib.region_rows(m, lines), digits=6)
valid = np.asarray(columns["valid"], bool)
residual = np.asarray(columns["residual"], float)[valid]
lib.note(sm, f"{sm.wildcards.variant}: {valid.size} states, {int(valid.sum())} valid, "
             f"phi10 = {f10:.3f} deg, largest residual of a valid state = "
             f"{(residual.max() if residual.size else float('nan')):.3g}")
