"""Figures of the validation against the thesis: the parity plot of published values against
ours and the agreement matrix of effect directions."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Patch

from .style import OKABE, tex_safe


def parity_figure(groups: list[dict], tolerance: float, title: str, max_labels: int = 10):
    """Published value (x) against ours (y), one panel per unit, the ±tolerance band shaded;
    points outside it are drawn in the warning colour and the largest are labelled."""
    n = len(groups)
    fig, axes = plt.subplots(1, n, figsize=(3.6 * n, 3.6), squeeze=False, layout="constrained")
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
            ax.annotate(tex_safe(g["points"][i]["label"]), (th[i], ours[i]), fontsize=5.5,
                        xytext=(3, -3), textcoords="offset points", color="0.15")
        ax.set_xlim(lo, hi)
        ax.set_ylim(lo, hi)
        ax.set_aspect("equal")
        ax.set_xlabel(f"thesis ({g['unit']})")
        ax.set_ylabel(f"this model ({g['unit']})")
        ax.set_title(f"{tex_safe(g['title'])}: {int((~out).sum())} of {len(th)} within",
                     fontsize=8)
        ax.legend(fontsize=6, loc="upper left")
    fig.suptitle(tex_safe(title), fontsize=10)
    return fig


VERDICT_COLOURS = {"agree": "#009E73", "disagree": "#D55E00", "missing": "#DDDDDD"}


def agreement_figure(rows: list[str], columns: list[str], cells: dict, title: str):
    """Matrix of effect-direction verdicts: rows = study case, columns = quantity; cell
    colour = agree / disagree / no direction to compare, with the two arrows written in."""
    from matplotlib.colors import ListedColormap

    order = ["agree", "disagree", "missing"]
    Z = np.full((len(rows), len(columns)), np.nan)
    for (i, j), c in cells.items():
        Z[i, j] = order.index(c["verdict"])
    fig, ax = plt.subplots(figsize=(1.3 * len(columns) + 2.6, 0.24 * len(rows) + 1.3),
                           layout="constrained")
    ax.imshow(np.ma.masked_invalid(Z), cmap=ListedColormap([VERDICT_COLOURS[k] for k in order]),
              vmin=-0.5, vmax=2.5, aspect="auto")
    for (i, j), c in cells.items():
        ax.text(j, i, c["text"], ha="center", va="center", fontsize=6.5)
    ax.set_xticks(range(len(columns)), [tex_safe(c) for c in columns], fontsize=7)
    ax.set_yticks(range(len(rows)), [tex_safe(r) for r in rows], fontsize=6.5)
    ax.xaxis.tick_top()
    ax.grid(False)
    ax.set_xticks(np.arange(-0.5, len(columns)), minor=True)
    ax.set_yticks(np.arange(-0.5, len(rows)), minor=True)
    ax.grid(which="minor", color="white", lw=1.5)
    ax.tick_params(which="minor", length=0)
    handles = [Patch(facecolor=VERDICT_COLOURS[k], label=lab) for k, lab in
               (("agree", "agrees"), ("disagree", "disagrees"),
                ("missing", "no direction (line absent / mixed)"))]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=7)
    ax.set_title(tex_safe(title), fontsize=9)
    return fig
