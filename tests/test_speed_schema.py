"""solver.base.schema_subset decides vehicle validity as jsonschema does (issue 10: the CLI no
longer imports jsonschema for a valid vehicle, so the two must never disagree on what is
accepted)."""

import datetime
import math
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver.base.schema_subset import accepts
from solver.vehicle.keys import vehicle_schema

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = vehicle_schema()
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
VEHICLES = {p.stem: yaml.safe_load(p.read_text(encoding="utf-8"))
            for p in sorted((ROOT / "config" / "vehicles").glob("*.yaml"))}


def _bounds():
    """Every bound the schema states, and the floats just either side of it."""
    values = set()
    for prop in [*SCHEMA["properties"].values(), *SCHEMA["$defs"].values()]:
        for key in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
            if key in prop:
                b = float(prop[key])
                values |= {prop[key], b, math.nextafter(b, -math.inf), math.nextafter(b, math.inf)}
    return sorted(values)


VALUES = st.one_of(
    st.sampled_from(_bounds()),
    st.floats(allow_nan=False, allow_infinity=False),
    st.integers(-10**30, 10**30),
    st.booleans(), st.none(), st.text(max_size=3), st.sampled_from(["stated", "assumed"]),
    st.lists(st.integers(), max_size=2), st.dictionaries(st.text(max_size=2), st.integers(),
                                                         max_size=1),
    st.just(datetime.date(2023, 1, 1)), st.just(b"bytes"),
)


@st.composite
def mappings(draw):
    data = dict(VEHICLES[draw(st.sampled_from(sorted(VEHICLES)))])
    keys = sorted(SCHEMA["properties"])
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["set", "set", "set", "delete", "unknown"]))
        if kind == "set":
            data[draw(st.sampled_from(keys))] = draw(VALUES)
        elif kind == "delete" and data:
            del data[draw(st.sampled_from(sorted(data)))]
        else:
            data[draw(st.sampled_from(["m_F", "x", "mass", "Name"]))] = draw(VALUES)
    return data


def _jsonschema_accepts(data):
    return not any(True for _ in VALIDATOR.iter_errors(data))


@pytest.mark.parametrize("vid", sorted(VEHICLES))
def test_every_shipped_vehicle_is_decided_without_jsonschema(vid):
    assert _jsonschema_accepts(VEHICLES[vid])
    assert accepts(VEHICLES[vid], SCHEMA)


@pytest.mark.slow
@settings(max_examples=1500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mappings())
def test_the_subset_accepts_exactly_what_jsonschema_accepts(data):
    expected = _jsonschema_accepts(data)
    decided = accepts(data, SCHEMA)
    assert not decided or expected        # never accepts what jsonschema refuses
    # and it refuses only what jsonschema refuses, except for the values it leaves to
    # jsonschema (a date, bytes): those go to jsonschema, which then has the last word
    if not any(isinstance(v, (datetime.date, bytes)) for v in data.values()):
        assert decided == expected


@pytest.mark.parametrize("schema, instance", [
    ({"type": "integer"}, 3),                          # a keyword outside the subset
    ({"$ref": "other.yaml#/x"}, 3),                    # a remote reference
    ({"enum": [1, True]}, 1),                          # jsonschema tells 1 from True
    ({"properties": {"a": {"type": "number"}}, "additionalProperties": {"type": "number"}},
     {"b": 1}),
    ({"type": "number", "minimum": 0}, complex(1, 0)),
])
def test_what_the_subset_cannot_tell_goes_to_jsonschema(schema, instance):
    assert accepts(instance, schema) is False


def test_the_cli_start_up_does_not_import_jsonschema():
    code = ("import sys; from solver.cli import main; main(['state', 'grand_king', '--roll', "
            "'15', '--radius', '30']); print('jsonschema' in sys.modules, file=sys.stderr)")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    assert done.stderr.strip() == "False"


def test_an_invalid_vehicle_still_gets_the_jsonschema_message(tmp_path):
    from solver import InputError
    from solver.vehicle import vehicle_from_mapping
    data = {**VEHICLES["grand_king"], "m_f": -1.0}
    with pytest.raises(InputError, match=r"key 'm_f': value -1.0 is not allowed; expected "
                                         r"front assembly mass \(kg\), > 0"):
        vehicle_from_mapping(data, source="x.yaml")
