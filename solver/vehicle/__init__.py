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

from ..base.errors import InputError
from ..base.schema_subset import accepts
from ..io import decode_utf8
from .bodies import Body, make_body, tensor_from_products
from .estimates import ESTIMABLE, ESTIMATE, check_markers, estimate_note, fill_estimates, needed_by
from .keys import SCHEMA_PATH as SCHEMA_PATH  # re-exported: callers read the schema
from .keys import (
    crown_alternatives,
    defaults,
    description,
    group_keys,
    nearest_key,
    properties,
    unit_of,
    units,
    vehicle_schema,
)
from .rules import ERROR, Context, Problem, vehicle_problems
from .rules import TRIANGLE_TOLERANCE as TRIANGLE_TOLERANCE  # re-exported (batch, tests)
from .upright import axis_offset_of_q

LOG = logging.getLogger(__name__)
LOG.addHandler(logging.NullHandler())   # also logged, for whoever configures logging
# Unit slips to suggest when a value is outside its plausible range (x-plausible in the schema):
# (factor applied to the value, what it means), tried in order; keyed by the schema's x-kind.
UNIT_SLIPS = {
    "length": ((1e-3, "millimetres"), (1e-2, "centimetres"), (1e3, "kilometres")),
    "mass": ((1e-3, "grams"), (0.45359237, "pounds")),
    "inertia": ((1e-4, "kg cm^2"), (1e-3, "g m^2"), (1e-6, "g cm^2")),
    "force": ((9.81, "kgf"), (1e3, "kN")),
    "angle": ((180 / math.pi, "radians"),),
    "slip": ((math.pi / 180, "degrees"),),
    "ratio": ((1e-2, "per cent"),),
    "per_radian": ((180 / math.pi, "per degree"),),
}
MAX_VEHICLE_FILE_BYTES = 100_000
VEHICLE_ID = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")
# UNITS (x-kind -> unit), TYRE_DEFAULTS, OTHER_DEFAULTS and RIDER_KEYS are the schema's
# (solver.vehicle.keys), read on first use: see __getattr__ below.
_FROM_SCHEMA = {
    "UNITS": units,
    "TYRE_DEFAULTS": lambda: defaults("tyre"),
    "OTHER_DEFAULTS": lambda: defaults("vehicle"),
    "RIDER_KEYS": lambda: group_keys("rider"),
}


def __getattr__(name):
    """The schema-derived module constants (PEP 562): fresh copies, read from the schema."""
    if name in _FROM_SCHEMA:
        return _FROM_SCHEMA[name]()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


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
    # keys filled by solver.vehicle.estimates: {"key", "value", "rule", ...}
    estimated: tuple = ()
    approximations: tuple = ()     # keys of APPROXIMATIONS
    warnings: tuple = ()           # unusual values and positions, one line each (CLI: stderr)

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
    """Validate a mapping of thesis symbols and return a Vehicle with defaults filled in.

    The keys as written are checked first, before any rule builds on them (estimates, a crown
    radius turned into rho, the inertia tensors): unknown keys (with the nearest known one),
    missing ones, types, bounds and plausible ranges, each named by the key the file wrote.
    Then the cross-key rules of solver.vehicle.rules run on the completed parameters. Values
    outside their usual range, and unusual positions, become `Vehicle.warnings`."""
    if not isinstance(data, dict):
        raise InputError(f"{source}: expected a mapping of thesis symbols to numbers, "
                         f"got {type(data).__name__}", code="not_a_mapping")
    for key in data:
        if not isinstance(key, str):
            raise InputError(f"{source}: key {_short(key)} is not text "
                             f"({type(key).__name__}); expected thesis symbols (text keys such "
                             "as m_f) mapped to numbers", code="key_not_text")
    warnings = check_written_keys(data, source)
    filled, estimated = fill_estimates(data, source)
    estimated_keys = frozenset(r["key"] for r in estimated)
    warnings += _check_magnitudes({k: filled[k] for k in estimated_keys}, source,
                                  {r["key"]: r["rule"] for r in estimated})
    completed = crown_as_torus(filled)
    params = {**defaults("tyre"), **defaults("vehicle"), **completed}
    context = Context(written=data, estimated=estimated_keys)
    warnings = _check_consistency(params, source, context, warnings)
    # a derived value the written keys did not show (the checks above make it rare)
    _check_schema(completed, vehicle_schema(), source)
    texts = tuple(w.text for w in warnings)
    vehicle = Vehicle(params=params, source=source, estimated=estimated, warnings=texts)
    if estimated:
        vehicle = vehicle.with_note(estimate_note(estimated))
    for text in texts:
        LOG.warning("%s", text)
    if params["rider_in_rear"] == "assumed":
        vehicle = vehicle.with_approximation("rider_in_rear_assumed")
    offset = axis_offset_of_q(params)
    if abs(offset) > 1e-3:
        vehicle = vehicle.with_note(
            f"the tabled b_q = {params['b_q']} m lies {offset * 1e3:+.1f} mm off the steering axis "
            "that p, a_n and the caster define; Q is taken on the axis at the height h_q")
    return vehicle


def crown_as_torus(data: dict) -> dict:
    """The mapping with each crown radius t_f / t_r replaced, in its place, by the torus
    centre-line radius rho = r - t the solver reads (a mapping with rho is returned equal)."""
    crowns = {t: (rho, r) for rho, t, r in crown_alternatives().values()}
    if not any(t in data for t in crowns):
        return data
    out = {}
    for key, value in data.items():
        if key in crowns:
            rho, r = crowns[key]
            out[rho] = data[r] - value
        else:
            out[key] = value
    return out


@lru_cache(maxsize=1)
def _written_schema():
    """The vehicle schema without its required keys: each written value against its key."""
    return {**vehicle_schema(), "required": []}


def check_written_keys(data: dict, source="<memory>") -> list:
    """Check the keys of a vehicle mapping as written, before any rule uses them; raise one
    InputError naming the key, or return the warnings (Problem) of values outside their usual
    range. In order: unknown keys, `estimate` where no rule estimates, rho and t of a wheel
    (exactly one), missing required keys (for a spec-sheet vehicle also those its estimates
    need), groups given in part, types and bounds, plausible ranges."""
    props = properties()
    for key in data:
        if key not in props:
            near = nearest_key(key)
            hint = f" (did you mean {near!r}?)" if near else ""
            raise InputError(f"{source}: unknown key {_short(key)}{hint}; expected only the "
                             "thesis symbols of the vehicle schema", code="unknown_key",
                             keys=(key,))
    check_markers(data, source)
    crown_keys = set()
    for rho, t, r in crown_alternatives().values():
        crown_keys |= {rho, t}
        both = (f"{rho} (the torus centre-line radius) or {t} (the tyre's crown radius, "
                f"{rho} = {r} - {t})")
        if rho in data and t in data:
            raise InputError(f"{source}: keys {rho!r} and {t!r} both given; expected exactly one: "
                             f"{both}", code="crown_both_given", keys=(rho, t))
        if rho not in data and t not in data:
            raise InputError(f"{source}: missing required key {rho!r} or {t!r}: expected "
                             f"exactly one: {both}", code="missing_key", keys=(rho, t))
    needs = needed_by(data)
    for key in vehicle_schema()["required"]:
        if key in data or key in ESTIMABLE or key in crown_keys:
            continue
        text = f"{source}: missing required key {key!r}: {description(key)}"
        if key in needs:
            text += f"; the estimates of {', '.join(needs[key])} need it"
        raise InputError(text, code="missing_key", keys=(key,))
    rider = group_keys("rider")
    present = [k for k in rider if k in data]
    if present and len(present) != len(rider):
        missing = [k for k in rider if k not in data]
        raise InputError(f"{source}: rider block incomplete: key {missing[0]!r} missing; "
                         f"expected all of {', '.join(rider)} or none", code="rider_incomplete",
                         keys=(missing[0],))
    values = {k: v for k, v in data.items()
              if not (k in ESTIMABLE and isinstance(v, str) and v == ESTIMATE)}
    for key, value in values.items():
        if isinstance(value, float) and not math.isfinite(value):
            raise InputError(f"{source}: key {key!r}: value {value} is not finite; "
                             f"expected {description(key)}", code="not_finite", keys=(key,))
        if isinstance(value, bool) and key != "accept_triangle_violation":
            raise InputError(f"{source}: key {key!r}: value {value!r} is a boolean; "
                             f"expected {description(key)}", code="boolean", keys=(key,))
    _check_schema(values, _written_schema(), source)
    for key in ("CxA", "CzA"):        # air needs a point to act at (solver.kernel.quasi_steady)
        if values.get(key, 0) > 0 and not ("b_a" in values and "h_a" in values):
            missing = "b_a" if "b_a" not in values else "h_a"
            raise InputError(f"{source}: key {key!r}: value {values[key]} needs the pressure "
                             f"centre; key {missing!r} missing: expected b_a and h_a (m) with it",
                             code="missing_key", keys=(missing, key))
    return _check_magnitudes(values, source)


def _check_magnitudes(data, source, estimated=None):
    """Reject a value outside its key's plausible range (x-plausible), suggesting the unit slip
    that would bring it into the usual range; return a warning (Problem) for each value inside
    the plausible but outside the usual range (x-usual). `estimated`: key -> the rule that
    filled it (named in the message instead of a unit slip)."""
    unusual = []
    props = properties()
    for key, value in data.items():
        prop = props.get(key, {})
        if "x-plausible" not in prop or isinstance(value, bool):
            continue
        low, high = prop["x-plausible"]
        usual_low, usual_high = prop["x-usual"]
        unit = f" {unit_of(key)}".rstrip()
        hint = ""
        if estimated is None:
            for factor, meaning in UNIT_SLIPS.get(prop["x-kind"], ()):
                guess = value * factor
                if usual_low <= guess <= usual_high:
                    hint = f"; did you mean {guess:.4g}{unit} (the value in {meaning})?"
                    break
            what = f"key {key!r}"
        else:
            what = f"key {key!r} (estimated: {estimated[key]})"
        if not low <= value <= high:
            raise InputError(f"{source}: {what}: {value:g}{unit} is outside the plausible "
                             f"range {low:g} to {high:g}{unit} of the {description(key)}{hint}",
                             code="implausible_value", keys=(key,))
        if not usual_low <= value <= usual_high:
            unusual.append(Problem("unusual_value", (key,), "warning",
                                   f"{source}: {what}: {value:g}{unit} is plausible but unusual "
                                   f"(usually {usual_low:g} to {usual_high:g}{unit}){hint}"))
    return unusual


def _short(value, limit=60):
    """repr of a value for a one-line message, cut to `limit` characters."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _check_schema(document, schema, source):
    """The first schema error of `document` as one InputError line. The fast subset decides
    validity (solver.base.schema_subset); jsonschema, imported only for a document it rejects
    (its import costs a third of a small map's start-up), has the last word and the message."""
    if accepts(document, schema):
        return
    import jsonschema
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(document), key=lambda e: (list(e.path), e.message))
    if errors:
        raise _schema_error(errors[0], source, schema)


def _schema_error(error, source, schema):
    """One InputError for a jsonschema error (the first of a sorted list)."""
    if error.validator == "additionalProperties":
        unknown = sorted(set(error.instance) - set(schema["properties"]))
        key = unknown[0] if unknown else "?"
        near = nearest_key(key) if unknown else None
        hint = f" (did you mean {near!r}?)" if near else ""
        return InputError(f"{source}: unknown key {_short(key)}{hint}; expected only the thesis "
                          "symbols of the vehicle schema", code="unknown_key", keys=(key,))
    if error.validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else error.message
        return InputError(f"{source}: missing required key {missing!r}: {description(missing)}",
                          code="missing_key", keys=(missing,))
    key = error.path[0] if error.path else "?"
    return InputError(f"{source}: key {key!r}: value {_short(error.instance)} is not allowed; "
                      f"expected {description(key)}", code="not_allowed", keys=(key,))


def _check_consistency(params, source, context=None, warnings=()):
    """The rules that span several keys (solver.vehicle.rules, the ones a batch checks too):
    raise the first broken error naming its keys; return `warnings` with the broken warning
    rules added (a crown-radius warning replaces its rho key's unusual-value one)."""
    problems = vehicle_problems(params, context or Context())
    for problem in problems:
        if problem.severity == ERROR:
            raise InputError(f"{source}: {problem.text}", code=problem.code, keys=problem.keys)
    added = [Problem(p.code, p.keys, p.severity, f"{source}: {p.text}") for p in problems]
    crowns = {p.keys[0] for p in added if p.code == "crown_radius_unusual"}
    kept = [w for w in warnings if not (w.code == "unusual_value" and w.keys[0] in crowns)]
    return kept + added
