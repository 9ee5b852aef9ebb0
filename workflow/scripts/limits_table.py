"""results/tables/limits.csv: the exact limits the model must reach, with their numbers.

1. Whipple benchmark bicycle (Meijaard et al. 2007) with knife-edge wheels and no slip: small-lean
   steady turns against the linearised benchmark equations, both geometry options.
2. Thin tyres and no wheel inertia: V_G^2 = g R_G tan(phi_G) for the centre of mass G.
"""

import csv
from pathlib import Path

import maplib as lib

lib.use_workdir_solver()

import numpy as np  # noqa: E402

from solver import load_vehicle, solve, vehicle_from_mapping  # noqa: E402
from solver.limits import point_mass_law  # noqa: E402
from solver.whipple import linear_steady_turn, whipple_vehicle_mapping  # noqa: E402

sm = snakemake  # noqa: F821 (injected by Snakemake)
cfg = sm.params.limits
rows = []

bike = vehicle_from_mapping(whipple_vehicle_mapping(), source="Meijaard et al. 2007, Table 1")
roll = cfg["whipple_roll_deg"]
for geometry in ("exact", "thesis"):
    for speed in cfg["whipple_speeds_mps"]:
        steer, torque = linear_steady_turn(speed, np.radians(roll))
        r = solve(bike, roll_deg=roll, steer_deg=np.degrees(steer), geometry=geometry,
                  tyres="rigid", phi10_deg=90.0).record(0)
        rows.append(["Whipple benchmark, no slip", f"{geometry}, v = {speed:g} m/s, "
                     f"roll {roll:g} deg", "steer torque (N m)", f"{r['steering_torque']:.6g}",
                     f"{torque:.6g}", f"{r['steering_torque'] - torque:.2e}"])
        rows.append(["Whipple benchmark, no slip", f"{geometry}, v = {speed:g} m/s, "
                     f"roll {roll:g} deg", "speed (m/s)", f"{r['speed_mps']:.6g}", f"{speed:g}",
                     f"{r['speed_mps'] - speed:.2e}"])

base = load_vehicle(sm.input.vehicle)
thin = base.with_params(rho_f=base["r_f"], rho_r=base["r_r"], I_wf=0.0, I_wr=0.0)
for phi in cfg["thin_roll_deg"]:
    rec = solve(thin, roll_deg=phi, radius_m=cfg["thin_radius_m"]).record(0)
    lhs, rhs = point_mass_law(thin, rec)
    rows.append([f"thin tyres, no wheel inertia ({base.name})",
                 f"R = {cfg['thin_radius_m']:g} m, roll {phi:g} deg",
                 "V_G^2 against g R_G tan(phi_G) (m^2/s^2)", f"{lhs:.6g}", f"{rhs:.6g}",
                 f"{(lhs - rhs) / rhs:+.2%}"])

Path(sm.output.table).parent.mkdir(parents=True, exist_ok=True)
with open(sm.output.table, "w", newline="", encoding="utf-8") as handle:
    writer = csv.writer(handle, lineterminator="\n")
    writer.writerow(["limit", "case", "quantity", "ours", "exact", "difference"])
    writer.writerows(rows)
