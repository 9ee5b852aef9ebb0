"""Model against measurement: read steady-cornering test files, overlay, calibrate.

`files` reads and checks `config/measurements/<vehicle_id>/<test>.csv`, `overlay` solves the model
at the measured inputs, `synthetic` writes stated-vehicle-plus-stated-noise test files for the
tests and the README example; the parameter fit lives in `solver.studies.fitting`.
"""

from .files import COLUMNS, OUTPUTS, Measurement, discover_measurements, read_measurement

__all__ = ["COLUMNS", "OUTPUTS", "Measurement", "discover_measurements", "read_measurement"]
