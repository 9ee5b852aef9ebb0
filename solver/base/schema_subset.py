"""Is a document valid under a JSON Schema? Answered without jsonschema when it can be.

Importing jsonschema costs about 45-70 ms of every `python -m solver` start-up (a third of a
small map's run), while the vehicle schema uses only a few keywords. `accepts(instance,
schema)` decides validity for the Draft 2020-12 keywords below, with jsonschema's own rules
(its `_keywords` and type checker); it returns True only when jsonschema would report no error
at all. It returns False when the document is invalid, and also as soon as it meets anything
outside this subset (another keyword, a remote $ref, a value of an unusual Python type):
the caller then asks jsonschema, which gives the error messages. So the set of accepted
documents and every message stay jsonschema's; tests/test_speed_schema.py compares the two on
fuzzed vehicles.
"""

from __future__ import annotations

# keywords jsonschema treats as annotations (no assertion) in Draft 2020-12
ANNOTATIONS = frozenset({"$schema", "$id", "$comment", "$defs", "title", "description",
                         "default", "examples", "deprecated", "readOnly", "writeOnly"})
ASSERTIONS = frozenset({"type", "enum", "minimum", "maximum", "exclusiveMinimum",
                        "exclusiveMaximum", "minLength", "$ref", "properties",
                        "additionalProperties", "required"})


class _Undecided(Exception):
    """Something outside the subset: let jsonschema decide."""


def accepts(instance, schema) -> bool:
    """True when jsonschema's Draft202012Validator(schema) finds no error in `instance`;
    False when it would find one, or when this subset cannot tell."""
    try:
        return _valid(instance, schema, schema)
    except _Undecided:
        return False


def _is_number(value):
    if isinstance(value, bool):
        return False
    if isinstance(value, (int, float)):
        return True
    if type(value).__module__ == "builtins" and not isinstance(value, complex):
        return False           # str, list, dict, None, ...: not a number for jsonschema either
    raise _Undecided           # Decimal, Fraction, numpy scalars, dates: not worth the risk


_TYPES = {
    "number": _is_number,
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "null": lambda v: v is None,
}


def _valid(instance, schema, root):
    if schema is True:
        return True
    if schema is False:
        return False
    if not isinstance(schema, dict):
        raise _Undecided
    for keyword in schema:
        if keyword not in ASSERTIONS and keyword not in ANNOTATIONS and not (
                isinstance(keyword, str) and keyword.startswith("x-")):
            raise _Undecided   # jsonschema ignores unknown keywords, but this says nothing
    if "$ref" in schema and not _valid(instance, _resolve(schema["$ref"], root), root):
        return False
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if any(t not in _TYPES for t in types):
            raise _Undecided
        if not any(_TYPES[t](instance) for t in types):
            return False
    if "enum" in schema:
        # jsonschema's `equal` tells True from 1; for a text instance among text members it is
        # plain string equality
        if not isinstance(instance, str) or not all(isinstance(e, str) for e in schema["enum"]):
            raise _Undecided
        if instance not in schema["enum"]:
            return False
    if _is_number(instance):
        bounds = (("minimum", lambda v, b: v < b), ("exclusiveMinimum", lambda v, b: v <= b),
                  ("maximum", lambda v, b: v > b), ("exclusiveMaximum", lambda v, b: v >= b))
        for keyword, breaks in bounds:
            if keyword in schema:
                if not _is_number(schema[keyword]):
                    raise _Undecided
                if breaks(instance, schema[keyword]):
                    return False
    if "minLength" in schema and isinstance(instance, str):
        if len(instance) < schema["minLength"]:
            return False
    if isinstance(instance, dict):
        return _valid_object(instance, schema, root)
    return True


def _valid_object(instance, schema, root):
    properties = schema.get("properties", {})
    if not isinstance(properties, dict):
        raise _Undecided
    for key in schema.get("required", ()):
        if key not in instance:
            return False
    extra = schema.get("additionalProperties", True)
    if extra is not True and extra is not False:
        raise _Undecided
    for key, value in instance.items():
        if key in properties:
            if not _valid(value, properties[key], root):
                return False
        elif extra is False:
            return False
    return True


def _resolve(ref, root):
    """A local reference #/$defs/<name>; anything else is left to jsonschema."""
    prefix = "#/$defs/"
    if not isinstance(ref, str) or not ref.startswith(prefix):
        raise _Undecided
    name = ref[len(prefix):]
    defs = root.get("$defs", {})
    if "/" in name or "~" in name or "%" in name or name not in defs:
        raise _Undecided
    return defs[name]
