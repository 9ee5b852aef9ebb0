"""The fast solver gives the states of the solver before the speed work (commit 3d2f3f0).

tests/reference/solver_states.csv was written by tests/reference/make_solver_reference.py from
that commit (its docstring says how). Flags, reasons and region labels must match exactly;
converged values within what solving to the residual tolerance leaves free; phi10 to its
resolution.
"""

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from solver import Vehicle, phi10, solve

HERE = Path(__file__).with_name("reference")
with open(HERE / "solver_vehicles.json", encoding="utf-8") as _handle:
    PARAMS = json.load(_handle)
with open(HERE / "solver_states.csv", encoding="utf-8") as _handle:
    ROWS = list(csv.DictReader(_handle))

import importlib.util  # noqa: E402

_spec = importlib.util.spec_from_file_location("make_solver_reference",
                                               HERE / "make_solver_reference.py")
reference = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(reference)

FLAGS = ("converged", "valid", "invalid_reason", "region")
INPUTS = ("roll_deg", "radius_m", "steer_deg")     # reported exactly as given
# a residual of 1e-9 leaves the unknowns free to about 1e-9 over the Jacobian's scale; the
# outputs are compared relative to the largest value of the same field in the case
RELATIVE = 2e-6


def _vehicle(vid):
    return Vehicle(params=PARAMS[vid], source=f"reference:{vid}")


def _cases():
    keys = sorted({(r["vehicle"], r["options"]) for r in ROWS})
    return [pytest.param(v, o, id=f"{v}-{o}") for v, o in keys]


@pytest.mark.golden
@pytest.mark.parametrize(("vid", "label"), _cases())
def test_fast_solver_reproduces_the_reference_states(vid, label):
    vehicle = _vehicle(vid)
    options = reference.OPTIONS[label]
    rows = [r for r in ROWS if r["vehicle"] == vid and r["options"] == label]
    f10_row = next(r for r in rows if r["case"] == "phi10")
    f10 = phi10(vehicle, **options)
    # the search resolution is 1e-3 deg; the batched search lands on the same grid point
    assert f10 == pytest.approx(float(f10_row["phi10_deg"]), abs=1e-9)
    for case, inputs in reference.CASES.items():
        expected = [r for r in rows if r["case"] == case]
        states = solve(vehicle, **inputs, **options)
        fields = states.fields
        assert fields["valid"].size == len(expected)
        for key in FLAGS:
            got = [str(x) for x in fields[key]]
            assert got == [r[key] for r in expected], (case, key)
        converged = np.array([r["converged"] == "True" for r in expected])
        assert np.all(fields["residual"][converged] <= 1e-9)
        for key in reference.FIELDS:
            if key in FLAGS or key == "residual":
                continue
            want = np.array([float(r[key]) for r in expected])[converged]
            have = np.asarray(fields[key], dtype=float)[converged]
            if key in INPUTS and key in inputs:
                np.testing.assert_array_equal(have, want, err_msg=f"{case} {key}")
                continue
            scale = max(np.max(np.abs(want), initial=0.0), 1e-3)
            np.testing.assert_allclose(have, want, rtol=0, atol=RELATIVE * scale,
                                       err_msg=f"{case} {key}")
