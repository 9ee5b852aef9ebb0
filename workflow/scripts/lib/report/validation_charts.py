"""Figures of the validation against the thesis: the parity plot of published values against
ours and the agreement matrix of effect directions."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Patch

from . import legibility
from .style import OKABE, tex_safe

# drawn at the width they print at (legibility): the parity plot the column, the matrix .half
PARITY_IN = legibility.fit_width_in("fig-parity")
MATRIX_IN = legibility.fit_width_in("fig-agreement")


def parity_figure(groups: list[dict], tolerance: float, title: str, max_labels: int = 10):
    """Published value (x) against ours (y), one panel per unit, the ±tolerance band shaded;
    points outside it are drawn in the warning colour and the largest are labelled."""
    n = len(groups)
    side = min(3.0, PARITY_IN / max(n, 1))
    fig, axes = plt.subplots(1, n, figsize=(max(PARITY_IN * min(n, 2) / 2, side * n), side + 0.4),
                             squeeze=False, layout="constrained")
    labels = []
    for ax, g in zip(axes[0], groups, strict=True):
        if not g["points"]:
            ax.text(0.5, 0.5, "no published number to compare", transform=ax.transAxes,
                    ha="center", va="center")
            continue
        th = np.array([p["thesis"] for p in g["points"]], float)
        ours = np.array([p["ours"] for p in g["points"]], float)
        lo = float(min(th.min(), ours.min(), 0.0))
        hi = float(max(th.max(), ours.max())) * 1.05 + 1e-9
        xs = np.linspace(lo, hi, 50)
        ax.fill_between(xs, xs * (1 - tolerance), xs * (1 + tolerance), color="#DDDDDD",
                        label=f"±{tolerance:.0%}")
        ax.plot(xs, xs, color="0.4", lw=0.8)
        out = np.array([p["over"] for p in g["points"]], bool)
        ax.scatter(th[~out], ours[~out], s=14, color=OKABE[0], label="within", zorder=3)
        ax.scatter(th[out], ours[out], s=16, color=OKABE[1], marker="D", label="outside",
                   zorder=3)
        worst = sorted((i for i in range(len(th)) if out[i]),
                       key=lambda i: -abs(ours[i] - th[i]))[:max_labels]
        for i in worst:
            labels.append(ax.annotate(tex_safe(g["points"][i]["label"]), (th[i], ours[i]),
                                      fontsize=6, xytext=(3, -3), textcoords="offset points",
                                      color="0.15"))
        ax.set_xlim(lo, hi)
        ax.set_ylim(lo, hi)
        ax.set_aspect("equal")
        ax.set_xlabel(f"thesis ({g['unit']})")
        ax.set_ylabel(f"this model ({g['unit']})")
        ax.set_title(f"{tex_safe(g['title'])}: {int((~out).sum())} of {len(th)} within",
                     fontsize=8)
        ax.legend(fontsize=6.5, loc="upper left")
    fig.suptitle(tex_safe(title), fontsize=10)
    _place_labels(fig, labels)
    return fig


# where a point's label may go, in points from the point (the first that collides with no
# other text is taken)
LABEL_OFFSETS = [(3, -3, "left", "top"), (3, 3, "left", "bottom"), (-3, 3, "right", "bottom"),
                 (-3, -3, "right", "top"), (4, -10, "left", "top"), (-4, 10, "right", "bottom")]


def _place_labels(fig, labels) -> None:
    """Point labels that do not overlap each other or the other texts (issue 24: the parity
    plot's labels of neighbouring points overlapped): each label takes the first offset where
    it collides with nothing placed; a label that fits nowhere is left out and the panel's
    title says how many were."""
    if not labels:
        return
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    placed = [t.get_window_extent(renderer) for t in legibility.drawn_texts(fig)
              if t not in labels]
    dropped = {}
    for t in labels:
        for dx, dy, ha, va in LABEL_OFFSETS:
            t.set_position((dx, dy))
            t.set_ha(ha)
            t.set_va(va)
            box = t.get_window_extent(renderer)
            inside = fig.bbox.x0 <= box.x0 and box.x1 <= fig.bbox.x1
            if inside and not any(box.overlaps(b) for b in placed):
                placed.append(box)
                break
        else:
            t.set_visible(False)
            dropped[t.axes] = dropped.get(t.axes, 0) + 1
    for ax, n in dropped.items():
        ax.set_title(ax.get_title() + f"\n({n} more outside, not labelled)", fontsize=8)


VERDICT_COLOURS = {"agree": "#009E73", "disagree": "#D55E00", "missing": "#DDDDDD"}


def agreement_figure(rows: list[str], columns: list[str], cells: dict, title: str):
    """Matrix of effect-direction verdicts: rows = study case, columns = quantity; cell
    colour = agree / disagree / no direction to compare, with the two arrows written in.
    More than SPLIT_ROWS rows are drawn as two matrices side by side (the first half of the
    rows left), so the figure is half as tall; the column headers wrap at their spaces."""
    from matplotlib.colors import ListedColormap

    order = ["agree", "disagree", "missing"]
    Z = np.full((len(rows), len(columns)), np.nan)
    for (i, j), c in cells.items():
        Z[i, j] = order.index(c["verdict"])
    blocks = 2 if len(rows) > SPLIT_ROWS else 1
    per = -(-len(rows) // blocks)
    heads = [tex_safe(c).replace(" ", "\n") if blocks > 1 else tex_safe(c) for c in columns]
    # rows 0.14 in apart (7 pt text, 11 pt printed pitch); at most the half-width box's
    # height (12.5 cm printed, 4.25 in drawn), or the whole figure prints smaller
    fig, axes = plt.subplots(1, blocks, figsize=(MATRIX_IN, min(0.14 * per + 1.25, 4.25)),
                             squeeze=False, layout="constrained")
    fig.get_layout_engine().set(w_pad=0.02, wspace=0.04)
    cmap = ListedColormap([VERDICT_COLOURS[k] for k in order])
    for b, ax in enumerate(axes[0]):
        lo, hi = b * per, min(len(rows), (b + 1) * per)
        ax.imshow(np.ma.masked_invalid(Z[lo:hi]), cmap=cmap, vmin=-0.5, vmax=2.5,
                  aspect="auto")
        for (i, j), c in cells.items():
            if lo <= i < hi:
                ax.text(j, i - lo, c["text"], ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(columns)), heads, fontsize=6.5, linespacing=1.0)
        ax.set_yticks(range(hi - lo), [tex_safe(r) for r in rows[lo:hi]], fontsize=7)
        ax.set_ylim(per - 0.5, -0.5)      # the blocks' rows the same height
        ax.xaxis.tick_top()
        ax.grid(False)
        ax.set_xticks(np.arange(-0.5, len(columns)), minor=True)
        ax.set_yticks(np.arange(-0.5, hi - lo), minor=True)
        ax.grid(which="minor", color="white", lw=1.5)
        ax.tick_params(which="minor", length=0)
        ax.tick_params(which="major", length=2, pad=1.5)
        for side in ("bottom", "left"):
            ax.spines[side].set_visible(False)
    handles = [Patch(facecolor=VERDICT_COLOURS[k], label=lab) for k, lab in
               (("agree", "agrees"), ("disagree", "disagrees"),
                ("missing", "no direction (line absent / mixed)"))]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=6.5,
               columnspacing=1.0)
    fig.suptitle(tex_safe(title), fontsize=9)
    return fig


SPLIT_ROWS = 14
