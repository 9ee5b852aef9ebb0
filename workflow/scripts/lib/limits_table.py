"""results/tables/limits.csv: the exact limits the model must reach, with their numbers.

1. Whipple benchmark bicycle (Meijaard et al. 2007) with knife-edge wheels and no slip: small-lean
   steady turns against the linearised benchmark equations, both geometry options.
2. Thin tyres and no wheel inertia: V_G^2 = g R_G tan(phi_G) for the centre of mass G.
"""

import numpy as np

from solver import load_vehicle, solve, vehicle_from_mapping
from solver.io import write_rows
from solver.studies.limits import point_mass_law
from solver.studies.whipple import linear_steady_turn, whipple_vehicle_mapping

COLUMNS = ["limit", "case", "quantity", "ours", "exact", "difference"]


def whipple_rows(cfg):
    bike = vehicle_from_mapping(whipple_vehicle_mapping(), source="Meijaard et al. 2007, Table 1")
    roll = cfg["whipple_roll_deg"]
    rows = []
    for geometry in ("exact", "thesis"):
        for speed in cfg["whipple_speeds_mps"]:
            steer, torque = linear_steady_turn(speed, np.radians(roll))
            r = solve(bike, roll_deg=roll, steer_deg=np.degrees(steer), geometry=geometry,
                      tyres="rigid", phi10_deg=90.0).record(0)
            case = f"{geometry}, v = {speed:g} m/s, roll {roll:g} deg"
            rows.append(["Whipple benchmark, no slip", case, "steer torque (N m)",
                         f"{r['steering_torque']:.6g}", f"{torque:.6g}",
                         f"{r['steering_torque'] - torque:.2e}"])
            rows.append(["Whipple benchmark, no slip", case, "speed (m/s)",
                         f"{r['speed_mps']:.6g}", f"{speed:g}",
                         f"{r['speed_mps'] - speed:.2e}"])
    return rows


def thin_tyre_rows(vehicle_file, cfg):
    base = load_vehicle(vehicle_file)
    thin = base.with_params(rho_f=base["r_f"], rho_r=base["r_r"], I_wf=0.0, I_wr=0.0)
    rows = []
    for phi in cfg["thin_roll_deg"]:
        rec = solve(thin, roll_deg=phi, radius_m=cfg["thin_radius_m"]).record(0)
        lhs, rhs = point_mass_law(thin, rec)
        rows.append([f"thin tyres, no wheel inertia ({base.name})",
                     f"R = {cfg['thin_radius_m']:g} m, roll {phi:g} deg",
                     "V_G^2 against g R_G tan(phi_G) (m^2/s^2)", f"{lhs:.6g}", f"{rhs:.6g}",
                     f"{(lhs - rhs) / rhs:+.2%}"])
    return rows


def main(inputs, outputs, params):
    """inputs.vehicle: the thin-tyre vehicle; params.limits: the cases (config `limits`)."""
    cfg = params.limits
    write_rows(outputs.table, COLUMNS,
               whipple_rows(cfg) + thin_tyre_rows(inputs.vehicle, cfg))
