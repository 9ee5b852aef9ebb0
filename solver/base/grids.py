"""Grids written "start:stop:step" (both ends included), shared by the CLI and the workflow."""

from __future__ import annotations

from decimal import Decimal


def grid_values(start, stop, step) -> list[float]:
    """The points of a checked grid (step > 0, stop >= start), in exact decimal steps.

    Decimal arithmetic makes 0:1:0.1 end at 1.0 and gives the CLI and the workflow the same
    floats, so a map written by either has the same rows.
    """
    first, last, delta = (Decimal(str(v).strip()) for v in (start, stop, step))
    count = int((last - first) / delta) + 1
    return [float(first + i * delta) for i in range(count)]


def grid_count(start, stop, step) -> int:
    """How many points grid_values would return (checked before building a huge grid)."""
    first, last, delta = (Decimal(str(v).strip()) for v in (start, stop, step))
    return int((last - first) / delta) + 1
