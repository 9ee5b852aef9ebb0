"""Measurement files: one CSV per riding test, one row per steady point, checked column by column.

A file lives at `config/measurements/<vehicle_id>/<test>.csv`. Its inputs are the state's inputs,
speed_kmh + radius_m (then roll_deg, if present, is a measured output) or roll_deg + radius_m;
its measured outputs are any of roll_deg, steer_deg, steering_torque_Nm, each with an optional
standard-deviation column `<output>_sd` in the output's unit. Every problem raises InputError
with one line naming the file, the line, the column, the value and what was expected.
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ...base.errors import InputError
from ...io import decode_utf8
from ...kernel.equilibrium import G

SAFE_ID = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")


@dataclass(frozen=True)
class Column:
    unit: str
    meaning: str
    low: float | None = None          # smallest allowed value
    low_open: bool = False            # True: the value must exceed `low`


COLUMNS = {
    "speed_kmh": Column("km/h", "speed of the rear contact point (input)", 0.0, True),
    "radius_m": Column("m", "radius of the rear contact point's path (input)", 0.0, True),
    "roll_deg": Column("deg", "roll angle, leaning toward the turn centre (input when there is no "
                              "speed_kmh column, else measured output)", 0.0),
    "steer_deg": Column("deg", "steering angle about the steering axis (measured output)"),
    "steering_torque_Nm": Column("N m", "rider's steering torque, > 0 toward the inside of the "
                                        "turn (measured output)"),
}
OUTPUTS = ("roll_deg", "steer_deg", "steering_torque_Nm")
# the solver's field for each measured output
SOLVER_FIELD = {"roll_deg": "roll_deg", "steer_deg": "steer_deg",
                "steering_torque_Nm": "steering_torque"}
SD_SUFFIX = "_sd"
for _out in OUTPUTS:
    COLUMNS[_out + SD_SUFFIX] = Column(COLUMNS[_out].unit, f"standard deviation of {_out}",
                                       0.0, True)
# A roll column below this everywhere, while speed and radius imply more than RADIANS_IMPLIED_DEG,
# was most likely written in radians (1.6 rad = 92 deg: any real roll in radians is below it).
RADIANS_LIMIT = 1.6
RADIANS_IMPLIED_DEG = 10.0


def is_synthetic(test_name) -> bool:
    """Synthetic data are named so (the project ships no invented measurements)."""
    return "synthetic" in str(test_name).lower()


@dataclass(frozen=True)
class Measurement:
    """One checked test file."""

    path: str
    vehicle_id: str
    test: str
    inputs: tuple                       # ("speed_kmh", "radius_m") or ("roll_deg", "radius_m")
    columns: dict                       # column name -> float array (one value per row)
    outputs: tuple                      # measured outputs, in OUTPUTS order
    warnings: tuple = field(default=())

    @property
    def n_points(self) -> int:
        return len(self.columns["radius_m"])

    @property
    def synthetic(self) -> bool:
        return is_synthetic(self.test)

    def sd(self, output):
        """The stated standard deviation of an output per row, or None."""
        return self.columns.get(output + SD_SUFFIX)

    def solve_inputs(self) -> dict:
        """Keyword arguments of `solve()` for the measured inputs."""
        return {name: self.columns[name] for name in self.inputs}


def _where(source, line, column, value):
    return f"{source}: line {line}, column '{column}': value {value!r}"


def parse_measurement(text, source, vehicle_id, test) -> Measurement:
    """Check the text of one test file and return its columns (InputError on the first problem)."""
    # (line number as an editor shows it, cells); blank lines are skipped
    rows = [(n, next(csv.reader([line]))) for n, line in enumerate(text.splitlines(), 1)
            if line.strip()]
    if not rows:
        raise InputError(f"{source}: empty file; expected a header line of column names "
                         f"({', '.join(COLUMNS)}) and one row per steady point")
    header = [h.strip() for h in rows[0][1]]
    seen = set()
    for name in header:
        if name in seen:
            raise InputError(f"{source}: line 1: column '{name}' appears twice; expected each "
                             "column once")
        seen.add(name)
        if name not in COLUMNS:
            close = [c for c in COLUMNS if c.lower() == name.lower()
                     or c.split("_")[0] == name.split("_")[0]]
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise InputError(f"{source}: line 1: unknown column '{name}'{hint}; expected columns "
                             f"of: {', '.join(f'{c} ({COLUMNS[c].unit})' for c in COLUMNS)}")
    if "radius_m" not in seen:
        raise InputError(f"{source}: line 1: missing column 'radius_m'; expected the radius (m) "
                         "with speed_kmh or roll_deg as the inputs of every point")
    if "speed_kmh" in seen:
        inputs = ("speed_kmh", "radius_m")
    elif "roll_deg" in seen:
        inputs = ("roll_deg", "radius_m")
    else:
        raise InputError(f"{source}: line 1: neither 'speed_kmh' nor 'roll_deg'; expected one of "
                         "the input pairs speed_kmh + radius_m or roll_deg + radius_m")
    outputs = tuple(o for o in OUTPUTS if o in seen and o not in inputs)
    if not outputs:
        raise InputError(f"{source}: line 1: no measured output column; expected at least one of "
                         f"{', '.join(o for o in OUTPUTS if o not in inputs)}")
    for name in header:
        if name.endswith(SD_SUFFIX) and name[:-len(SD_SUFFIX)] not in outputs:
            raise InputError(f"{source}: line 1: column '{name}' without its measured output "
                             f"'{name[:-len(SD_SUFFIX)]}'; expected a standard deviation only "
                             "beside a measured output")
    if len(rows) == 1:
        raise InputError(f"{source}: no data rows after the header; expected one row per steady "
                         "point")
    values = {name: [] for name in header}
    for line_no, row in rows[1:]:
        if len(row) != len(header):
            raise InputError(f"{source}: line {line_no}: {len(row)} cells; expected "
                             f"{len(header)}, one per column of the header")
        for name, cell in zip(header, row, strict=True):
            values[name].append(_number(cell.strip(), source, line_no, name))
    columns = {name: np.array(v, dtype=float) for name, v in values.items()}
    measurement = Measurement(path=str(source), vehicle_id=vehicle_id, test=test, inputs=inputs,
                              columns=columns, outputs=outputs)
    return _with_warnings(measurement)


def _number(cell, source, line, column):
    spec = COLUMNS[column]
    what = f"a number in {spec.unit}"
    if cell == "":
        raise InputError(f"{_where(source, line, column, cell)} is empty; expected {what}")
    try:
        value = float(cell)
    except ValueError:
        raise InputError(f"{_where(source, line, column, cell)} is not a number; expected "
                         f"{what}") from None
    if not math.isfinite(value):
        raise InputError(f"{_where(source, line, column, cell)} is not finite; expected {what}")
    if spec.low is not None and (value < spec.low or (spec.low_open and value == spec.low)):
        op = ">" if spec.low_open else ">="
        raise InputError(f"{_where(source, line, column, cell)}: expected {spec.meaning}, "
                         f"{op} {spec.low:g} {spec.unit}")
    return value


def _with_warnings(m: Measurement) -> Measurement:
    warnings = []
    roll = m.columns.get("roll_deg")
    if roll is not None and np.all(np.abs(roll) < RADIANS_LIMIT) and "speed_kmh" in m.columns:
        v = m.columns["speed_kmh"] / 3.6
        implied = np.degrees(np.arctan(v**2 / (G * m.columns["radius_m"])))
        if implied.max() > RADIANS_IMPLIED_DEG:
            warnings.append(
                f"{m.path}: column 'roll_deg': every value is below {RADIANS_LIMIT} while speed "
                f"and radius imply up to {implied.max():.0f} deg; expected degrees (radians?)")
    return Measurement(**{**m.__dict__, "warnings": tuple(warnings)})


def read_measurement(path, vehicle_id=None) -> Measurement:
    """Read one test file; the vehicle id is its directory's name unless given."""
    path = Path(path)
    test = path.stem
    if not SAFE_ID.match(test):
        raise InputError(f"{path}: test name {test!r} has characters unsafe in a path; expected "
                         "letters, digits, '_', '-' or '.' only")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    text = decode_utf8(raw, path, "a UTF-8 (or ASCII) CSV file")
    return parse_measurement(text, str(path), vehicle_id or path.parent.name, test)


def discover_measurements(folder, vehicle_ids) -> list[Measurement]:
    """Every `<folder>/<vehicle_id>/*.csv`, checked; a folder of an unknown vehicle is an error."""
    folder = Path(folder)
    if not folder.is_dir():
        return []
    found = []
    for sub in sorted(p for p in folder.iterdir() if p.is_dir() and not p.name.startswith(".")):
        files = sorted(sub.glob("*.csv"))
        if not files:
            continue
        if sub.name not in vehicle_ids:
            raise InputError(f"{sub}: directory of unknown vehicle {sub.name!r}; expected the id "
                             f"of a vehicle file (one of: {', '.join(sorted(vehicle_ids))})")
        found.extend(read_measurement(f, sub.name) for f in files)
    return found
