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


def fit_text(text: str, width_in: float, size: float, renderer=None) -> str:
    """`text` in lines no wider than `width_in` at `size` points (measured as drawn): broken
    after a comma or semicolon where it can be, else between words; each given line apart
    (`renderer`: the figure's, default an Agg renderer at 100 dpi)."""
    from matplotlib.font_manager import FontProperties

    if renderer is None:
        from matplotlib.backends.backend_agg import RendererAgg

        renderer = RendererAgg(10, 10, 100)
    prop = FontProperties(size=size)
    limit = width_in * renderer.dpi

    def wide(s):
        return renderer.get_text_width_height_descent(s, prop, ismath=False)[0] > limit

    out = []
    for given in text.split("\n"):
        parts = [q for q in _split_keep(given) if q]
        line = ""
        for part in parts:
            trial = (line + " " + part).strip() if line else part
            if not wide(trial):
                line = trial
                continue
            if line:
                out.append(line)
            line = ""
            for word in part.split(" "):     # a part too long alone: by words
                trial = f"{line} {word}".strip()
                if line and wide(trial):
                    out.append(line)
                    line = word
                else:
                    line = trial
        out.append(line)
    return "\n".join(out)


def _split_keep(text: str) -> list[str]:
    """`text` cut after each ', ' and '; ' (kept with the part before)."""
    import re

    return [q.strip() for q in re.split(r"(?<=[,;]) ", text)]
