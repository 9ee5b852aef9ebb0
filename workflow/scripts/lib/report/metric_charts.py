"""Charts of scalar results per variant: the steering-torque breakdown, bars, sweeps, the
tornado of the perturbation study and the vehicle dashboard."""

from __future__ import annotations

import textwrap

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Patch
from matplotlib.ticker import FormatStrFormatter

from . import data as rd
from . import legibility
from .legibility import fit_width_in
from .style import OKABE, tex_safe


def torque_parts_figure(blocks: list[dict], title: str):
    """Signed stacked bars of the seven steering-torque parts vs speed, one panel per radius;
    the black line with dots is the total torque the rider applies."""
    # at most the print box's height (12.5 cm for a half-width figure), or it prints smaller
    # flat panels, the speed axis named under the lowest (each panel has its own speeds)
    fig, axes = plt.subplots(len(blocks), 1, figsize=(fit_width_in("fig-torque-parts"),
                                                      min(4.8, 0.8 * len(blocks) + 0.95)),
                             squeeze=False, layout="constrained")
    fig.get_layout_engine().set(h_pad=0.02, hspace=0.02)
    colours = OKABE[:7]
    for ax, b in zip(axes[:, 0], blocks, strict=True):
        speeds = np.asarray(b["speeds"], float)
        if speeds.size == 0:
            ax.text(0.5, 0.5, "no valid state at this radius", transform=ax.transAxes,
                    ha="center")
            ax.set_title(f"R$_c$ = {b['radius']:g} m")
            continue
        width = 0.8 * (np.min(np.diff(speeds)) if speeds.size > 1 else 4.0)
        pos, neg = np.zeros_like(speeds), np.zeros_like(speeds)
        for (key, label), c in zip(rd.TORQUE_PARTS, colours, strict=True):
            v = np.asarray(b["parts"][key], float)
            bottom = np.where(v >= 0, pos, neg)
            ax.bar(speeds, v, width, bottom=bottom, color=c, label=label, edgecolor="white",
                   linewidth=0.3)
            pos += np.where(v >= 0, v, 0)
            neg += np.where(v < 0, v, 0)
        ax.plot(speeds, b["total"], "k-o", ms=3, lw=1.4, label="total τ")
        ax.axhline(0, color="k", lw=0.6)
        ax.set_title(f"R$_c$ = {b['radius']:g} m", fontsize=7, pad=2)
        ax.set_ylabel("part (N m)", fontsize=7)
        ax.tick_params(labelsize=6.5)
        ax.locator_params(axis="y", nbins=3)
    axes[-1, 0].set_xlabel("Speed V (km/h)", fontsize=7)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=4, fontsize=6.5,
               columnspacing=1.0, handlelength=1.5)
    fig.suptitle(tex_safe(title), fontsize=8)
    return fig


def bars_figure(labels: list[str], values: list[float | None], ylabel: str, title: str,
                ref: list[float | None] | None = None, label: str = "",
                ref_label: str = ""):
    """Bars per label; with `ref`, a second bar beside each (e.g. with rider / empty); drawn
    at the width the posture figure prints at."""
    fig, ax = plt.subplots(figsize=(fit_width_in("fig-posture-speed"), 3.2),
                           layout="constrained")
    x = np.arange(len(labels))
    series = [(values, OKABE[0], label)] + ([(ref, OKABE[4], ref_label)] if ref else [])
    w = 0.8 / len(series)
    top = max([v for vals, _, _ in series for v in vals if v is not None] or [1.0])
    ax.set_ylim(0, 1.25 * top)  # head room for the value labels and the legend
    for k, (vals, colour, name) in enumerate(series):
        vals = np.array([np.nan if v is None else v for v in vals], float)
        xs = x + (k - (len(series) - 1) / 2) * w
        ax.bar(xs, vals, w, color=colour, label=name or None)
        for xi, v in zip(xs, vals, strict=True):
            if np.isfinite(v):
                ax.text(xi, v, f"{v:.1f}", ha="center", va="bottom", fontsize=7)
    if ref:
        ax.legend(loc="upper left", ncol=2)
    # upright, wrapped to the room each bar has: slanted long labels ran into their neighbours
    room = max(8, int(fig.get_figwidth() * 72 / max(len(labels), 1) / (7 * 0.55)))
    ax.set_xticks(x, ["\n".join(textwrap.wrap(tex_safe(s), room)) or s for s in labels],
                  fontsize=7)
    ax.set_ylabel(ylabel)
    ax.set_title(tex_safe(title))
    return fig


def sweep_figure(xs, panels: list[tuple[str, dict[str, list]]], xlabel: str, title: str):
    """One panel per (ylabel, {series label: values}); missing values leave gaps."""
    fig, axes = plt.subplots(1, len(panels), figsize=(fit_width_in("fig-bank-sweep"), 2.8),
                             squeeze=False, layout="constrained")
    i = 0
    for ax, (ylabel, series) in zip(axes[0], panels, strict=True):
        for label, ys in series.items():
            ys = [np.nan if v is None else v for v in ys]
            ax.plot(xs, ys, "-o", color=OKABE[i % len(OKABE)], label=tex_safe(label), ms=4)
            i += 1
        ax.set_xlabel("\n".join(textwrap.wrap(xlabel, 40)), fontsize=7)
        ax.set_ylabel(ylabel, fontsize=7)
        ax.tick_params(labelsize=7)
        ax.axvline(0, color="0.5", lw=0.6)
        ax.legend(fontsize=6.5)
    fig.suptitle(tex_safe(title), fontsize=8)
    return fig


def tornado_figure(panels: list[dict], title: str):
    """One panel per metric: horizontal bars of the change from the base for each perturbed
    parameter (low factor left colour, high factor right colour), ranked by the larger |change|;
    a parameter whose state is invalid at that corner has no bar and is marked."""
    n = len(panels)
    ncols = min(3, n)
    nrows = -(-n // ncols)
    # a bar pair 0.125 in (10.3 pt printed) apart: the 6.5 pt parameter names just clear
    # each other; the legend in an empty cell of the grid when there is one
    spare = n % ncols != 0
    height = max(1.3, 0.125 * max(len(p["rows"]) for p in panels) + 0.55)
    fig, axes = plt.subplots(nrows, ncols, figsize=(fit_width_in("fig-tornado"),
                                                    height * nrows + (0.3 if spare else 0.5)),
                             squeeze=False, layout="constrained")
    fig.get_layout_engine().set(h_pad=0.02, hspace=0.03)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    for ax, p in zip(axes.ravel(), panels, strict=False):
        rows = sorted(p["rows"], key=lambda r: (max(abs(r["low"] or 0), abs(r["high"] or 0)),
                                                r["parameter"]))
        y = np.arange(len(rows))
        for k, (side, colour) in enumerate((("low", OKABE[0]), ("high", OKABE[1]))):
            vals = np.array([np.nan if r[side] is None else r[side] for r in rows], float)
            ax.barh(y + (k - 0.5) * 0.38, np.nan_to_num(vals), 0.38, color=colour,
                    label=f"factor {'< 1' if side == 'low' else '> 1'}")
        for yi, r in zip(y, rows, strict=True):
            if r["low"] is None and r["high"] is None:
                ax.text(0, yi, " invalid", va="center", fontsize=6.5, color="0.4")
        ax.axvline(0, color="k", lw=0.7)
        ax.set_yticks(y, [tex_safe(r["label"]) for r in rows], fontsize=6.5)
        ax.tick_params(axis="x", labelsize=6.5)
        ax.locator_params(axis="x", nbins=4)
        ax.set_xlabel(tex_safe(p["xlabel"]), fontsize=6.5)
        ax.set_title(tex_safe(p["title"]), fontsize=7)
        ax.grid(axis="y", visible=False)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    if spare:
        axes.ravel()[-1].legend(handles, labels, loc="center", fontsize=6.5, frameon=False)
        key = axes.ravel()[-1]
        key.set_visible(True)
        key.set_axis_off()
        key.set_xticks([])
        key.set_yticks([])
    else:
        fig.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=6.5)
    fig.suptitle(tex_safe(title), fontsize=8)
    return fig


def dashboard_figure(vehicles: list[dict], metrics: list[dict], title: str):
    """One bar panel per metric, two bars per vehicle (with rider, empty); hatched: an
    approximate variant; 'n/a': the state is invalid or the line does not exist; a black
    line on a with-rider bar: its 5-95 % interval over the uncertain inputs (`intervals`)."""
    n = len(metrics)
    ncols = min(3 if len(vehicles) <= 8 else (2 if len(vehicles) <= 16 else 1), n)
    nrows = -(-n // ncols)
    width = fit_width_in("fig-dashboard")
    # names under the bottom row only (shared x), upright so neighbours never touch; in two
    # lines where a bar pair has room for two lines of 6.5 pt side by side (0.37 in with five
    # vehicles a panel), else in one (30 vehicles in one column: 0.2 in a pair)
    pair_pt = 72 * 0.9 * width / ncols / max(len(vehicles), 1)
    two = pair_pt >= 2 * 6.5 * 1.3
    names = [_two_lines(tex_safe(v["name"])) if two else tex_safe(v["name"])
             for v in vehicles]
    longest = max((len(line) for nm in names for line in nm.split("\n")), default=8)
    label_room = 0.055 * longest + 0.1
    # never taller than the print box (legibility.LAYOUTS: 17.5 cm at savefig.dpi), or the
    # page shrinks it with its text: many vehicles in one column get flatter panels
    tallest = legibility.LAYOUTS["full"][1] * legibility.CSS_PX_PER_IN / legibility.save_dpi()
    row = min(1.05, (tallest - label_room - 0.55) / nrows)
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, row * nrows + label_room + 0.5),
                             squeeze=False, sharex=True, layout="constrained")
    fig.get_layout_engine().set(h_pad=0.02, hspace=0.03)
    x = np.arange(len(vehicles))
    for ax, m in zip(axes.ravel(), metrics, strict=False):
        for k, colour in enumerate((OKABE[0], OKABE[4])):
            vals = np.array([np.nan if v[k] is None else v[k] for v in m["values"]], float)
            xs = x + (k - 0.5) * 0.4
            bars = ax.bar(xs, np.nan_to_num(vals), 0.4, color=colour)
            for b, v, veh in zip(bars, vals, vehicles, strict=True):
                if veh["ids"][k] is None:
                    continue
                if veh["approximate"][k]:
                    b.set_hatch("////")
                    b.set_edgecolor("0.2")
                if not np.isfinite(v):
                    # at the foot of the panel, whatever its value range
                    ax.text(b.get_x() + b.get_width() / 2, 0.03, "n/a", ha="center",
                            va="bottom", fontsize=6.5, rotation=90, color="0.35",
                            transform=ax.get_xaxis_transform())
            if k == 0 and m.get("intervals"):
                # the 5-95 % range over the uncertain inputs, on the with-rider bar
                ends = [(i, lo, hi) for i, (iv, v) in enumerate(zip(m["intervals"], vals,
                                                                     strict=True))
                        if iv is not None and np.isfinite(v) for lo, hi in [iv]]
                if ends:
                    i, lo, hi = (np.array(c, float) for c in zip(*ends, strict=True))
                    ax.vlines(xs[i.astype(int)], lo, hi, color="k", lw=1.0)
                    ax.plot(xs[i.astype(int)], lo, "_", color="k", ms=4)
                    ax.plot(xs[i.astype(int)], hi, "_", color="k", ms=4)
        ax.axhline(0, color="k", lw=0.6)
        ax.set_title(tex_safe(m["title"]), fontsize=7)
        ax.set_ylabel(tex_safe(m["unit"]), fontsize=6.5)
        ax.tick_params(axis="y", labelsize=6.5)
        # a flat panel (many vehicles in one column) has room for three tick labels, not five
        ax.locator_params(axis="y", nbins=4 if row >= 0.9 else 2)
        ax.yaxis.set_major_formatter(FormatStrFormatter("%.3g"))   # no offset text
        ax.set_xticks(x, names, rotation=90, fontsize=6.5, linespacing=1.0)
        ax.tick_params(axis="x", labelbottom=False)
        ax.grid(axis="x", visible=False)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    for k, ax in enumerate(axes.ravel()[:n]):      # the lowest panel of each column
        if k + ncols >= n:
            ax.tick_params(axis="x", labelbottom=True)
    handles = [Patch(facecolor=OKABE[0], label="with rider"),
               Patch(facecolor=OKABE[4], label="empty"),
               Patch(facecolor="white", edgecolor="0.2", hatch="////",
                     label="approximate variant")]
    if any(m.get("intervals") and any(i is not None for i in m["intervals"])
           for m in metrics):
        from matplotlib.lines import Line2D
        handles.append(Line2D([], [], color="k", lw=1.0, label="5–95 % interval"))
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=6.5)
    fig.suptitle(tex_safe(title), fontsize=8)
    return fig


def _two_lines(name: str) -> str:
    """A name in two lines of about equal length (broken between words; one word: as it is)."""
    words = name.split(" ")
    if len(words) < 2:
        return name
    cuts = [(abs(len(" ".join(words[:k])) - len(" ".join(words[k:]))), k)
            for k in range(1, len(words))]
    k = min(cuts)[1]
    return " ".join(words[:k]) + "\n" + " ".join(words[k:])
