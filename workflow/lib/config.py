"""Checking the study config: its schema (with one-line errors), its grids, its file name."""

from __future__ import annotations

import difflib
import functools
import json
import re
from decimal import Decimal, InvalidOperation
from pathlib import Path

import jsonschema
import yaml

from solver.base.errors import InputError
from solver.base.grids import grid_count, grid_values

CONFIG_SCHEMA = Path(__file__).resolve().parents[1] / "schemas/config.schema.yaml"
MAX_GRID_POINTS = 100_000


def fail(file, key, value, expected):
    raise InputError(f"{file}: key '{key}' = {json.dumps(value)}: expected {expected}")


def dotted(path) -> str:
    """['a', 'b', 0] -> 'a.b[0]'."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _expected(error) -> str:
    if isinstance(error.schema, dict) and error.schema.get("description"):
        return error.schema["description"]
    if error.validator == "enum":
        return "one of " + ", ".join(map(str, error.validator_value))
    if error.validator == "type":
        return f"a value of type {error.validator_value}"
    bounds = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
    if error.validator in bounds:
        return f"a number {bounds[error.validator]} {error.validator_value}"
    return error.message


@functools.lru_cache(maxsize=4)
def _schema(path):
    with open(path, encoding="utf-8") as handle:
        return yaml.load(handle, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def check_config(config: dict, file, schema_path=CONFIG_SCHEMA) -> None:
    """Validate `config` in place, filling the schema's defaults; one line on the first error."""
    schema = _schema(str(schema_path))
    error = jsonschema.exceptions.best_match(
        jsonschema.Draft202012Validator(schema).iter_errors(config))
    if error is not None:
        path = list(error.absolute_path)
        if error.validator == "required":
            missing = re.findall(r"'([^']+)' is a required property", error.message)
            raise InputError(f"{file}: key '{dotted(path + missing[:1])}' is missing: expected "
                             "it to be set")
        if error.validator in ("additionalProperties", "propertyNames"):
            extra = re.findall(r"'([^']+)'", error.message)
            known = sorted((error.schema.get("properties") or {})
                           if isinstance(error.schema, dict) else [])
            hint = f"one of: {', '.join(known)}" if known else "a documented key"
            close = difflib.get_close_matches(extra[0], known, n=1) if extra and known else []
            if close:
                hint = f"'{close[0]}' or another of: {', '.join(known)}"
            raise InputError(f"{file}: key '{dotted(path + extra[:1])}' is not known: expected "
                             f"{hint} (see {Path(schema_path).name})")
        fail(file, dotted(path) or "(top level)", error.instance, _expected(error))
    from snakemake.utils import validate  # fills the defaults (and checks once more)

    validate(config, str(schema_path), set_default=True)


def parse_grid(text, file, key, low=None, low_open=False, high=None, high_open=False, what=""):
    """'start:stop:step' (both ends included) -> list of floats, checked."""
    try:
        start, stop, step = (Decimal(part.strip()) for part in str(text).split(":"))
    except (ValueError, InvalidOperation):
        fail(file, key, text, 'a grid "start:stop:step" of three numbers')
    if step <= 0:
        fail(file, key, text, 'a grid "start:stop:step" with step > 0')
    if stop < start:
        fail(file, key, text, 'a non-empty grid "start:stop:step" with stop >= start')
    for end in (start, stop):
        if low is not None and (end < low or (low_open and end == low)):
            fail(file, key, text, f"{what} {'>' if low_open else '>='} {low}")
        if high is not None and (end > high or (high_open and end == high)):
            fail(file, key, text, f"{what} {'<' if high_open else '<='} {high}")
    if grid_count(start, stop, step) > MAX_GRID_POINTS:
        fail(file, key, text, f"a grid of at most {MAX_GRID_POINTS} points")
    return grid_values(start, stop, step)


def roll_grid(text, file, key):
    return parse_grid(text, file, key, low=-90, low_open=True, high=90, high_open=True,
                      what="every roll angle (deg)")


def config_file_of(workflow) -> str:
    """The file a bad key came from: the last --configfile, else the Snakefile's default."""
    files = list(workflow.overwrite_configfiles or []) or list(workflow.configfiles)
    name = str(files[-1]) if files else "config/config.yaml"
    path = Path(name)
    if path.is_absolute() and path.is_relative_to(Path.cwd()):
        name = str(path.relative_to(Path.cwd()))
    return name


# A job that a cluster executor (Slurm) spawns gets --configfiles but not
# --replace-workflow-config (Snakemake 9.27), so it would see config/config.yaml extended by the
# run's config instead of replaced: another config than the main process. The main process
# passes its choice on through the environment (sbatch --export=ALL), the job applies it.
# (Optional, so not an `envvars:` directive, which would require it.)
REPLACE_CONFIG_ENV = "CORNERING_REPLACE_WORKFLOW_CONFIG"


def follow_the_main_process_config(workflow, config) -> None:
    """Make a spawned job's `config` the one its main process uses (see above)."""
    import copy
    import os

    if workflow.config_settings.replace_workflow_config:
        os.environ[REPLACE_CONFIG_ENV] = "1"
    elif os.environ.get(REPLACE_CONFIG_ENV) == "1" and workflow.overwrite_configfiles:
        config.clear()
        config.update(copy.deepcopy(workflow.config_settings.overwrite_config))
