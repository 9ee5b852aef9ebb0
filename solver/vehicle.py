"""Vehicles as data: one flat YAML mapping per vehicle, validated, with tyre defaults filled in."""

from __future__ import annotations

import logging
import math
import re
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from .bodies import Body, make_body, physical_problems, tensor_from_products
from .errors import InputError
from .estimates import estimate_note, fill_estimates
from .geometry import axis_offset_of_q
from .io import decode_utf8
from .schema_subset import accepts

LOG = logging.getLogger(__name__)
LOG.addHandler(logging.NullHandler())   # logged for whoever configures logging, never printed
SCHEMA_PATH = Path(__file__).with_name("schemas") / "vehicle.schema.yaml"
# Unit slips to suggest when a value is outside its plausible range (x-plausible in the schema):
# (factor applied to the value, what it means), tried in order.
UNIT_SLIPS = {
    "length": ((1e-3, "millimetres"), (1e-2, "centimetres"), (1e3, "kilometres")),
    "mass": ((1e-3, "grams"), (0.45359237, "pounds")),
    "inertia": ((1e-4, "kg cm^2"), (1e-3, "g m^2"), (1e-6, "g cm^2")),
    "force": ((9.81, "kgf"), (1e3, "kN")),
    "angle": ((180 / math.pi, "radians"),),
    "slip": ((math.pi / 180, "degrees"),),
    "ratio": ((1e-2, "per cent"),),
}
UNITS = {"length": "m", "mass": "kg", "inertia": "kg m^2", "force": "N", "angle": "deg",
         "slip": "rad", "ratio": ""}
MAX_VEHICLE_FILE_BYTES = 100_000
# accept_triangle_violation covers the front tensor only, and a violation (largest principal
# moment minus the sum of the other two) of at most this fraction of the largest moment: the
# published front tensors violate it by 3.9 % (Grand King), 2.4 % (Venox) and 7.9 % (Choinori).
TRIANGLE_TOLERANCE = 0.10
RIDER_KEYS = ("m_b", "I_xb", "I_yb", "I_zb", "b_b", "h_b", "l_b")
VEHICLE_ID = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")

# Thesis Table 2-1 and chapter 2; N0, mu_f and f_w are not stated by the thesis (SPEC section 2):
# N0 is calibrated once on Grand King's phi10 by the rule of solver.calibration (rounded to
# 0.1 N; tests/test_solver_options.py recomputes it), mu_f and f_w are typical motorcycle-tyre
# rolling-resistance values.
TYRE_DEFAULTS = {
    "d1_f": 14.0, "d1_r": 13.0, "d2_f": 9.0, "d2_r": 4.0,
    "d4_f": 1.2, "d4_r": 1.2, "d5_f": 0.15, "d5_r": 0.4,
    "d6_f": 0.1, "d6_r": 0.1, "d7_f": 0.15, "d7_r": 0.15,
    "C_f": 1.6, "C_r": 1.6,
    "N0_f": 120.5, "N0_r": 120.5,   # solver.calibration.default_nominal_load(), rounded
    "C_phi_f": 0.043, "C_phi_r": 0.04,
    "C_lambda_scale_f": 1.0, "C_lambda_scale_r": 1.0,
    "t0_f": 0.010, "t0_r": 0.009,
    "M1_f": 0.024, "M1_r": 0.028,
    "lambda_max_f": 0.10, "lambda_max_r": 0.075,
    "mu_f": 0.015, "f_w_f": 0.015, "f_w_r": 0.015,
}
OTHER_DEFAULTS = {"I_xzf": 0.0, "accept_triangle_violation": False, "rider_in_rear": "stated"}
# Machine-readable marks of a vehicle or variant resting on an approximation (issue 15 item 4),
# so that tables and the report can mark it wherever it appears.
APPROXIMATIONS = {
    "rider_in_rear_assumed": "the table does not state that the rider is included in m_r and "
                             "the rear inertias; assumed so (rider_in_rear: assumed)",
    "rear_inertia_scaled": "the rider cannot be removed from the published rear inertia by the "
                           "parallel-axis theorem; the rear inertia is scaled by the mass ratio",
}


@dataclass(frozen=True)
class Vehicle:
    """A validated vehicle: its flat parameters plus, for derived variants, an edited rear body."""

    params: dict
    source: str = "<memory>"
    rear_override: Body | None = None
    rider_override: Body | None = field(default=None)
    has_rider_override: bool = False
    notes: tuple = ()
    estimated: tuple = ()     # keys filled by solver.estimates: {"key", "value", "rule", ...}
    approximations: tuple = ()     # keys of APPROXIMATIONS
    warnings: tuple = ()           # unusual but plausible values (one line each)

    @property
    def approximate(self) -> bool:
        """True when the vehicle rests on a stated approximation (see `approximations`)."""
        return bool(self.approximations)

    @property
    def name(self) -> str:
        return str(self.params["name"])

    def __getitem__(self, key):
        return self.params[key]

    @property
    def rear(self) -> Body:
        """Rear assembly (frame, engine, rider as tabled, rear wheel) as one body."""
        if self.rear_override is not None:
            return self.rear_override
        p = self.params
        tensor = tensor_from_products(p["I_xr"], p["I_yr"], p["I_zr"], pxz=p["I_xzr"])
        return make_body(p["m_r"], p["b_r"], 0.0, p["h_r"], tensor, name="rear assembly")

    @property
    def rider(self) -> Body | None:
        """The rider body of the rider block (Table 5-6), or None when the file has none."""
        if self.has_rider_override:
            return self.rider_override
        p = self.params
        if "m_b" not in p:
            return None
        return make_body(p["m_b"], p["b_b"], p["l_b"], p["h_b"],
                         [p["I_xb"], p["I_yb"], p["I_zb"]], name="rider")

    def with_params(self, **changes) -> Vehicle:
        return replace(self, params={**self.params, **changes})

    def with_rear(self, rear: Body, rider: Body | None) -> Vehicle:
        """The vehicle with an edited rear assembly; the rear keys follow the new body."""
        J = rear.inertia_array
        params = {**self.params, "m_r": rear.mass, "b_r": rear.com[0], "h_r": -rear.com[2],
                  "I_xr": J[0, 0], "I_yr": J[1, 1], "I_zr": J[2, 2], "I_xzr": -J[0, 2]}
        return replace(self, params=params, rear_override=rear, rider_override=rider,
                       has_rider_override=True)

    def with_note(self, note: str) -> Vehicle:
        return replace(self, notes=(*self.notes, note))

    def with_approximation(self, key: str) -> Vehicle:
        if key not in APPROXIMATIONS:
            raise ValueError(f"approximation {key!r}: expected one of {', '.join(APPROXIMATIONS)}")
        if key in self.approximations:
            return self
        return replace(self, approximations=(*self.approximations, key))

    def front_tensor(self) -> np.ndarray:
        p = self.params
        return tensor_from_products(p["I_xf"], p["I_yf"], p["I_zf"], pxz=p["I_xzf"])


def with_q_at_tabled_b_q(vehicle) -> Vehicle:
    """The vehicle with Q at the tabled b_q instead of on the steering axis, as the appendix
    program has it (`Xq=Xpr+bq`): only for the thesis's-own-program reproduction (issue 15)."""
    return vehicle.with_params(q_at_tabled_b_q=True).with_note(
        "Q at the tabled b_q, off the steering axis (the appendix program's choice)")


@lru_cache(maxsize=1)
def _schema():
    """The vehicle schema, read once per process (callers only read it). libyaml's loader
    when PyYAML has it: the pure-Python one took 20 ms of every start-up, twice."""
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    with open(SCHEMA_PATH, encoding="utf-8") as handle:
        return yaml.load(handle, Loader=loader)   # noqa: S506 (a safe loader)


def _expected(schema, key):
    prop = schema["properties"].get(key, {})
    return prop.get("description", "a value allowed by the vehicle schema")


def resolve_vehicle_path(spec, search_dirs=None) -> Path:
    """A vehicle id under config/vehicles/ (cwd first, then the repository) or a YAML path."""
    text = str(spec)
    candidate = Path(text)
    if candidate.suffix in (".yaml", ".yml") or candidate.exists():
        if not candidate.is_file():
            raise InputError(f"{text}: vehicle file not found")
        return candidate
    if not VEHICLE_ID.match(text):
        raise InputError(f"vehicle id {text!r}: expected letters, digits, '_', '-' or '.' only")
    dirs = search_dirs or [Path.cwd() / "config" / "vehicles",
                           Path(__file__).resolve().parents[1] / "config" / "vehicles"]
    for folder in dirs:
        path = Path(folder) / f"{text}.yaml"
        if path.is_file():
            return path
    known = sorted({p.stem for d in dirs if Path(d).is_dir() for p in Path(d).glob("*.yaml")})
    raise InputError(f"vehicle {text!r}: no file {text}.yaml in config/vehicles/ "
                     f"(known: {', '.join(known) or 'none'})")


class _UniqueKeyLoader(yaml.SafeLoader):
    """YAML's safe loader, but a key written twice in one mapping is an error naming both
    lines (plain YAML keeps the last value silently)."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                first = seen.get(key)
            except TypeError:          # an unhashable key: let YAML report it
                continue
            line = key_node.start_mark.line + 1
            if first is not None:
                raise _DuplicateKey(f"key {key!r} appears twice, at lines {first} and {line}; "
                                    "expected each key once")
            seen[key] = line
        return super().construct_mapping(node, deep=deep)


class _DuplicateKey(yaml.YAMLError):
    pass


def parse_vehicle_text(data: bytes, source) -> object:
    """The YAML document of a vehicle file's bytes; one-line InputError when it is not one."""
    if len(data) > MAX_VEHICLE_FILE_BYTES:
        raise InputError(f"{source}: {len(data)} bytes; expected a vehicle file of at most "
                         f"{MAX_VEHICLE_FILE_BYTES // 1000} kB (a few dozen key: value lines)")
    text = decode_utf8(data, source, "a UTF-8 YAML file")
    if "\x00" in text:
        line = text[:text.index("\x00")].count("\n") + 1
        raise InputError(f"{source}: NUL byte at line {line}; expected a YAML text file")
    try:
        return yaml.load(text, Loader=_UniqueKeyLoader)   # noqa: S506 (a SafeLoader subclass)
    except _DuplicateKey as exc:
        raise InputError(f"{source}: {exc}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise InputError(f"{source}: YAML syntax error{where}: {problem}") from None
    except RecursionError:
        raise InputError(f"{source}: YAML nested too deeply; expected a flat mapping of thesis "
                         "symbols to numbers") from None


def read_vehicle_file(path) -> tuple[dict, Vehicle]:
    """The one vehicle loader (CLI, pipeline, studies): a file's mapping as written and the
    validated Vehicle. Every problem is one InputError line naming the file (and the key)."""
    path = Path(path)
    if not VEHICLE_ID.match(path.stem):
        raise InputError(f"{path}: file id {path.stem!r} has characters unsafe in a path; "
                         "expected letters, digits, '_', '-' or '.' only")
    try:
        size = path.stat().st_size
        if size > MAX_VEHICLE_FILE_BYTES:
            raise InputError(f"{path}: {size} bytes; expected a vehicle file of at most "
                             f"{MAX_VEHICLE_FILE_BYTES // 1000} kB (a few dozen key: value lines)")
        data = path.read_bytes()
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    mapping = parse_vehicle_text(data, path)
    return mapping, vehicle_from_mapping(mapping, source=str(path))


def load_vehicle(spec) -> Vehicle:
    """Read, validate and complete one vehicle file (id or path)."""
    return read_vehicle_file(resolve_vehicle_path(spec))[1]


def vehicle_from_mapping(data, source="<memory>") -> Vehicle:
    """Validate a mapping of thesis symbols and return a Vehicle with defaults filled in."""
    if not isinstance(data, dict):
        raise InputError(f"{source}: expected a mapping of thesis symbols to numbers, "
                         f"got {type(data).__name__}")
    for key in data:
        if not isinstance(key, str):
            raise InputError(f"{source}: key {_short(key)} is not text "
                             f"({type(key).__name__}); expected thesis symbols (text keys such "
                             "as m_f) mapped to numbers")
    data, estimated = fill_estimates(data, source)
    schema = _schema()
    for key, value in data.items():
        if isinstance(value, float) and not math.isfinite(value):
            raise InputError(f"{source}: key {key!r}: value {value} is not finite; "
                             f"expected {_expected(schema, key)}")
        if isinstance(value, bool) and key != "accept_triangle_violation":
            raise InputError(f"{source}: key {key!r}: value {value!r} is a boolean; "
                             f"expected {_expected(schema, key)}")
    if not accepts(data, schema):
        # invalid, or beyond what solver.schema_subset decides: jsonschema has the last word and
        # gives the message (imported only here: it costs a third of a small map's start-up)
        import jsonschema
        validator = jsonschema.Draft202012Validator(schema)
        errors = sorted(validator.iter_errors(data), key=lambda e: (list(e.path), e.message))
        if errors:
            raise InputError(_schema_message(errors[0], source, schema))
    unusual = _check_magnitudes(data, schema, source)
    params = {**TYRE_DEFAULTS, **OTHER_DEFAULTS, **data}
    _check_consistency(params, source)
    vehicle = Vehicle(params=params, source=source, estimated=estimated,
                      warnings=tuple(unusual))
    if estimated:
        vehicle = vehicle.with_note(estimate_note(estimated))
    for text in unusual:
        LOG.warning("%s", text)
    if params["rider_in_rear"] == "assumed":
        vehicle = vehicle.with_approximation("rider_in_rear_assumed")
    offset = axis_offset_of_q(params)
    if abs(offset) > 1e-3:
        vehicle = vehicle.with_note(
            f"the tabled b_q = {params['b_q']} m lies {offset * 1e3:+.1f} mm off the steering axis "
            "that p, a_n and the caster define; Q is taken on the axis at the height h_q")
    return vehicle


def _check_magnitudes(data, schema, source):
    """Reject a value outside its key's plausible range (x-plausible), suggesting the unit slip
    that would bring it into the usual range; return one line per value inside the plausible
    but outside the usual range (x-usual)."""
    unusual = []
    for key, value in data.items():
        prop = schema["properties"].get(key, {})
        if "x-plausible" not in prop or isinstance(value, bool):
            continue
        low, high = prop["x-plausible"]
        usual_low, usual_high = prop["x-usual"]
        unit = f" {UNITS[prop['x-kind']]}".rstrip()
        hint = ""
        for factor, meaning in UNIT_SLIPS[prop["x-kind"]]:
            guess = value * factor
            if usual_low <= guess <= usual_high:
                hint = f"; did you mean {guess:.4g}{unit} (the value in {meaning})?"
                break
        if not low <= value <= high:
            raise InputError(f"{source}: key {key!r}: {value:g}{unit} is outside the plausible "
                             f"range {low:g} to {high:g}{unit} of the {_expected(schema, key)}"
                             f"{hint}")
        if not usual_low <= value <= usual_high:
            unusual.append(f"{source}: key {key!r}: {value:g}{unit} is plausible but unusual "
                           f"(usually {usual_low:g} to {usual_high:g}{unit}){hint}")
    return unusual


def _short(value, limit=60):
    """repr of a value for a one-line message, cut to `limit` characters."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _schema_message(error, source, schema):
    if error.validator == "additionalProperties":
        allowed = set(schema["properties"])
        unknown = sorted(set(error.instance) - allowed)
        key = unknown[0] if unknown else "?"
        close = [k for k in sorted(allowed) if k.lower() == key.lower()]
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        return (f"{source}: unknown key {_short(key)}{hint}; expected only the thesis symbols "
                "of the vehicle schema")
    if error.validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else error.message
        return f"{source}: missing required key {missing!r}: {_expected(schema, missing)}"
    key = error.path[0] if error.path else "?"
    return (f"{source}: key {key!r}: value {_short(error.instance)} is not allowed; "
            f"expected {_expected(schema, key)}")


def _triangle_violation(body):
    """(c - a - b) / c for principal moments a <= b <= c: > 0 when the inequality fails."""
    a, b, c = np.linalg.eigvalsh(0.5 * (body.inertia_array + body.inertia_array.T))
    return (c - a - b) / c


def _check_consistency(p, source):
    """Checks that span several keys, which the schema cannot express."""
    for key in ("CxA", "CzA"):        # air needs a point to act at (solver.quasi_steady)
        if p.get(key, 0) > 0 and not ("b_a" in p and "h_a" in p):
            missing = "b_a" if "b_a" not in p else "h_a"
            raise InputError(f"{source}: key {key!r}: value {p[key]} needs the pressure centre; "
                             f"key {missing!r} missing: expected b_a and h_a (m) with it")
    for wheel in ("f", "r"):
        if p[f"rho_{wheel}"] > p[f"r_{wheel}"]:
            raise InputError(
                f"{source}: key 'rho_{wheel}': value {p[f'rho_{wheel}']} exceeds r_{wheel} = "
                f"{p[f'r_{wheel}']} (negative crown radius); expected 0 < rho_{wheel} <= r_{wheel}")
    present = [k for k in RIDER_KEYS if k in p]
    if present and len(present) != len(RIDER_KEYS):
        missing = [k for k in RIDER_KEYS if k not in p]
        raise InputError(f"{source}: rider block incomplete: key {missing[0]!r} missing; "
                         f"expected all of {', '.join(RIDER_KEYS)} or none")
    front = make_body(p["m_f"], 0, 0, 1.0, tensor_from_products(
        p["I_xf"], p["I_yf"], p["I_zf"], pxz=p["I_xzf"]))
    rear = make_body(p["m_r"], 0, 0, p["h_r"], tensor_from_products(
        p["I_xr"], p["I_yr"], p["I_zr"], pxz=p["I_xzr"]))
    for label, keys, body in (("front", "I_xf, I_yf, I_zf, I_xzf", front),
                              ("rear", "I_xr, I_yr, I_zr, I_xzr", rear)):
        problems = [q for q in physical_problems(body) if "inertia" in q or "moments" in q]
        if p["accept_triangle_violation"] and label == "front":
            problems = [q for q in problems if "triangle" not in q
                        or _triangle_violation(body) > TRIANGLE_TOLERANCE]
            problems = [q if "triangle" not in q else
                        f"{q} by {_triangle_violation(body):.1%} of the largest moment, more "
                        f"than the {TRIANGLE_TOLERANCE:.0%} accept_triangle_violation covers"
                        for q in problems]
        if problems:
            raise InputError(f"{source}: keys {keys}: the {label} inertia is unphysical: "
                             f"{problems[0]}; expected a positive-definite tensor obeying the "
                             "triangle inequality")
    if "m_b" in p:
        rider = make_body(p["m_b"], 0, 0, p["h_b"], [p["I_xb"], p["I_yb"], p["I_zb"]])
        problems = physical_problems(rider)
        if problems:
            raise InputError(f"{source}: keys I_xb, I_yb, I_zb: the rider body is unphysical: "
                             f"{problems[0]}")
        if p["m_b"] >= p["m_r"]:
            raise InputError(f"{source}: key 'm_b': value {p['m_b']} is not below m_r = "
                             f"{p['m_r']}; expected the rider to be part of the rear assembly")
