"""results/tables/calibration.csv (issue 15 item 2): N0 under each value the thesis prints for
the calibration case (Grand King phi10 = 24.4 deg in chapter 4, 23.5 deg in chapter 5) and the
phi10 of every published variant under it, beside the thesis's printings (GTR 19.4 / 19.5,
p x0.8 29.2 / 29). It reads only the vehicles the thesis prints a phi10 for
(solver.studies.calibration.CALIBRATION_VEHICLE_IDS).
"""

from solver.io import write_rows
from solver.studies.calibration import CALIBRATION_COLUMNS, calibration_rows
from solver.vehicle import load_vehicle


def main(inputs, outputs, params):
    """params.vehicles: id -> vehicle file of the run (inputs.vehicles, the same files)."""
    vehicles = {vid: load_vehicle(path) for vid, path in sorted(params.vehicles.items())}
    rows = calibration_rows(vehicles)
    write_rows(outputs.calibration, CALIBRATION_COLUMNS,
               [[r[c] for c in CALIBRATION_COLUMNS] for r in rows])
