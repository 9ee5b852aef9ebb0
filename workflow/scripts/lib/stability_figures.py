"""The figure of the chapter "Stability" (issue 26), results/figures/stability/stability.png,
saved through legibility.save (checked as printed on A4): the damping ratio of the weave and
of the wobble against speed running straight, one panel each, every vehicle a colour; the
turn vehicle's weave (solid) and wobble (dashed) at each roll; below each, the same modes'
root loci (the eigenvalue in the complex plane as the speed grows); and, when the map is
run, the weave damping over the battery-placement envelope of each design space, its best
position and the placement study's phi10 optimum marked."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from . import stability_report as sr
from .report import legibility
from .report.style import OKABE  # the report's matplotlib style (set on import)

FIGURE_ID = "fig-stability"
ROLL_COLOURS = plt.get_cmap("viridis")


def _zero(ax):
    ax.axhline(0.0, color="0.4", linewidth=0.8, zorder=0)


def _curve(rows, roll, mode):
    """Speeds and damping ratios, NaN where the mode is missing or the turn invalid."""
    grid = sr.speeds(rows, roll)
    zeta = sr.damping(rows, roll, mode)
    return np.array(grid), np.array([zeta.get(v, np.nan) for v in grid])


def speed_panels(axes, tables, names, turn_vehicle):
    """The three damping panels; returns the legend entries of the rolls (none: no turn)."""
    (weave, wobble, turn) = axes
    for i, (vid, rows) in enumerate(tables.items()):
        colour = OKABE[i % len(OKABE)]
        for ax, mode in ((weave, "weave"), (wobble, "wobble")):
            ax.plot(*_curve(rows, 0.0, mode), color=colour, linewidth=1.2, label=names[vid])
    weave.set_title("weave, straight", fontsize=8.5)
    wobble.set_title("wobble, straight", fontsize=8.5)
    entries = []
    if turn_vehicle in tables:
        rows = tables[turn_vehicle]
        every = sr.rolls(rows)
        for j, roll in enumerate(every):
            colour = ROLL_COLOURS(0.85 * j / max(1, len(every) - 1))
            line, = turn.plot(*_curve(rows, roll, "weave"), color=colour, linewidth=1.2)
            turn.plot(*_curve(rows, roll, "wobble"), color=colour, linewidth=1.0,
                      linestyle="--")
            entries.append((line, f"φ {roll:g}°" + (" (straight)" if roll == 0 else "")))
        # the vehicle: in the caption
        turn.set_title("in the turn:\nweave —, wobble --", fontsize=8.5, linespacing=1.0)
    else:
        turn.set_axis_off()
    for ax in axes:
        _zero(ax)
        ax.set_xlabel("V (km/h)", fontsize=8)
        ax.tick_params(labelsize=7)
    weave.set_ylabel("damping ratio ζ", fontsize=8)
    return entries


def _locus(rows, roll, mode):
    """Real parts and frequencies (Hz) of one mode's upper root (imag >= 0) along speed."""
    pts = sorted((r for r in rows if r["roll_deg"] == roll and r["mode"] == mode
                  and r["real"] is not None and r["imag"] is not None and r["imag"] >= 0),
                 key=lambda r: r["speed_kmh"])
    return (np.array([r["real"] for r in pts]),
            np.array([r["imag"] / (2 * np.pi) for r in pts]))


def locus_panels(axes, tables, turn_vehicle):
    """Root loci beside the damping panels: each mode's eigenvalue in the complex plane as the
    speed grows (a dot at the top speed), the same colours as the row above."""
    (weave, wobble, turn) = axes
    for i, rows in enumerate(tables.values()):
        colour = OKABE[i % len(OKABE)]
        for ax, mode in ((weave, "weave"), (wobble, "wobble")):
            re, hz = _locus(rows, 0.0, mode)
            if re.size:
                ax.plot(re, hz, color=colour, linewidth=1.0)
                ax.plot(re[-1], hz[-1], marker="o", markersize=2.5, color=colour)
    if turn_vehicle in tables:
        rows = tables[turn_vehicle]
        every = sr.rolls(rows)
        for j, roll in enumerate(every):
            colour = ROLL_COLOURS(0.85 * j / max(1, len(every) - 1))
            for mode, style in (("weave", "-"), ("wobble", "--")):
                re, hz = _locus(rows, roll, mode)
                if re.size:
                    turn.plot(re, hz, color=colour, linewidth=1.0, linestyle=style)
                    turn.plot(re[-1], hz[-1], marker="o", markersize=2.5, color=colour)
    else:
        turn.set_axis_off()
    for ax in axes:
        ax.axvline(0.0, color="0.4", linewidth=0.8, zorder=0)
        ax.set_xlabel("Re s (1/s)", fontsize=8)
        ax.tick_params(labelsize=7)
    weave.set_ylabel("Im s / 2π (Hz)", fontsize=8)


def map_panel(ax, part_rows, optimum, best, label):
    xs = sorted({r["x_m"] for r in part_rows})
    zs = sorted({r["z_m"] for r in part_rows})
    Z = np.full((len(zs), len(xs)), np.nan)
    for r in part_rows:
        if r["damping_ratio"] is not None:
            Z[zs.index(r["z_m"]), xs.index(r["x_m"])] = r["damping_ratio"]
    image = ax.pcolormesh(np.array(xs) * 1000, np.array(zs) * 1000, Z, shading="nearest",
                          cmap="cividis")
    ax.plot(best["x_m"] * 1000, best["z_m"] * 1000, marker="*", color=OKABE[5],
            markersize=10, linestyle="none", markeredgecolor="k", markeredgewidth=0.5)
    if optimum["feasible"]:
        ax.plot(optimum["x_m"] * 1000, optimum["z_m"] * 1000, marker="D", color=OKABE[1],
                markersize=6, linestyle="none", markeredgecolor="k", markeredgewidth=0.5)
    ax.set_title(label, fontsize=8.5)
    ax.set_xlabel("pack x (mm)", fontsize=8)
    ax.set_ylabel("pack z (mm)", fontsize=8)
    ax.tick_params(labelsize=7)
    return image


def stability_figure(tables, names, turn_vehicle, placement=(), map_rows=()):
    """tables: {vehicle: rows of read_modes}; placement: stability_report.placement_part."""
    width = legibility.fit_width_in(FIGURE_ID)
    rows_n = 3 if placement else 2
    # flat rows (the damping ratios, the root loci, the maps): the rolls' key inside the turn
    # panel, the vehicles' and the marks' in the cell beside the maps
    fig = plt.figure(figsize=(width, (1.65 if placement else 2.0) * rows_n + 0.1),
                     layout="constrained")
    fig.get_layout_engine().set(h_pad=0.02, hspace=0.02)
    grid = fig.add_gridspec(rows_n, 3)
    axes = [fig.add_subplot(grid[0, j]) for j in range(3)]
    for ax in axes[1:]:
        ax.sharey(axes[0])
    entries = speed_panels(axes, tables, names, turn_vehicle)
    loci = [fig.add_subplot(grid[1, j]) for j in range(3)]
    locus_panels(loci, tables, turn_vehicle)
    handles, labels = axes[0].get_legend_handles_labels()
    if not placement:
        handles += [e[0] for e in entries]
        labels += [e[1] for e in entries]
        fig.legend(handles, labels, loc="outside lower center", ncols=3)
        return fig
    if entries:
        axes[2].legend([e[0] for e in entries], [e[1] for e in entries], loc="best",
                       fontsize=6.5, labelspacing=0.2, borderpad=0.3, handlelength=1.5)
    maps, images = [], []
    for j, part in enumerate(placement[:2]):
        ax = fig.add_subplot(grid[2, j])
        cells = [r for r in map_rows if r["space"] == part["space"]]
        images.append(map_panel(ax, cells, part["phi10_optimum"], part["best"],
                                part["space"]))
        maps.append(ax)
    low = min(np.nanmin(im.get_array()) for im in images)
    high = max(np.nanmax(im.get_array()) for im in images)
    for im in images:
        im.set_clim(low, high)
    bar = fig.colorbar(images[0], ax=maps, shrink=0.9)
    bar.set_label(f"weave ζ at {placement[0]['speed_kmh']:g} km/h", fontsize=8)
    bar.ax.tick_params(labelsize=7)
    key = fig.add_subplot(grid[2, 2])
    key.set_axis_off()
    marks = [plt.Line2D([], [], marker="*", color=OKABE[5], markeredgecolor="k",
                        markersize=9, linestyle="none"),
             plt.Line2D([], [], marker="D", color=OKABE[1], markeredgecolor="k",
                        markersize=6, linestyle="none")]
    key.legend([*handles, *marks], [*labels, "best weave ζ", "φ10 optimum"], loc="center",
               frameon=False, fontsize=7, labelspacing=0.25, handlelength=1.5)
    return fig


def main(inputs, outputs, params):
    """inputs: tables (results/stability/<vehicle>.csv), placement (the map, or none), optima;
    outputs: figure; params: names, turn_vehicle, labels."""
    from pathlib import Path

    tables = {Path(p).stem: sr.read_modes(p) for p in inputs["tables"]}
    placement, map_rows = [], []
    if len(inputs["placement"]):
        path = inputs["placement"][0]
        results = Path(inputs["optima"][0]).parent.parent
        placement, map_rows = sr.placement_part(results, path), sr.read_map(path)
    fig = stability_figure(tables, params["names"], params["turn_vehicle"], placement,
                           map_rows)
    problems = legibility.save(outputs["figure"], fig, FIGURE_ID)
    return f"{outputs['figure']}: {len(tables)} vehicles, {len(placement)} maps, " \
        f"{len(problems)} legibility notes"
