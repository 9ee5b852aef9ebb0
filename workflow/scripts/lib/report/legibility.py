"""Is a figure legible when the report is printed on A4 (issue 24)? The one checker of the
report's figures, used when a figure is saved (`save`) and by tests/test_figure_legibility.py.

A figure is an image in the HTML; on paper its size is set by the print CSS
(reports/templates/style.css, @media print), not by matplotlib: an <img> is drawn at its natural
size (pixels at 96 CSS px per inch) but never wider than its box (the A4 column, or a cell of a
.pair / .triple grid, or 78 % of the column for .half) nor taller than the figure's max-height.
`printed_width_in` models exactly that; the browser test in tests/test_report_pdf.py checks the
model against Chromium's print layout of a whole report. A text of s points in a figure W inches
wide printed w inches wide is printed at s * w / W points.

check_figure(fig, printed_width_in) lists what is wrong, one line each:
- a text printed smaller than MIN_PRINTED_PT;
- a text reaching beyond the figure's edge (cut off: "ybrid A ...");
- two texts whose boxes overlap. Every pair of drawn texts is compared: titles, suptitles, axis
  labels, tick labels (only the ticks actually drawn), colour-bar labels, contour labels,
  annotations, legend texts and titles. Two tick labels of one axis can only collide with their
  neighbours, but comparing every pair costs nothing and also catches a tick label under a
  title, a legend over a region label, or a colour bar's labels over the next panel's.
  Not compared: a text with itself, and the lines of one multi-line text (one box). Boxes are
  those of the glyphs (Text.get_window_extent), not of a text's rounded background patch; two
  boxes that overlap by less than OVERLAP_TOLERANCE_PT (glyph boxes include the font's ascent and
  descent, so touching lines of type are not a collision) are not flagged.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
from matplotlib.text import Text

MIN_PRINTED_PT = 6.5          # the smallest printed text the report allows (issue 24)
OVERLAP_TOLERANCE_PT = 0.75   # printed points of overlap tolerated between two glyph boxes
EDGE_TOLERANCE_PT = 0.5       # how far a glyph box may reach past the figure's edge

# The print layout of style.css (@page A4, margins 12 mm left and right; the print root font
# 9.2 pt is the rem of the grid gaps). Change them together with style.css: the browser test
# in tests/test_report_pdf.py fails when this model and Chromium's layout disagree.
A4_WIDTH_MM, SIDE_MARGIN_MM = 210.0, 12.0
COLUMN_IN = (A4_WIDTH_MM - 2 * SIDE_MARGIN_MM) / 25.4
REM_PT = 9.2
CSS_PX_PER_IN = 96.0
_GAP_IN = 0.5 * REM_PT / 72    # .pair and .triple gap in print: 0.5rem
# layout -> (box width in inches, max-height of the img in inches)
LAYOUTS = {
    "full": (COLUMN_IN, 17.5 / 2.54),                  # figure.fig img
    "half": (0.78 * COLUMN_IN, 12.5 / 2.54),           # figure.fig.half img
    "pair": ((COLUMN_IN - _GAP_IN) / 2, 17.5 / 2.54),  # a cell of .pair
    "triple": ((COLUMN_IN - 2 * _GAP_IN) / 3, 17.5 / 2.54),
}


# Where each figure sits in the report, by the id of its <figure> (a prefix ends in "-"):
# the templates' classes and grids (reports/templates/chapters/) as style.css prints them.
# In print a figure in a .pair grid spans the whole grid and a .triple is one figure a row
# (style.css): at half or a third of the column no figure here had room for its text. The
# contour maps print at the column's width (style.css), not at .half's 78 %.
FIGURE_LAYOUTS = {
    "fig-maps-": "full", "fig-vmaps-": "full", "fig-bank-maps": "full",
    "fig-chart-": "full", "fig-vchart-": "full", "fig-bank-chart": "full",
    "fig-dashboard": "full", "fig-tornado": "full", "fig-perturb-diff": "full",
    "fig-perturb-lines": "full",
    "fig-bodies-diff": "full", "fig-posture-diff": "full", "fig-bank-diff": "full",
    "fig-options-diff": "full",
    "fig-bodies-lines": "half", "fig-posture-lines": "half", "fig-options-lines": "half",
    "fig-posture-speed": "full", "fig-bank-sweep": "full",
    "fig-torque-parts": "half", "fig-parity": "full", "fig-agreement": "half",
    "fig-sens-indices": "full", "fig-sens-tornado": "full", "fig-sens-convergence": "half",
    "fig-place-": "full", "fig-aero-maps": "full", "fig-accel-parts": "full",
    "fig-meas-": "full",
    "fig-stability": "full",
}


def layout_of(figure_id: str) -> str:
    """The layout of the report's figure `figure_id` (its longest prefix in FIGURE_LAYOUTS)."""
    keys = [k for k in FIGURE_LAYOUTS if figure_id == k or (k.endswith("-")
                                                              and figure_id.startswith(k))]
    if not keys:
        raise KeyError(f"{figure_id}: no print layout in legibility.FIGURE_LAYOUTS")
    return FIGURE_LAYOUTS[max(keys, key=len)]


def save_dpi() -> float:
    import matplotlib as mpl

    dpi = mpl.rcParams["savefig.dpi"]
    return 100.0 if dpi == "figure" else float(dpi)


def printed_width_in(fig_width_in: float, fig_height_in: float, layout: str = "full",
                     dpi: float | None = None) -> float:
    """The width in inches at which the print CSS draws a figure of this size saved at `dpi`
    (default savefig.dpi) in a box of `layout` (LAYOUTS)."""
    box, max_height = LAYOUTS[layout]
    natural = fig_width_in * (dpi or save_dpi()) / CSS_PX_PER_IN
    width = min(natural, box)
    return min(width, max_height * fig_width_in / fig_height_in)


def fit_width_in(figure_id: str) -> float:
    """The width to draw figure `figure_id` at: the widest whose natural size (savefig.dpi
    pixels at 96 CSS px per inch) fits its box, so it prints at its natural size, text about
    15 % larger than set (110 / 96). A figure drawn wider is shrunk with its text."""
    return LAYOUTS[layout_of(figure_id)][0] * CSS_PX_PER_IN / save_dpi()


def figure_printed_width(fig, layout: str = "full") -> float:
    return printed_width_in(fig.get_figwidth(), fig.get_figheight(), layout)


def _drawn_tick_labels(fig) -> tuple[set[int], set[int]]:
    """(ids of every tick label, ids of the tick labels the last draw showed). An Axis keeps
    Tick objects beyond its view limits; they are not drawn, so their labels do not count."""
    every, drawn = set(), set()
    for ax in fig.get_axes():
        for axis in ax._axis_map.values():
            for tick in [*axis.majorTicks, *axis.minorTicks]:
                every.update((id(tick.label1), id(tick.label2)))
            if not ax.axison or not axis.get_visible():
                continue                        # set_axis_off(): no tick label is drawn
            for tick in axis._update_ticks():   # the ticks within the view interval
                drawn.update(id(t) for t in (tick.label1, tick.label2) if t.get_visible())
    return every, drawn


def _shown(t: Text) -> bool:
    """Not empty and visible itself (its axes and legend are checked by the caller)."""
    return bool(t.get_text().strip()) and t.get_visible() and t.get_alpha() != 0


def drawn_texts(fig) -> list[Text]:
    every, drawn = _drawn_tick_labels(fig)
    # texts of a hidden axes (an empty cell of a grid) or legend are not drawn; an axis label
    # does not know its axes (Text.axes is None), so they are found from the axes down
    hidden = set()
    for owner in [*fig.get_axes(), *fig.legends, *(ax.get_legend() for ax in fig.get_axes())]:
        if owner is not None and not owner.get_visible():
            hidden.update(id(t) for t in owner.findobj(Text))
    out, seen = [], set()
    for t in fig.findobj(Text):
        if id(t) in seen or id(t) in hidden or (id(t) in every and id(t) not in drawn):
            continue
        seen.add(id(t))
        if _shown(t):
            out.append(t)
    return out


def _name(t: Text) -> str:
    text = " ".join(t.get_text().split())
    return repr(text if len(text) <= 40 else text[:37] + "...")


def check_figure(fig, printed_width_in: float) -> list[str]:
    """What makes `fig` illegible when printed `printed_width_in` inches wide (module
    docstring); [] when nothing does."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    # Laid out here, at the figure's current dpi: a draw places some texts in pixels (an axis
    # label beside its tick labels), so a layout made at another dpi (write_png draws at
    # savefig.dpi and the figure returns to its own) would put them in the wrong places. The
    # draw lays out without rasterising (draw_without_rendering). A figure closed by
    # write_png has lost its Agg canvas: a new one measures it.
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    fig.draw_without_rendering()
    renderer = canvas.get_renderer()
    scale = printed_width_in / fig.get_figwidth()        # printed inches per figure inch
    pt_per_px = 72.0 / fig.dpi * scale                    # printed points per canvas pixel
    problems = []
    texts = drawn_texts(fig)
    for t in texts:
        size = t.get_fontsize() * scale
        if size < MIN_PRINTED_PT - 1e-9:
            problems.append(f"text {_name(t)} prints at {size:.1f} pt "
                            f"(< {MIN_PRINTED_PT:g} pt; {t.get_fontsize():g} pt in a "
                            f"{fig.get_figwidth():.2f} in figure printed {printed_width_in:.2f}"
                            f" in wide)")
    boxes = np.array([list(t.get_window_extent(renderer).extents) for t in texts]
                     ).reshape(-1, 4) * pt_per_px       # x0, y0, x1, y1 in printed points
    width, height = fig.bbox.width * pt_per_px, fig.bbox.height * pt_per_px
    edge = EDGE_TOLERANCE_PT
    for t, (x0, y0, x1, y1) in zip(texts, boxes, strict=True):
        if x0 < -edge or y0 < -edge or x1 > width + edge or y1 > height + edge:
            problems.append(f"text {_name(t)} is cut off at the figure's edge")
    if len(texts) > 1:
        # pairwise overlap of every box with every other, in printed points
        dx = np.minimum(boxes[:, None, 2], boxes[None, :, 2]) - np.maximum(boxes[:, None, 0],
                                                                           boxes[None, :, 0])
        dy = np.minimum(boxes[:, None, 3], boxes[None, :, 3]) - np.maximum(boxes[:, None, 1],
                                                                           boxes[None, :, 1])
        hit = (dx > OVERLAP_TOLERANCE_PT) & (dy > OVERLAP_TOLERANCE_PT)
        for i, j in zip(*np.nonzero(np.triu(hit, k=1)), strict=True):
            problems.append(f"texts {_name(texts[i])} and {_name(texts[j])} overlap")
    return problems


class IllegibleFigure(RuntimeError):
    pass


# At save time a figure's problems are written to stderr (the job's console output) and the
# report is still made: the figures' texts come from the user's data (vehicle names, the
# number of variants), and an unusual name should not stop a report. The tests check every
# figure function strictly on fixture data; CORNERING_STRICT_FIGURES=1 makes `save` raise too.
STRICT_ENV = "CORNERING_STRICT_FIGURES"


def smallest_printed_pt(fig, printed_width_in: float) -> float:
    """The smallest printed size of the figure's drawn texts (after check_figure's layout)."""
    sizes = [t.get_fontsize() for t in drawn_texts(fig)]
    return min(sizes, default=float("nan")) * printed_width_in / fig.get_figwidth()


def save(path, fig, figure_id: str) -> list[str]:
    """Write `fig` as the report's PNG (solver.io.write_png) and check it as printed where the
    report puts figure `figure_id` (layout_of); returns the problems (also written to stderr,
    or raised with CORNERING_STRICT_FIGURES=1)."""
    from solver.io import write_png

    layout = layout_of(figure_id)
    width = figure_printed_width(fig, layout)
    write_png(path, fig)                    # draws the figure at savefig.dpi, then closes it
    problems = check_figure(fig, width)
    if problems:
        head = f"figure {Path(path).name} ({layout}, printed {width:.2f} in wide) is not " \
               f"legible on A4:"
        if os.environ.get(STRICT_ENV) == "1":
            raise IllegibleFigure("\n  ".join([head, *problems]))
        print("\n  ".join([f"warning: {head}", *problems]), file=sys.stderr)
    return problems
