# Config validation and the study -> variant expansion shared by every rule.
#
# Everything here runs when Snakemake parses the workflow, so bad input stops the run before any
# job starts, with one line naming the file, the key, the value and what was expected.

import difflib
import json
import re
import sys
from decimal import Decimal, InvalidOperation
from pathlib import Path

import jsonschema
import yaml
from snakemake.utils import validate

ROOT = Path(workflow.basedir)
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))  # the solver/ next to this Snakefile is the one tracked below

from workflow.lib.plan import jobs_import_solver_from  # noqa: E402 (needs the path above)

jobs_import_solver_from(ROOT)

from solver.grids import grid_count, grid_values  # noqa: E402 (needs the path above)
from solver.estimates import fill_estimates  # noqa: E402
from solver.errors import InputError  # noqa: E402

# The file a bad key came from: the last --configfile if given, else the Snakefile's default.
_CONFIG_FILES = list(workflow.overwrite_configfiles or []) or list(workflow.configfiles)
CONFIG_FILE = str(_CONFIG_FILES[-1]) if _CONFIG_FILES else "config/config.yaml"
if Path(CONFIG_FILE).is_absolute() and Path(CONFIG_FILE).is_relative_to(Path.cwd()):
    CONFIG_FILE = str(Path(CONFIG_FILE).relative_to(Path.cwd()))
CONFIG_SCHEMA = ROOT / "workflow/schemas/config.schema.yaml"
VEHICLE_SCHEMA = ROOT / "workflow/schemas/vehicle.schema.yaml"
SAFE_ID = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")
VARIANT_RE = r"[A-Za-z0-9_][A-Za-z0-9_.+-]*"


class PipelineInputError(SystemExit):
    """Stops Snakemake with exactly one line (SystemExit: no traceback is printed)."""

    def __init__(self, message):
        super().__init__("Error: " + " ".join(str(message).split()))


def fail(file, key, value, expected):
    raise PipelineInputError(f"{file}: key '{key}' = {json.dumps(value)}: expected {expected}")


def _expected(error):
    if isinstance(error.schema, dict) and error.schema.get("description"):
        return error.schema["description"]
    if error.validator == "enum":
        return "one of " + ", ".join(map(str, error.validator_value))
    if error.validator == "type":
        return f"a value of type {error.validator_value}"
    if error.validator in ("minimum", "exclusiveMinimum"):
        op = ">=" if error.validator == "minimum" else ">"
        return f"a number {op} {error.validator_value}"
    if error.validator in ("maximum", "exclusiveMaximum"):
        op = "<=" if error.validator == "maximum" else "<"
        return f"a number {op} {error.validator_value}"
    return error.message


def dotted(path):
    """['a', 'b', 0] -> 'a.b[0]'."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def check_schema(data, schema_path, file):
    """Validate `data` with a JSON schema; on error stop with one line (file, key, value)."""
    schema = yaml.safe_load(Path(schema_path).read_text())
    error = jsonschema.exceptions.best_match(
        jsonschema.Draft202012Validator(schema).iter_errors(data)
    )
    if error is not None:
        path = list(error.absolute_path)
        if error.validator == "required":
            missing = re.findall(r"'([^']+)' is a required property", error.message)
            key = dotted(path + missing[:1])
            raise PipelineInputError(f"{file}: key '{key}' is missing: expected it to be set")
        if error.validator in ("additionalProperties", "propertyNames"):
            extra = re.findall(r"'([^']+)'", error.message)
            known = sorted((error.schema.get("properties") or {}) if isinstance(
                error.schema, dict) else [])
            hint = f"one of: {', '.join(known)}" if known else "a documented key"
            close = difflib.get_close_matches(extra[0], known, n=1) if extra and known else []
            if close:
                hint = f"'{close[0]}' or another of: {', '.join(known)}"
            raise PipelineInputError(
                f"{file}: key '{dotted(path + extra[:1])}' is not known: expected {hint} "
                f"(see {Path(schema_path).name})"
            )
        fail(file, dotted(path) or "(top level)", error.instance, _expected(error))
    validate(data, str(schema_path), set_default=True)


def parse_grid(text, key, low=None, low_open=False, high=None, high_open=False, what=""):
    """'start:stop:step' (both ends included) -> list of floats, checked."""
    try:
        start, stop, step = (Decimal(part.strip()) for part in str(text).split(":"))
    except (ValueError, InvalidOperation):
        fail(CONFIG_FILE, key, text, 'a grid "start:stop:step" of three numbers')
    if step <= 0:
        fail(CONFIG_FILE, key, text, 'a grid "start:stop:step" with step > 0')
    if stop < start:
        fail(CONFIG_FILE, key, text, 'a non-empty grid "start:stop:step" with stop >= start')
    for end in (start, stop):
        if low is not None and (end < low or (low_open and end == low)):
            fail(CONFIG_FILE, key, text, f"{what} {'>' if low_open else '>='} {low}")
        if high is not None and (end > high or (high_open and end == high)):
            fail(CONFIG_FILE, key, text, f"{what} {'<' if high_open else '<='} {high}")
    if grid_count(start, stop, step) > 100000:
        fail(CONFIG_FILE, key, text, "a grid of at most 100000 points")
    return grid_values(start, stop, step)


# --------------------------------------------------------------------------- config and grids
check_schema(config, CONFIG_SCHEMA, CONFIG_FILE)

ROLL_GRID = parse_grid(
    config["maps"]["roll_deg"], "maps.roll_deg", low=-90, low_open=True, high=90,
    high_open=True, what="every roll angle (deg)",
)
RADIUS_GRID = parse_grid(
    config["maps"]["radius_m"], "maps.radius_m", low=0, low_open=True, what="every radius (m)"
)
GRID = {"roll_deg": ROLL_GRID, "radius_m": RADIUS_GRID}
GEOMETRY = config["maps"]["geometry"]
EQUATIONS = config["maps"]["equations"]


def study(name):
    """The config block of a study, or None when absent or disabled."""
    block = config.get(name)
    if block is None or not block.get("enabled", True):
        return None
    return block


# --------------------------------------------------------------------------- vehicles
VEHICLES_DIR = Path(config["vehicles_dir"])
if not (ROOT / VEHICLES_DIR).is_dir() and not VEHICLES_DIR.is_dir():
    fail(CONFIG_FILE, "vehicles_dir", str(VEHICLES_DIR), "an existing directory of vehicle files")

VEHICLE_FILES = {}
VEHICLE_DATA = {}
_names = {}
for _path in sorted(VEHICLES_DIR.glob("*.yaml")):
    _vid = _path.stem
    if not SAFE_ID.match(_vid):
        raise PipelineInputError(
            f"{_path}: file id {json.dumps(_vid)} is unsafe in a path: expected letters, digits, "
            "'_', '.', '-' only"
        )
    try:
        _data = yaml.safe_load(_path.read_text())
    except yaml.YAMLError as exc:
        _mark = getattr(exc, "problem_mark", None)
        _where = f" line {_mark.line + 1}" if _mark is not None else ""
        raise PipelineInputError(f"{_path}:{_where} YAML syntax error: {exc.problem or exc}")
    if not isinstance(_data, dict):
        raise PipelineInputError(f"{_path}: expected a mapping of vehicle keys, got {_data!r}")
    if VEHICLE_SCHEMA.exists():
        try:  # keys marked `estimate` (or omitted inertias) are filled as the solver fills them
            _filled = fill_estimates(_data, _path)[0]
        except InputError as exc:
            raise PipelineInputError(str(exc))
        check_schema(_filled, VEHICLE_SCHEMA, _path)
    _name = _data.get("name", _vid)
    if _name in _names:
        fail(_path, "name", _name, f"a name not already used by {_names[_name]}")
    _names[_name] = _path
    VEHICLE_FILES[_vid] = str(_path)
    VEHICLE_DATA[_vid] = _data
if not VEHICLE_FILES:
    fail(CONFIG_FILE, "vehicles_dir", str(VEHICLES_DIR), "a directory with at least one *.yaml")


def vehicle_ref(key, vid):
    """A vehicle id named in the config, checked to exist."""
    if vid not in VEHICLE_FILES:
        fail(CONFIG_FILE, key, vid, f"a vehicle file in {VEHICLES_DIR}/ (one of: "
             f"{', '.join(VEHICLE_FILES)})")
    return vid


def has_rider(vid):
    return "m_b" in VEHICLE_DATA[vid]


def vname(vid):
    return str(VEHICLE_DATA[vid].get("name", vid))


def num(value):
    """Compact, stable text for a number in an id or label."""
    return f"{value:g}"


# --------------------------------------------------------------------------- variants
VARIANTS = {}  # id -> manifest record (plus vehicle_file, config key)
_by_key = {}


def add_variant(vid, study_name, vehicle, label, spec, key, bank=0.0, geometry=None,
                equations=None, grid=None):
    """Register a variant; an identical (vehicle, spec, bank, options, grid) reuses the id."""
    geometry = geometry or GEOMETRY
    equations = equations or EQUATIONS
    grid = grid or GRID
    ident = json.dumps([vehicle, spec, float(bank), geometry, equations, grid], sort_keys=True)
    if ident in _by_key:
        first = VARIANTS[_by_key[ident]]
        if study_name not in first["studies"]:
            first["studies"].append(study_name)
        return first["id"]
    if vid in VARIANTS:
        fail(CONFIG_FILE, key, vid, "a variant id not already used by another variant")
    VARIANTS[vid] = {
        "id": vid,
        "study": study_name,
        "studies": [study_name],
        "vehicle": vehicle,
        "label": label,
        "spec": spec,
        "bank_deg": float(bank),
        "geometry": geometry,
        "equations": equations,
        "vehicle_file": VEHICLE_FILES[vehicle],
        "grid": grid,
        "config_key": key,
    }
    _by_key[ident] = vid
    return vid


def base_variant(vehicle, study_name, key):
    return add_variant(vehicle, study_name, vehicle, vname(vehicle), {"kind": "base"}, key)


STUDIES = {}

# SPEC 3.1: every vehicle file, with rider, and empty where the file has a rider block.
if (_c := study("comparison")) is not None:
    _rows = []
    for _vid in VEHICLE_FILES:
        _rows.append({"id": base_variant(_vid, "comparison", "comparison"), "vehicle": _vid,
                      "rider": has_rider(_vid)})
        if _c.get("empty", True) and has_rider(_vid):
            _rows.append({"id": add_variant(f"{_vid}-empty", "comparison", _vid,
                                            f"{vname(_vid)} (empty)", {"kind": "empty"},
                                            "comparison.empty"),
                          "vehicle": _vid, "rider": False})
    STUDIES["comparison"] = {"rows": _rows}

# SPEC 3.2: one parameter at a time.
if (_c := study("perturbation")) is not None:
    _base = vehicle_ref("perturbation.base", _c["base"])
    _rows = []
    for _param in _c["parameters"]:
        for _f in sorted(set(_c["factors"]) | set(_c.get("extra_factors", {}).get(_param, []))):
            _rows.append({
                "id": add_variant(f"{_base}-{_param}-x{num(_f)}", "perturbation", _base,
                                  f"{vname(_base)}, {_param} x{num(_f)}",
                                  {"kind": "perturb", "parameter": _param, "factor": float(_f)},
                                  f"perturbation.parameters.{_param}"),
                "parameter": _param, "factor": float(_f),
            })
    for _param in _c.get("extra_factors", {}):
        if _param not in _c["parameters"]:
            fail(CONFIG_FILE, f"perturbation.extra_factors.{_param}", _param,
                 "a parameter also listed in perturbation.parameters")
    STUDIES["perturbation"] = {
        "base": base_variant(_base, "perturbation", "perturbation.base"), "rows": _rows,
    }

# SPEC 3.3: body edits on the GTR.
if (_c := study("powertrain")) is not None:
    _base = vehicle_ref("powertrain.base", _c["base"])
    _rows = []
    for _key, _v in _c["variants"].items():
        _bodies = {"remove": [], "add": []}
        for _what in ("remove", "add"):
            for _i, _bname in enumerate(_v.get(_what, [])):
                if _bname not in _c["bodies"]:
                    fail(CONFIG_FILE, f"powertrain.variants.{_key}.{_what}[{_i}]", _bname,
                         "a body defined under powertrain.bodies (one of: "
                         f"{', '.join(_c['bodies'])})")
                _bodies[_what].append({"name": _bname, **_c["bodies"][_bname]})
        _pos = _v.get("batteries")
        if _pos is not None:
            if _pos not in _c["positions"]:
                fail(CONFIG_FILE, f"powertrain.variants.{_key}.batteries", _pos,
                     f"a position under powertrain.positions (one of: "
                     f"{', '.join(_c['positions'])})")
            for _i, _pt in enumerate(_c["positions"][_pos]):
                _bodies["add"].append({"name": f"battery_{_i + 1}",
                                       "mass": float(_c["battery_mass"]), **_pt})
        _spin = _c.get("hub_motor_spin_inertia") if "hub_motor" in _v.get("add", []) else None
        _spec = {"kind": "bodies", **_bodies, "rear_wheel_spin_inertia": _spin}
        _rows.append({
            "id": add_variant(f"{_base}-{_key}", "powertrain", _base,
                              f"{vname(_base)}: {_v['label']}", _spec,
                              f"powertrain.variants.{_key}"),
            "key": _key, "label": _v["label"],
            "added_mass_kg": round(sum(b["mass"] for b in _bodies["add"])
                                   - sum(b["mass"] for b in _bodies["remove"]), 6),
        })
    STUDIES["powertrain"] = {
        "base": base_variant(_base, "powertrain", "powertrain.base"), "rows": _rows,
    }

# SPEC 3.4: the rider's upper body about the hip.
if (_c := study("posture")) is not None:
    _base = vehicle_ref("posture.base", _c["base"])
    if not has_rider(_base):
        fail(CONFIG_FILE, "posture.base", _base, "a vehicle whose file has a rider block (m_b)")
    _rows = []
    for _key, _v in _c["variants"].items():
        _spec = {"kind": "posture", "pitch_deg": float(_v["pitch_deg"]),
                 "lean_deg": float(_v["lean_deg"]), "hip_x": float(_c["hip_x"]),
                 "hip_z": float(_c["hip_z"]), "moving_fraction": float(_c["moving_fraction"])}
        _rows.append({
            "id": add_variant(f"{_base}-{_key}", "posture", _base,
                              f"{vname(_base)}: {_v['label']}", _spec,
                              f"posture.variants.{_key}"),
            "key": _key, "label": _v["label"], "pitch_deg": _spec["pitch_deg"],
            "lean_deg": _spec["lean_deg"],
        })
    STUDIES["posture"] = {
        "base": base_variant(_base, "posture", "posture.base"), "rows": _rows,
        "speed_check": _c.get("speed_check", {"roll_deg": 15, "radius_m": 30}),
    }

# SPEC 3.5: banked road, one bank and a sweep.
if (_c := study("camber")) is not None:
    _base = vehicle_ref("camber.base", _c["base"])
    _banks = [float(_c["bank_deg"])]
    if "sweep_deg" in _c:
        _banks += parse_grid(_c["sweep_deg"], "camber.sweep_deg", low=-45, low_open=True,
                             high=45, high_open=True, what="every bank angle (deg)")
    # On a banked road roll is measured from the road normal, so slow turns need roll < 0.
    _grid = GRID
    if "roll_deg" in _c:
        _grid = {**GRID, "roll_deg": parse_grid(
            _c["roll_deg"], "camber.roll_deg", low=-90, low_open=True, high=90, high_open=True,
            what="every roll angle (deg)")}
    _rows = []
    for _b in sorted(set(_banks) | {0.0}):
        _rows.append({
            "id": add_variant(f"{_base}-bank{num(_b)}", "camber", _base,
                              f"{vname(_base)}, road bank {num(_b)} deg", {"kind": "base"},
                              "camber", bank=_b, grid=_grid if _b != 0.0 else None),
            "bank_deg": _b,
        })
    STUDIES["camber"] = {
        "base": base_variant(_base, "camber", "camber.base"),
        "bank": next(r["id"] for r in _rows if r["bank_deg"] == float(_c["bank_deg"])),
        "rows": _rows,
    }

# SPEC 5: the other model options.
if (_c := study("options")) is not None:
    _rows = []
    for _i, _vid in enumerate(_c["vehicles"]):
        vehicle_ref(f"options.vehicles[{_i}]", _vid)
        _base = base_variant(_vid, "options", f"options.vehicles[{_i}]")
        for _run in _c["runs"]:
            _rows.append({
                "id": add_variant(f"{_vid}-{_run['geometry']}-{_run['equations']}", "options",
                                  _vid, f"{vname(_vid)}, geometry {_run['geometry']}, "
                                  f"equations {_run['equations']}", {"kind": "base"},
                                  "options.runs", geometry=_run["geometry"],
                                  equations=_run["equations"]),
                "base": _base, "vehicle": _vid, **_run,
            })
    STUDIES["options"] = {"rows": _rows}


# --------------------------------------------------------------------------- solver checks
def _check_with_solver():
    """Load every vehicle and build every variant now, so unphysical input stops the run."""
    try:
        from solver import InputError, load_vehicle
        from solver.variants import build_variant
    except ImportError as exc:
        raise PipelineInputError(f"solver package not importable from {ROOT}: {exc}")
    loaded = {}
    for vid, path in VEHICLE_FILES.items():
        try:
            loaded[vid] = load_vehicle(path)
        except InputError as exc:
            raise PipelineInputError(str(exc))
    for vid, rec in VARIANTS.items():
        try:
            built = build_variant(loaded[rec["vehicle"]], rec["spec"])
            rec["notes"] = [str(n) for n in getattr(built, "notes", ())]
        except InputError as exc:
            raise PipelineInputError(
                f"{exc} (variant '{vid}' from {CONFIG_FILE} key '{rec['config_key']}')"
            )


_check_with_solver()

# What one solve job needs: nothing else, so a label change reruns no solve.
SOLVE = {
    vid: {k: rec[k]
          for k in ("vehicle_file", "spec", "bank_deg", "geometry", "equations", "grid")}
    for vid, rec in VARIANTS.items()
}
MANIFEST = [
    {k: rec[k] for k in ("id", "study", "studies", "vehicle", "label", "spec", "bank_deg",
                         "geometry", "equations", "notes")}
    for rec in VARIANTS.values()
]
SOLVER_SOURCES = sorted(
    str(p.relative_to(ROOT))
    for pattern in ("solver/**/*.py", "solver/**/*.yaml")
    for p in ROOT.glob(pattern)
    if "__pycache__" not in p.parts
)
MAPLIB = "workflow/scripts/maplib.py"  # used by the solve job
LIB = [MAPLIB, "workflow/scripts/studylib.py"]  # used by the table jobs
ENV = "../envs/cornering.yaml"  # relative to workflow/rules/


def variant_outputs(ids, kinds=("map", "lines", "regions")):
    pattern = {
        "map": "results/maps/{}.csv",
        "lines": "results/lines/{}.json",
        "regions": "results/tables/regions_{}.csv",
    }
    return [pattern[k].format(v) for v in ids for k in kinds]


def study_ids(name):
    if name not in STUDIES:
        return []
    s = STUDIES[name]
    ids = [r["id"] for r in s["rows"]]
    for extra in ("base", "bank"):
        if extra in s:
            ids.append(s[extra])
    ids += [r["base"] for r in s["rows"] if "base" in r]
    return sorted(set(ids))


STUDY_TABLES = {
    name: f"results/tables/{name}.csv"
    for name in ("comparison", "perturbation", "powertrain", "posture", "camber", "options")
    if name in STUDIES
}


def study_inputs(name, kind):
    return variant_outputs(study_ids(name), [kind])


def validation_region_variants():
    out = {}
    for vid, rec in VARIANTS.items():
        if rec["spec"] == {"kind": "base"} and rec["bank_deg"] == 0.0 and (
            (rec["geometry"], rec["equations"]) == (GEOMETRY, EQUATIONS)
        ):
            out.setdefault(f"base:{rec['vehicle']}", vid)
    if "camber" in STUDIES:
        out["camber:bank"] = STUDIES["camber"]["bank"]
    return out


# --------------------------------------------------------------------------- diagnostics
def _reproduction_scope():
    """Flat-road variants of the vehicles the thesis publishes phi10 for (config)."""
    block = config.get("reproduction") or {}
    vehicles = set(block.get("vehicles", []))
    if block.get("enabled", True) and block and block["calibration_vehicle"] not in vehicles:
        fail(CONFIG_FILE, "reproduction.calibration_vehicle", block["calibration_vehicle"],
             f"one of reproduction.vehicles ({', '.join(sorted(vehicles)) or 'none'})")
    keep = {}
    for vid, rec in sorted(VARIANTS.items()):
        if (rec["vehicle"] in vehicles and rec["bank_deg"] == 0
                and (rec["geometry"], rec["equations"]) == (GEOMETRY, EQUATIONS)):
            keep[vid] = {k: rec[k] for k in ("id", "vehicle", "spec", "vehicle_file")}
    return keep


REPRODUCTION = _reproduction_scope()
# Only with the calibration machine among this run's vehicles (the jobs see the main config
# extended by a test config, so a listed vehicle may be absent: it is then left out).
REPRODUCTION_ACTIVE = bool(config.get("reproduction", {}).get("enabled", True)) and any(
    rec["vehicle"] == config.get("reproduction", {}).get("calibration_vehicle")
    for rec in REPRODUCTION.values()
)


# The exact limits of the validation chapter: the cases and the vehicle whose tyres are thinned.
LIMITS = {
    "whipple_roll_deg": 0.2,
    "whipple_speeds_mps": [2.0, 3.0, 4.5, 6.0, 8.0, 10.0],
    "thin_radius_m": 50.0,
    "thin_roll_deg": [5.0, 10.0, 15.0, 20.0, 25.0],
}
LIMITS_VEHICLE = VEHICLE_FILES.get("grand_king", sorted(VEHICLE_FILES.values())[0])
