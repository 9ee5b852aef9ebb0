"""The studies' small multiples over the (R_c, V) plane: each variant's difference from its
base (one fixed colour scale per quantity, lib/report/scales.py) and its characteristic lines
over the base's, one panel per variant, on the axes of rv_plane.py."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator

from . import data as rd
from . import legibility, scales
from . import rv_plane as rv
from .style import OKABE, fit_text, tex_safe


def diff_grid_figure(panels: list[dict], nrows: int, ncols: int, columns: list[dict],
                     title: str, width: float = rv.FULL_IN, scale_set=None):
    """Small multiples of differences from the base over (R_c, V): `panels` hold row, col,
    title, R, V and one array per entry of `columns` ({'key': a scales key, 'label'}); every
    panel of one quantity is drawn on the report's one range of that quantity (scales, from
    `scale_set` = the plan's scales), diverging around 0 (RdBu_r, red = variant higher).
    Values beyond it take the end colours, the colour bar's arrows, and the title says how
    many. Blank: invalid in either variant, or outside the variant's valid speeds there.
    `width`: the figure's, the panels share it.

    With one quantity its colour bar stands at the right and each panel is titled, wrapped to
    its width; with several, a variant's panels stand side by side under one title (wrapped
    to their width), each panel names its quantity in its corner (the upper left, where the
    states beyond the envelope leave it blank), and the colour bars share one row below."""
    from matplotlib.gridspec import GridSpec

    multi = len(columns) > 1
    ncol_total = ncols * len(columns)
    # the panels' width, less the speed axis's labels (and the colour bar's at the right)
    pw = (width - 0.45 - (0 if multi else 0.75)) / ncol_total
    ph = max(0.55, (0.42 if multi else 0.5) * pw)
    # no taller than the print box lets it be at full width (a taller figure prints narrower,
    # its text with it): the box's height in drawn inches
    tallest = legibility.LAYOUTS["full"][1] * legibility.CSS_PX_PER_IN / legibility.save_dpi()
    note = "; ".join(n for n in notes_of(panels, columns, scale_set) if n)
    head = tex_safe(title) + (f"\n{note}" if note else "")
    fig = plt.figure(figsize=(width, 1.0), layout="constrained")
    fig.get_layout_engine().set(h_pad=0.02, w_pad=0.02, hspace=0.03, wspace=0.02)
    renderer = fig.canvas.get_renderer()
    sup = fit_text(head, width - 0.2, 8.5, renderer)
    heads = {(p["row"], p["col"]): fit_text(tex_safe(p["title"]), (pw * len(columns) - 0.1),
                                        6.5, renderer) for p in panels}
    title_rows = [max([h.count("\n") + 1 for (i, _), h in heads.items() if i == r] or [1])
                  for r in range(nrows)]
    # below the grid (several quantities): the colour bars, 0.1 in thick, ticks and label
    fixed = (sup.count("\n") + 1) * 8.5 * 1.3 / 72 + 0.34 + (0.55 if multi else 0)
    rows_in = [n * 6.5 * 1.25 / 72 + 0.1 for n in title_rows]
    height = min(tallest, fixed + sum(rows_in) + nrows * ph)
    fig.set_figheight(height)
    grid = GridSpec(nrows, ncol_total, figure=fig)
    axes = np.empty((nrows, ncol_total), object)
    for i in range(nrows):
        for j in range(ncol_total):
            share = axes[0, 0] if (i or j) else None
            axes[i, j] = fig.add_subplot(grid[i, j], sharex=share, sharey=share)
    used = np.zeros((nrows, ncol_total), bool)
    mappables = {}
    for p in panels:
        for k, col in enumerate(columns):
            i, j = p["row"], p["col"] * len(columns) + k
            ax = axes[i, j]
            used[i, j] = True
            D = np.ma.masked_invalid(p[col["key"]])
            levels = scales.levels(col["key"], scale_set)
            lim = levels[-1]
            if D.count() >= 4:
                Vf = rv.fill_speed(p["V"])
                mappables[col["key"]] = ax.contourf(
                    p["R"], Vf, np.clip(D, -lim, lim), levels=levels, cmap="RdBu_r",
                    extend="both")
            else:
                ax.text(0.5, 0.5, "no shared\nvalid state", transform=ax.transAxes,
                        ha="center", va="center", fontsize=6.5)
            if multi:
                ax.text(0.03, 0.95, col["label"].split(" (")[0], transform=ax.transAxes,
                        ha="left", va="top", fontsize=6.5,
                        bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none",
                                  alpha=0.85))
            if k == 0:   # the variant's title, over its panels
                ax.set_title(heads[(p["row"], p["col"])], fontsize=6.5,
                             loc="left" if multi else "center", pad=2)
    for ax in axes.ravel():
        ax.set_xlim(*rv.R_LIM)
        ax.set_ylim(*rv.V_LIM)
        ax.tick_params(labelsize=6.5)
        # few ticks, the last dropped: it would touch the next panel's first
        ax.xaxis.set_major_locator(MaxNLocator(3, prune="upper"))
        ax.yaxis.set_major_locator(MaxNLocator(3, prune="upper"))
    for i in range(nrows):
        for j in range(ncol_total):
            ax = axes[i, j]
            # tick labels only at the left and the bottom of the grid (every panel shares
            # the axes), and at the bottom of a column whose lower cells are empty
            below = i + 1 < nrows and used[i + 1, j]
            ax.tick_params(labelleft=j == 0, labelbottom=not below)
            if not used[i, j]:
                ax.set_visible(False)
        axes[i, 0].set_ylabel("V (km/h)", fontsize=7)
    for j in range(ncol_total):
        last = max((i for i in range(nrows) if used[i, j]), default=nrows - 1)
        axes[last, j].set_xlabel("R$_c$ (m)", fontsize=7)
    for k, col in enumerate(columns):
        if col["key"] in mappables:
            lim = scales.limit(col["key"], scale_set)
            ticks = np.linspace(-lim, lim, 5)
            if multi:
                # each under its share of the grid's columns, side by side
                group = ncol_total // len(columns)
                cb = fig.colorbar(mappables[col["key"]],
                                  ax=list(axes[:, k * group:(k + 1) * group].ravel()),
                                  location="bottom", shrink=0.8, aspect=25, ticks=ticks,
                                  pad=0.01)
            else:
                cb = fig.colorbar(mappables[col["key"]], ax=axes, location="right",
                                  shrink=0.8, aspect=30, ticks=ticks)
            cb.ax.tick_params(labelsize=7)
            cb.set_label(col["label"], fontsize=7.5)
    fig.suptitle(sup, fontsize=8.5)
    return fig


def notes_of(panels, columns, scale_set) -> list[str]:
    """Per quantity, what lies beyond its colour range (scales.clip_note; '' when nothing)."""
    notes = []
    for col in columns:
        lim = scales.limit(col["key"], scale_set)
        share = scales.beyond([p[col["key"]] for p in panels], lim)
        notes.append(scales.clip_note(col["key"], share, lim))
    return notes


def lines_grid_figure(panels: list[dict], ncols: int, title: str, width: float = rv.HALF_IN):
    """Small multiples of characteristic lines: each panel one variant (colour) over its base
    (black); line style = line (φ10 solid, δ0 dashed, τ0 dash-dot, ξ1 dotted). `width`: the
    figure's, the panels share it."""
    from matplotlib.lines import Line2D

    nrows = max(1, -(-len(panels) // ncols))
    pw = (width - 0.45) / ncols
    chars = max(12, int(pw * 72 / 4.2))
    # flat panels (the lines are read against the speed axis, 0.45 of the width high): the
    # studies' four to twenty panels in 9.5 to 12.5 cm of the page
    fig, axes = plt.subplots(nrows, ncols, squeeze=False, sharex=True, sharey=True,
                             figsize=(width, (0.45 * pw + 0.3) * nrows + 0.75),
                             layout="constrained")
    fig.get_layout_engine().set(h_pad=0.02, w_pad=0.02, hspace=0.03, wspace=0.02)
    seen = set()
    for ax, p in zip(axes.ravel(), panels, strict=False):
        for lines, colour, lw in ((p["base"], "#000000", 1.2), (p["variant"], OKABE[1], 1.7)):
            for name in ("phi10", "delta0", "tau0", "xi1"):
                for poly in lines.get("lines", {}).get(name) or []:
                    pts = np.asarray(poly, dtype=float)
                    if pts.ndim != 2 or len(pts) < 2:
                        continue
                    seen.add(name)
                    ax.plot(pts[:, 0], pts[:, 1], color=colour, ls=rv.LINE_STYLE[name]["ls"],
                            lw=lw)
        ax.set_title(rv.wrap_text(tex_safe(p["title"]), chars), fontsize=7)
        ax.set_xlim(*rv.R_LIM)
        ax.set_ylim(*rv.V_LIM)
        ax.tick_params(labelsize=6.5)
        ax.locator_params(axis="x", nbins=4)
        ax.locator_params(axis="y", nbins=3)
    for ax in axes.ravel()[len(panels):]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("V (km/h)", fontsize=7.5)
    for k, ax in enumerate(axes.ravel()[:len(panels)]):
        if k + ncols >= len(panels):        # the lowest panel of each column
            ax.set_xlabel("R$_c$ (m)", fontsize=7.5)
            ax.tick_params(labelbottom=True)
    handles = [Line2D([], [], color="#000000", lw=1.2, label="base"),
               Line2D([], [], color=OKABE[1], lw=1.7, label="variant")]
    handles += [Line2D([], [], color="0.3", ls=rv.LINE_STYLE[n]["ls"], lw=1.4,
                       label=rd.LINE_NAMES[n]) for n in ("phi10", "delta0", "tau0", "xi1")
                if n in seen]
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=7,
               columnspacing=1.2, handlelength=2.2)
    fig.suptitle(rv.wrap_text(tex_safe(title), int(width * 72 / 5.2)), fontsize=8.5)
    return fig


