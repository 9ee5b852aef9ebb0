"""results/tables/q_placement.csv (issue 15 item 3): the steering torque at the reference
corners of every vehicle whose tabled b_q lies off the steering axis (GTR and Venox in the
thesis), with Q on the axis (our default) and at the tabled b_q (the appendix program), and
the share of the difference between our model and the thesis's program that the Q placement
explains. The program's N0 is calibrated on Grand King (NaN without it in the run).
"""

from solver.io import write_rows
from solver.studies.calibration import CALIBRATION_VEHICLE
from solver.studies.reproduction import Q_PLACEMENT_COLUMNS, program_nominal_load, q_placement_rows
from solver.vehicle import load_vehicle


def main(inputs, outputs, params):
    """params.vehicles: id -> vehicle file of the run (inputs.vehicles, the same files)."""
    vehicles = {vid: load_vehicle(path) for vid, path in sorted(params.vehicles.items())}
    n0 = (program_nominal_load(vehicles[CALIBRATION_VEHICLE])
          if CALIBRATION_VEHICLE in vehicles else float("nan"))
    rows = q_placement_rows(vehicles, n0)
    write_rows(outputs.q_placement, Q_PLACEMENT_COLUMNS,
               [[r[c] for c in Q_PLACEMENT_COLUMNS] for r in rows])
