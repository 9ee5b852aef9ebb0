"""The one figure style of the report: the root matplotlibrc, the Agg backend, the Okabe-Ito
colours, text made safe for matplotlib. Every drawing module imports this first, so the style
is set before any figure is made; figures are written by solver.io.write_png."""

from __future__ import annotations

import os

import matplotlib

from .. import ROOT

matplotlib.use("Agg")
matplotlib.rc_file(ROOT / "matplotlibrc")
os.environ.setdefault("SOURCE_DATE_EPOCH", "0")

OKABE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"]


def tex_safe(text: str) -> str:
    """Plain text for matplotlib (a `$` in a vehicle name must not start mathtext)."""
    return str(text).replace("$", r"\$")
