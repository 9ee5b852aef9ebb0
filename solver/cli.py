"""Command line: `python -m solver state ...` prints one state as JSON, `map` writes a grid.

Bad input gives one line on stderr naming what and where, exit code 2, and no output file.
Each warning of the vehicle (a value outside its usual range: `Vehicle.warnings`) is one line
`warning: <file>: key ...` on stderr, and the command runs on.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from .base.errors import InputError
from .base.grids import grid_count, grid_values
from .base.heap import keep_freed_heap
from .io import atomic_binary, format_columns_utf8, header_line
from .kernel.geometry import GEOMETRIES
from .kernel.newton import EQUATIONS, Options
from .kernel.quasi_steady import AIR_DENSITY_KG_M3
from .states import SCALAR_FIELDS, check_accel, phi10, solve
from .vehicle import load_vehicle


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise InputError(f"{self.prog}: {message}")


def _number(name, low=None, high=None, low_open=False, high_open=True):
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} {text!r}: expected a number") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{name} {text!r}: expected a finite number")
        if low is not None and (value < low or (low_open and value == low)):
            raise argparse.ArgumentTypeError(
                f"{name} {text}: expected {'>' if low_open else '>='} {low:g}")
        if high is not None and (value > high or (high_open and value == high)):
            raise argparse.ArgumentTypeError(
                f"{name} {text}: expected {'<' if high_open else '<='} {high:g}")
        return value
    return parse


def _grid(name, low=None, high=None, low_open=False):
    element = _number(name, low, high, low_open)

    def parse(text):
        parts = text.split(":")
        if len(parts) == 1:
            return np.array([element(parts[0])])
        if len(parts) != 3:
            raise argparse.ArgumentTypeError(f"{name} {text!r}: expected start:stop:step")
        start, stop = element(parts[0]), element(parts[1])
        step = _number(f"{name} step")(parts[2])
        if step <= 0 or stop < start:
            raise argparse.ArgumentTypeError(
                f"{name} {text!r}: expected start <= stop and a step > 0 (an empty or inverted "
                "grid)")
        count = grid_count(*parts)
        if count > MAX_GRID:
            raise argparse.ArgumentTypeError(
                f"{name} {text!r}: {count} values; expected at most {MAX_GRID} per axis")
        return np.array(grid_values(*parts))
    return parse


MAX_GRID = 10_000
CHUNK_STATES = 32_768   # states solved at once by `map` (about 120 MB of solver arrays)
MAX_WORKERS = 4         # processes solving the chunks of a large map
ROLL = dict(low=-89.999, high=90.0)
RADIUS = dict(low=0.0, low_open=True)


def build_parser():
    parser = _Parser(prog="python -m solver",
                     description="Steady-cornering states of a two-wheeled vehicle (a right "
                                 "turn). Give negative values with '=', e.g. --roll=-5.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    common = _Parser(add_help=False)
    common.add_argument("vehicle", help="id under config/vehicles/ or a path to a YAML file")
    common.add_argument("--bank", type=_number("--bank", -45, 45, high_open=False), default=0.0,
                        help="road bank angle (deg, + toward the centre)")
    common.add_argument("--geometry", choices=GEOMETRIES, default=Options.geometry)
    common.add_argument("--equations", choices=EQUATIONS, default="printed")
    common.add_argument("--accel", type=_number("--accel"), default=0.0,
                        help="longitudinal acceleration (m/s^2, negative = braking)")
    common.add_argument("--air-density", type=_number("--air-density", 0, low_open=True),
                        default=AIR_DENSITY_KG_M3,
                        help="air density (kg/m^3) for a vehicle with CxA or CzA")
    state = sub.add_parser("state", parents=[common], help="one state as JSON")
    state.add_argument("--roll", type=_number("--roll", **ROLL), help="roll angle (deg)")
    state.add_argument("--radius", type=_number("--radius", **RADIUS), help="path radius (m)")
    state.add_argument("--steer", type=_number("--steer", -89.999, 90), help="steer (deg)")
    state.add_argument("--speed", type=_number("--speed", 0, low_open=True),
                       help="speed (km/h)")
    state.add_argument("--lateral-accel", type=_number("--lateral-accel", 0, low_open=True),
                       help="lateral acceleration V^2/(R g) (g), with --speed")
    grid = sub.add_parser("map", parents=[common], help="a roll x radius grid as CSV")
    grid.add_argument("--roll", type=_grid("--roll", **ROLL), default="0:30:0.5")
    grid.add_argument("--radius", type=_grid("--radius", **RADIUS), default="5:300:5")
    grid.add_argument("--out", required=True, help="CSV file to write")
    # the design advisor (issue 23): solver.studies.advisor, imported only when it runs
    advise = sub.add_parser("advise", help="the smallest design change that meets targets")
    advise.add_argument("vehicle", help="id under config/vehicles/ or a path to a YAML file")
    advise.add_argument("--target", action="append", required=True,
                        help="METRIC=GOAL, GOAL one of -20%%, not_worse, at_least:X, at_most:X")
    advise.add_argument("--free", help="comma-separated design parameters (default: all)")
    advise.add_argument("--fixed", help="comma-separated parameters that must not move")
    advise.add_argument("--spread", type=_number("--spread", 0, 1, low_open=True), default=0.15)
    advise.add_argument("--method", choices=("slsqp", "differential_evolution"), default="slsqp")
    advise.add_argument("--draws", type=int, default=32, help="uncertainty draws (0: no check)")
    advise.add_argument("--out", help="proposed vehicle YAML to write")
    # linearised stability in straight running (issue 26): solver.studies.stability
    modes = sub.add_parser("modes", help="eigenvalues against speed, straight or in a steady "
                                         "turn, CSV")
    modes.add_argument("vehicle", help="id under config/vehicles/ or a path to a YAML file")
    modes.add_argument("--speed", type=_grid("--speed", 0), default="20:140:5",
                       help="speeds (km/h), start:stop:step or one value")
    modes.add_argument("--roll", type=_number("--roll", **ROLL), default=0.0,
                       help="roll angle (deg): 0 straight running, > 0 the steady turn at "
                            "that roll")
    modes.add_argument("--hold", choices=("torque", "speed"), default="torque",
                       help="in a turn: torque, the steer and drive torques held, speed free "
                            "(free rolling); speed, the drive holds the speed")
    modes.add_argument("--tyres", choices=("elastic", "rigid"), default="elastic",
                       help="elastic: side forces lag over the relaxation length; rigid: no "
                            "slip, knife-edge wheels (the Whipple bicycle)")
    modes.add_argument("--steer-damping", type=_number("--steer-damping", 0),
                       help="steer damping (N m s/rad); default the vehicle's c_delta")
    return parser


def _modes(args, vehicle):
    from .studies.stability import modes_csv, steer_damping, turn_modes_csv
    if args.roll < 0:
        raise InputError(f"modes: --roll {args.roll:g}: expected a roll >= 0 (the model "
                         "describes right turns)")
    if args.roll > 0 and _has_air(vehicle):
        raise InputError(f"modes: --roll {args.roll:g}: steady-turn modes of a vehicle with "
                         "air (CxA, CzA) are not built; expected a vehicle without them")
    if args.tyres == "elastic" and args.speed.min() <= 0:
        raise InputError(f"modes: --speed {args.speed.min():g}: expected speeds > 0 km/h with "
                         "--tyres elastic (a side force builds up over a rolled distance)")
    if args.roll > 0 and args.speed.min() <= 0:
        raise InputError(f"modes: --roll {args.roll:g} with --speed {args.speed.min():g}: "
                         "expected speeds > 0 km/h in a steady turn")
    if args.roll == 0:
        print(modes_csv(vehicle, args.speed, tyres=args.tyres,
                        steer_damping_Nms=args.steer_damping), end="")
        return
    text, warning = turn_modes_csv(vehicle, args.speed, args.roll, hold=args.hold,
                                   steer_damping_Nms=steer_damping(vehicle, args.steer_damping),
                                   tyres=args.tyres)
    if warning:
        print(f"warning: {warning}", file=sys.stderr)
    print(text, end="")


def _has_air(vehicle):
    return any(float(vehicle.params.get(k, 0.0) or 0.0) > 0 for k in ("CxA", "CzA"))


def _advise(args, vehicle):
    from .studies.advisor_output import advise_command
    print(advise_command(vehicle, args), end="")


def _state(args, vehicle):
    given = {k for k in ("roll", "radius", "steer", "speed", "lateral_accel")
             if getattr(args, k) is not None}
    pairs = ({"roll", "radius"}, {"roll", "steer"}, {"speed", "radius"},
             {"speed", "lateral_accel"})
    if given not in pairs:
        got = ", ".join("--" + k.replace("_", "-") for k in sorted(given)) or "none"
        raise InputError("state: give exactly one of --roll with --radius, --roll with --steer, "
                         f"--speed with --radius, or --speed with --lateral-accel (got {got})")
    if args.steer == 0:
        raise InputError("state: --steer 0: a straight run has no turn radius; expected a "
                         "non-zero steer angle")
    states = solve(vehicle, roll_deg=args.roll, radius_m=args.radius, steer_deg=args.steer,
                   speed_kmh=args.speed, lateral_accel_g=args.lateral_accel,
                   bank_deg=args.bank, geometry=args.geometry,
                   equations=args.equations, accel_mps2=args.accel,
                   air_density_kg_m3=args.air_density)
    record = states.record(0)
    record["masses"] = {"m_f": float(vehicle.params["m_f"]), "m_r": float(vehicle.rear.mass)}
    record["vehicle"] = vehicle.name
    record["options"] = {"bank_deg": args.bank, "geometry": args.geometry,
                         "equations": args.equations, "accel_mps2": args.accel,
                         "air_density_kg_m3": args.air_density}
    print(json.dumps(_jsonable(record), indent=2, sort_keys=False, allow_nan=False))


def _jsonable(value):
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_jsonable(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None if math.isnan(value) else ("inf" if value > 0 else "-inf")
    return value


def _chunk_csv(vehicle, roll, radius, phi10_deg, options, accel_mps2=0.0):
    """CSV lines (UTF-8) of the states of roll x radius (one chunk of a map)."""
    r2, R2 = np.meshgrid(roll, radius, indexing="ij")
    with np.errstate(all="ignore"):
        table = solve(vehicle, roll_deg=r2, radius_m=R2, phi10_deg=phi10_deg,
                      accel_mps2=accel_mps2, **options).table()
    return format_columns_utf8([table[k] for k in SCALAR_FIELDS])


def _workers():
    return min(MAX_WORKERS, len(os.sched_getaffinity(0)))


def write_map(out, vehicle, roll, radius, options, chunk_states=CHUNK_STATES, workers=None,
              accel_mps2=0.0):
    """Solve the roll x radius grid in chunks of whole roll rows and write its CSV.

    phi10 (for the region labels) is found once; each chunk is solved, formatted and appended
    in order, so memory stays bounded for any grid. A map of several chunks is solved by up to
    `workers` processes (default: the usable cores, at most MAX_WORKERS), at most two chunks
    ahead of the writer. States are solved independently, so the bytes depend neither on the
    chunk size nor on the number of processes. `accel_mps2` (one value) applies to every state;
    phi10 stays the constant-speed limit.
    """
    f10 = phi10(vehicle, **options)
    rows = max(1, chunk_states // radius.size)
    chunks = [roll[start:start + rows] for start in range(0, roll.size, rows)]
    workers = _workers() if workers is None else workers
    with atomic_binary(out) as handle:
        handle.write(header_line(SCALAR_FIELDS).encode("utf-8"))
        if workers <= 1 or len(chunks) < 3:
            for part in chunks:
                handle.write(_chunk_csv(vehicle, part, radius, f10, options, accel_mps2))
            return
        from collections import deque
        from concurrent.futures import ProcessPoolExecutor  # only a large map needs them

        with ProcessPoolExecutor(workers) as pool:
            pending = deque()
            for part in chunks:
                pending.append(pool.submit(_chunk_csv, vehicle, part, radius, f10, options,
                                           accel_mps2))
                if len(pending) > workers + 1:
                    handle.write(pending.popleft().result())
            while pending:
                handle.write(pending.popleft().result())


def _map(args, vehicle):
    out = Path(args.out)
    folder = out.parent if str(out.parent) else Path(".")
    if folder.exists() and not folder.is_dir():
        raise InputError(f"--out {out}: {folder} is not a folder")
    if not folder.is_dir():
        raise InputError(f"--out {out}: folder {folder} does not exist")
    if out.exists() and not os.access(out, os.W_OK):
        raise InputError(f"--out {out}: file is not writable")
    options = {"bank_deg": args.bank, "geometry": args.geometry, "equations": args.equations,
               "air_density_kg_m3": args.air_density}
    check_accel(vehicle, args.accel)          # before any work or file
    try:
        write_map(out, vehicle, args.roll, args.radius, options, accel_mps2=args.accel)
    except OSError as exc:
        raise InputError(f"--out {out}: cannot write in {folder} ({exc.strerror})") from None


def main(argv=None):
    keep_freed_heap()
    try:
        args = build_parser().parse_args(argv)
        vehicle = load_vehicle(args.vehicle)
        for warning in vehicle.warnings:   # unusual values: the run goes on, the user is told
            print(f"warning: {warning}", file=sys.stderr)
        with np.errstate(all="ignore"):     # invalid states are reported, not warned about
            {"state": _state, "map": _map, "advise": _advise,
             "modes": _modes}[args.command](args, vehicle)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:          # e.g. piped into `head`
        sys.stderr.close()
        return 0
    return 0
