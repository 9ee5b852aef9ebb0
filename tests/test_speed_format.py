"""The vectorised CSV cells (solver.io.format_columns, issue 10) are the bytes of the cell rule,
"%.<digits>g" % (v + 0.0) per float, for every kind of double: near rounding ties, powers of
ten, subnormals, specials, and a real map's table."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solver import load_vehicle, solve
from solver.io import FAST_DIGITS, _format_columns_by_cell, format_cell, format_columns
from solver.states import SCALAR_FIELDS

DIGITS = [1, 3, 6, 10, FAST_DIGITS]


def by_cell(values, digits):
    return "".join(format_cell(float(v), digits) + "\n" for v in values)


def _ties(rng, n, digits):
    """Doubles next to a tie of the last printed digit, and the ties themselves."""
    m = rng.integers(10 ** (digits - 1), 10**digits, n).astype(float)
    exponent = rng.integers(-30, 30, n).astype(float)
    tie = (m + 0.5) * 10.0**exponent
    return np.concatenate([tie, np.nextafter(tie, np.inf), np.nextafter(tie, -np.inf)])


@pytest.mark.parametrize("digits", DIGITS)
def test_hard_doubles_give_the_cell_rule_bytes(digits):
    rng = np.random.default_rng(digits)
    powers = 10.0 ** np.arange(-320, 309)
    specials = np.array([0.0, -0.0, np.nan, -np.nan, np.inf, -np.inf, 5e-324, -5e-324,
                         2.2250738585072014e-308, 1.7976931348623157e308, 0.5, 1.5, 2.5,
                         9.5, 0.0001, 0.00009999999999999, 99999.99999, 1e16, 123456789012.0])
    columns = [
        powers, np.nextafter(powers, 0), np.nextafter(powers, np.inf), -powers, specials,
        _ties(rng, 3000, digits),
        rng.standard_normal(20000) * 10.0 ** rng.integers(-40, 40, 20000),
        rng.integers(-10**6, 10**6, 20000) * 10.0 ** rng.integers(-12, 12, 20000),
        (rng.integers(0, 2**63, 5000, dtype=np.int64).view(np.float64)),   # any bit pattern
        np.zeros(7), -np.zeros(7),
    ]
    for values in columns:
        assert format_columns([values], digits) == by_cell(values, digits)


@settings(max_examples=300, deadline=None)
@given(values=st.lists(st.floats(width=64), min_size=1, max_size=40),
       digits=st.sampled_from(DIGITS))
def test_any_doubles_give_the_cell_rule_bytes(values, digits):
    values = np.array(values)
    assert format_columns([values], digits) == by_cell(values, digits)


def test_mixed_columns_give_the_cell_rule_bytes():
    columns = [np.array([1.5, -0.0, np.nan]), np.array([True, False, True]),
               np.array([3, -12, 10**12]), np.array(["I", "a,b", 'q"'], dtype=object),
               np.array([None, 1, True], dtype=object), np.array([1.0, 2.0, 3.0], np.float32),
               np.array(["", "", ""], dtype=object)]
    assert format_columns(columns) == _format_columns_by_cell(columns, 10)


def test_a_nul_in_a_text_cell_takes_the_cell_rule():
    columns = [np.array([1.0, 2.0]), np.array(["a\x00b", "c"], dtype=object)]
    assert format_columns(columns) == "1,a\x00b\n2,c\n"


@pytest.mark.parametrize("geometry", ["thesis", "exact"])
def test_a_solved_map_gives_the_cell_rule_bytes(geometry):
    roll, radius = np.meshgrid(np.arange(0.0, 30.01, 0.75), np.arange(2.5, 300.1, 7.5),
                               indexing="ij")
    table = solve(load_vehicle("grand_king"), roll_deg=roll, radius_m=radius,
                  geometry=geometry).table()
    columns = [table[k] for k in SCALAR_FIELDS]
    assert format_columns(columns) == _format_columns_by_cell(columns, 10)
