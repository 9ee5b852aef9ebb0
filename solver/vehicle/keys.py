"""What the vehicle schema says about each key, read from the schema itself (its one source).

`solver/vehicle/vehicle.schema.yaml` states every key's meaning (description), bounds, unit
(through its kind, `x-kind`, and the schema's `x-units`), default, plausible and usual range
(`x-plausible`, `x-usual`) and group (`x-group`: vehicle, rider, tyre, air). The loader, the
vectorised rules and the batch read them from here; the file is read once per process, on first
use (nothing is read at import).
"""

from __future__ import annotations

import difflib
from functools import cache, lru_cache
from pathlib import Path

import yaml

SCHEMA_PATH = Path(__file__).with_name("vehicle.schema.yaml")
BOUND_KEYWORDS = ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum")


@lru_cache(maxsize=1)
def vehicle_schema() -> dict:
    """The vehicle schema, read once per process (callers only read it). libyaml's loader
    when PyYAML has it: the pure-Python one took 20 ms of every start-up, twice."""
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    with open(SCHEMA_PATH, encoding="utf-8") as handle:
        return yaml.load(handle, Loader=loader)   # noqa: S506 (a safe loader)


def properties() -> dict:
    """key -> its schema entry, as written (a `$ref` not resolved)."""
    return vehicle_schema()["properties"]


@cache
def resolved(key) -> dict:
    """A key's schema entry with its `$ref` ($defs) merged in: bounds and type included."""
    schema = vehicle_schema()
    prop = schema["properties"][key]
    ref = prop.get("$ref", "")
    if ref.startswith("#/$defs/"):
        prop = {**schema["$defs"][ref.split("/")[-1]], **prop}
    return prop


@lru_cache(maxsize=1)
def schema_bounds() -> dict:
    """key -> {bound keyword: value} for every number key (an empty dict: any finite number)."""
    return {key: {k: v for k, v in resolved(key).items() if k in BOUND_KEYWORDS}
            for key in properties() if resolved(key).get("type") == "number"}


def usual_range(key):
    """(low, high) of a key's usual range (x-usual), or None for a key without one."""
    usual = properties().get(key, {}).get("x-usual")
    return (float(usual[0]), float(usual[1])) if usual else None


def description(key) -> str:
    """What the key means, as the schema states it (for messages)."""
    return properties().get(key, {}).get("description", "a value allowed by the vehicle schema")


def units() -> dict:
    """kind (x-kind) -> unit text, '' for a dimensionless kind."""
    return dict(vehicle_schema()["x-units"])


def unit_of(key) -> str:
    """The unit of a key ('' when dimensionless or not a number)."""
    kind = properties().get(key, {}).get("x-kind")
    return vehicle_schema()["x-units"].get(kind, "") if kind else ""


@cache
def _group(group) -> tuple:
    return tuple(k for k, p in properties().items() if p.get("x-group") == group)


def group_keys(group) -> tuple:
    """The keys of one group (vehicle, rider, tyre, air), in schema order."""
    return _group(group)


def defaults(group) -> dict:
    """The schema defaults of one group's keys, in schema order (a fresh dict)."""
    props = properties()
    return {k: props[k]["default"] for k in _group(group) if "default" in props[k]}


@lru_cache(maxsize=1)
def crown_alternatives() -> dict:
    """wheel -> (torus centre-line key, crown-radius key, wheel-radius key): exactly one of the
    first two is written; the loader turns a crown radius t into rho = r - t."""
    return {w: (f"rho_{w}", f"t_{w}", f"r_{w}") for w in ("f", "r")}


def _normal(text):
    return text.lower().replace("_", "")


def _transpositions(a, b):
    """Optimal-string-alignment distance (edits, adjacent swaps counted once)."""
    previous2, previous = None, list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        row = [i] + [0] * len(b)
        for j, cb in enumerate(b, 1):
            row[j] = min(previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (ca != cb))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                row[j] = min(row[j], previous2[j - 2] + 1)
        previous2, previous = previous, row
    return previous[-1]


def nearest_key(key, known=None):
    """The known key a misspelt one most likely means, or None: the same letters in another
    case or without an underscore first, then one edit or swap of two adjacent letters, then
    difflib's closest match."""
    known = list(properties()) if known is None else list(known)
    text = str(key)
    for candidates in ([k for k in known if k.lower() == text.lower()],
                       [k for k in known if _normal(k) == _normal(text)]):
        if candidates:
            return candidates[0]
    near = [(d, -difflib.SequenceMatcher(None, text, k).ratio(), i, k)
            for i, k in enumerate(known)
            if (d := _transpositions(_normal(text), _normal(k))) <= 1 and len(_normal(k)) > 1]
    if near:
        return min(near)[-1]
    close = difflib.get_close_matches(text, known, n=1, cutoff=0.6)
    return close[0] if close else None
