"""Charts of scalar results per variant: the steering-torque breakdown, bars, sweeps, the
tornado of the perturbation study and the vehicle dashboard."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Patch

from . import data as rd
from .style import OKABE, tex_safe


def torque_parts_figure(blocks: list[dict], title: str):
    """Signed stacked bars of the seven steering-torque parts vs speed, one panel per radius;
    the black line with dots is the total torque the rider applies."""
    fig, axes = plt.subplots(len(blocks), 1, figsize=(9, 3.0 * len(blocks)), squeeze=False,
                             layout="constrained")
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
        ax.set_title(f"R$_c$ = {b['radius']:g} m")
        ax.set_xlabel("Speed V (km/h)")
        ax.set_ylabel("Torque part (N m)")
    axes[0, 0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)
    fig.suptitle(tex_safe(title), fontsize=10)
    return fig


def bars_figure(labels: list[str], values: list[float | None], ylabel: str, title: str,
                ref: list[float | None] | None = None, label: str = "",
                ref_label: str = ""):
    """Bars per label; with `ref`, a second bar beside each (e.g. with rider / empty)."""
    fig, ax = plt.subplots(figsize=(7.5, 3.8), layout="constrained")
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
    ax.set_xticks(x, [tex_safe(s) for s in labels], rotation=15, ha="right")
    ax.set_ylabel(ylabel)
    ax.set_title(tex_safe(title))
    return fig


def sweep_figure(xs, panels: list[tuple[str, dict[str, list]]], xlabel: str, title: str):
    """One panel per (ylabel, {series label: values}); missing values leave gaps."""
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 3.8), squeeze=False,
                             layout="constrained")
    i = 0
    for ax, (ylabel, series) in zip(axes[0], panels, strict=True):
        for label, ys in series.items():
            ys = [np.nan if v is None else v for v in ys]
            ax.plot(xs, ys, "-o", color=OKABE[i % len(OKABE)], label=tex_safe(label), ms=4)
            i += 1
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.axvline(0, color="0.5", lw=0.6)
        ax.legend(fontsize=7)
    fig.suptitle(tex_safe(title), fontsize=10)
    return fig


def tornado_figure(panels: list[dict], title: str):
    """One panel per metric: horizontal bars of the change from the base for each perturbed
    parameter (low factor left colour, high factor right colour), ranked by the larger |change|;
    a parameter whose state is invalid at that corner has no bar and is marked."""
    n = len(panels)
    height = max(2.4, 0.28 * max(len(p["rows"]) for p in panels) + 1.2)
    fig, axes = plt.subplots(1, n, figsize=(3.3 * n, height), squeeze=False,
                             layout="constrained")
    for ax, p in zip(axes[0], panels, strict=True):
        rows = sorted(p["rows"], key=lambda r: (max(abs(r["low"] or 0), abs(r["high"] or 0)),
                                                r["parameter"]))
        y = np.arange(len(rows))
        for k, (side, colour) in enumerate((("low", OKABE[0]), ("high", OKABE[1]))):
            vals = np.array([np.nan if r[side] is None else r[side] for r in rows], float)
            ax.barh(y + (k - 0.5) * 0.38, np.nan_to_num(vals), 0.38, color=colour,
                    label=f"factor {'< 1' if side == 'low' else '> 1'}")
        for yi, r in zip(y, rows, strict=True):
            if r["low"] is None and r["high"] is None:
                ax.text(0, yi, " invalid", va="center", fontsize=6, color="0.4")
        ax.axvline(0, color="k", lw=0.7)
        ax.set_yticks(y, [tex_safe(r["label"]) for r in rows], fontsize=7)
        ax.set_xlabel(tex_safe(p["xlabel"]), fontsize=8)
        ax.set_title(tex_safe(p["title"]), fontsize=8)
        ax.grid(axis="y", visible=False)
    axes[0, 0].legend(loc="lower right", fontsize=6)
    fig.suptitle(tex_safe(title), fontsize=10)
    return fig


def dashboard_figure(vehicles: list[dict], metrics: list[dict], title: str):
    """One bar panel per metric, two bars per vehicle (with rider, empty); hatched: an
    approximate variant; 'n/a': the state is invalid or the line does not exist."""
    n = len(metrics)
    ncols = min(3 if len(vehicles) <= 12 else 2, n)   # many vehicles: wider panels
    nrows = -(-n // ncols)
    width = max(3.4, 0.2 * len(vehicles) + 1.6)
    label_room = 0.09 * max((len(v["name"]) for v in vehicles), default=8)
    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, (1.7 + label_room) * nrows
                                                   + 0.5), squeeze=False, layout="constrained")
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
                    ax.text(b.get_x() + b.get_width() / 2, 0, "n/a", ha="center",
                            va="bottom", fontsize=5.5, rotation=90, color="0.35")
        ax.axhline(0, color="k", lw=0.6)
        ax.set_title(tex_safe(m["title"]), fontsize=8)
        ax.set_ylabel(tex_safe(m["unit"]), fontsize=7)
        ax.set_xticks(x, [tex_safe(v["name"]) for v in vehicles], rotation=60, ha="right",
                      fontsize=6 if len(vehicles) > 12 else 7)
        ax.grid(axis="x", visible=False)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    handles = [Patch(facecolor=OKABE[0], label="with rider"),
               Patch(facecolor=OKABE[4], label="empty"),
               Patch(facecolor="white", edgecolor="0.2", hatch="////",
                     label="approximate variant")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=7)
    fig.suptitle(tex_safe(title), fontsize=10)
    return fig


