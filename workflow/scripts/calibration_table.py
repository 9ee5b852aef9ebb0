"""results/tables/calibration.csv and results/tables/q_placement.csv (issue 15 items 2 and 3).

calibration.csv: N0 under each value the thesis prints for the calibration case (Grand King
phi10 = 24.4 deg in chapter 4, 23.5 deg in chapter 5) and the phi10 of every published variant
under it, beside the thesis's printings (GTR 19.4 / 19.5, p x0.8 29.2 / 29).
q_placement.csv: GTR / Venox steering torque at the reference corners with Q on the steering
axis (our default) and at the tabled b_q (the appendix program), and the share of the
difference between our model and the thesis's program that the Q placement explains.
"""

from solver.calibration import CALIBRATION_COLUMNS, CALIBRATION_VEHICLE, calibration_rows
from solver.io import write_rows
from solver.reproduction import Q_PLACEMENT_COLUMNS, program_nominal_load, q_placement_rows
from solver.vehicle import load_vehicle


def main(inputs, outputs, params):
    """params.vehicles: id -> vehicle file of the run (inputs.vehicles, the same files)."""
    vehicles = {vid: load_vehicle(path) for vid, path in sorted(params.vehicles.items())}
    rows = calibration_rows(vehicles)
    write_rows(outputs.calibration, CALIBRATION_COLUMNS,
               [[r[c] for c in CALIBRATION_COLUMNS] for r in rows])
    n0 = (program_nominal_load(vehicles[CALIBRATION_VEHICLE])
          if CALIBRATION_VEHICLE in vehicles else float("nan"))
    rows = q_placement_rows(vehicles, n0)
    write_rows(outputs.q_placement, Q_PLACEMENT_COLUMNS,
               [[r[c] for c in Q_PLACEMENT_COLUMNS] for r in rows])


if __name__ == "__main__":
    sm = snakemake  # noqa: F821 (injected by Snakemake)
    main(sm.input, sm.output, sm.params)
