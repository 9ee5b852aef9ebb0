"""Figures over the (R_c, V) plane: the four contour maps and the characteristic chart of one
variant, and the pieces the studies' small multiples share (compare_grids.py). Invalid states
are masked and hatched, never drawn as valid; the axis limits come from the plan."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import BoundaryNorm, TwoSlopeNorm
from matplotlib.patches import Patch

from . import data as rd
from . import legibility
from .style import tex_safe

# Figure widths: each drawn at the width it prints at in its place in the report (legibility),
# so its text prints at about its set size (issue 24: on A4, nothing below 6.5 pt).
FULL_IN = legibility.fit_width_in("fig-chart-")
HALF_IN = legibility.fit_width_in("fig-bodies-lines")
COLORBAR_TICKS = 9     # at most this many labelled ticks on a colour bar (more collide)

# Chart axes: set from the report plan (config maps.chart_speed_kmh, the radius grid).
R_LIM, V_LIM = [0.0, 300.0], [0.0, 120.0]


def configure(plan: dict) -> None:
    """Axis limits of every (R_c, V) chart, from the plan (so from the validated config)."""
    V_LIM[:] = [float(x) for x in plan["chart_speed_kmh"]]
    R_LIM[:] = [float(x) for x in plan["chart_radius_m"]]


LINE_STYLE = {
    "phi10": dict(color="#000000", ls="-", lw=2.0),
    "delta0": dict(color="#D55E00", ls="--", lw=2.0),
    "tau0": dict(color="#0072B2", ls="-.", lw=2.0),
    "xi1": dict(color="#009E73", ls=":", lw=2.2),
}
REGION_COLOURS = {"I": "#B7E4C7", "I'": "#D8F3DC", "I''": "#FDE2B3", "II": "#CFE3F5",
                  "III": "#F6C6B4", "IV": "#E0E0E0"}
MAP_PANELS = [
    ("roll_deg", "Roll angle φ (deg)", np.arange(0, 31, 2.5), "cividis", "%.1f°"),
    ("steer_deg", "Steering angle δ (deg)", None, "PuOr_r", "%.2f°"),
    ("steering_ratio", "Steering ratio ξ (–)", None, "PuOr_r", "%g"),
    ("steering_torque", "Steering torque τ (N m)", None, "RdBu_r", "%.1f"),
]


def _axes_rv(ax, title: str | None = None) -> None:
    ax.set_xlim(*R_LIM)
    ax.set_ylim(*V_LIM)
    ax.set_xlabel("Turn radius R$_c$ (m)")
    ax.set_ylabel("Speed V (km/h)")
    if title:
        ax.set_title(tex_safe(title))


def _nice(x: float) -> float:
    e = 10 ** np.floor(np.log10(x))
    for m in (1, 2, 2.5, 5, 10):
        if x <= m * e:
            return float(m * e)
    return float(10 * e)


def _levels(z: np.ndarray, n: int = 12) -> np.ndarray:
    """About n 'nice' levels over the 1st-99th percentile of z, always including 0."""
    z = z[np.isfinite(z)]
    if z.size == 0:
        return np.array([-1.0, 0.0, 1.0])
    lo, hi = np.percentile(z, [1, 99])
    lo, hi = min(lo, 0.0), max(hi, 0.0)
    if hi - lo <= 0:
        hi, lo = hi + 1.0, lo - 1.0
    step = _nice((hi - lo) / n)
    return np.arange(np.floor(lo / step), np.ceil(hi / step) + 1) * step


# Steering ratio levels: drawn as contours of 1/ξ, which stays finite across δ = 0 (ξ = ±∞).
XI_LEVELS = [-1, -2, -3, -5, np.inf, 5, 3, 2, 1.5, 1.2, 1.1, 1.05, 1, 0.8, 0.5]


def _xi_label(u: float) -> str:
    return "∞" if abs(u) < 1e-12 else f"{1 / u:.3g}"


def contour_map(ax, m: rd.MapView, field, label, levels, cmap, fmt,
                colorbar_ticks: int = COLORBAR_TICKS):
    """One contour map on `ax`; returns its line ContourSet (None: too few valid states), its
    labels placed but not yet checked (label_contours does, once the figure is laid out)."""
    R, V, bad, Z = rd.grid(m, field)
    Z = np.where(bad, np.nan, Z.astype(float))
    norm = None
    if field == "steering_ratio":
        with np.errstate(divide="ignore"):
            Z = np.where(np.isinf(Z), 0.0, 1.0 / Z)
        levels = np.sort([0.0 if np.isinf(x) else 1.0 / x for x in XI_LEVELS])
        fmt = _xi_label
    elif field == "roll_deg":  # banked roads have negative roll too
        finite = Z[np.isfinite(Z)]
        lo = float(np.floor(finite.min() / 2.5) * 2.5) if finite.size else 0.0
        hi = float(np.ceil(finite.max() / 2.5) * 2.5) if finite.size else 30.0
        levels = np.arange(min(lo, 0.0), max(hi, 2.5) + 1e-9, 2.5)
    elif field == "steer_deg":
        levels = np.array([-5, -2, -1, -0.5, -0.2, -0.1, -0.05, 0, 0.05, 0.1, 0.2, 0.5, 1,
                           2, 5, 10, 20])
    elif levels is None:
        levels = _levels(Z)
    Zm = np.ma.masked_invalid(Z)
    _invalid_backdrop(ax, R, V, bad)
    cs = None
    if Zm.count() >= 4:
        if field in ("steer_deg", "steering_ratio", "roll_deg"):
            norm = BoundaryNorm(levels, plt.get_cmap(cmap).N, extend="both")
        else:
            norm = TwoSlopeNorm(0.0, vmin=min(levels[0], -1e-9), vmax=max(levels[-1], 1e-9))
        Vf = fill_speed(V)
        cf = ax.contourf(R, Vf, Zm, levels=levels, cmap=cmap, norm=norm, extend="both",
                         alpha=0.85)
        cs = ax.contour(R, Vf, Zm, levels=levels, colors="k", linewidths=0.6)
        # contour labels: every other level where there are many (dense lines near small
        # radii); placed without breaking the lines here, and kept only where they collide
        # with no other text once the figure is laid out (label_contours)
        labelled = levels[::2] if len(levels) > 9 else levels
        ax.clabel(cs, levels=[lv for lv in cs.levels if np.any(np.isclose(lv, labelled))],
                  fmt=fmt, fontsize=CONTOUR_LABEL_PT, inline=False)
        cs._report_fmt = fmt
        ticks = _thin(levels, colorbar_ticks)
        cb = plt.colorbar(cf, ax=ax, shrink=0.95, ticks=ticks, pad=0.02, aspect=14)
        cb.ax.tick_params(labelsize=6.5)
        if field == "steering_ratio":
            cb.ax.set_yticklabels([_xi_label(u) for u in ticks])
    _axes_rv(ax)
    ax.set_title(label, fontsize=8.5, pad=3)
    return cs


CONTOUR_LABEL_PT = 6.5


def label_contours(fig, sets) -> int:
    """Keep the contour labels of `sets` (ContourSets labelled by contour_map) that lie within
    their axes and collide with no other text (tick labels, titles, the other labels), then
    break their lines under them; returns how many were left out. Dense lines (small radii,
    steep maps) otherwise put labels on top of each other (issue 24); a map with fewer labels
    is read from its colour bar. Boxes are the labels' glyph boxes as the figure is laid out
    now (call it last), each grown by a point so that kept labels never touch."""
    sets = [cs for cs in sets if cs is not None and cs.labelTexts]
    if not sets:
        return 0
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    pad = fig.dpi / 72.0      # one point, in pixels
    labels = {id(t) for cs in sets for t in cs.labelTexts}
    placed = [t.get_window_extent(renderer) for t in legibility.drawn_texts(fig)
              if id(t) not in labels]
    dropped = 0
    for cs in sets:
        keep = {}
        frame = cs.axes.bbox
        # a label's level, from its colour value (one per labelled level)
        values = list(cs.labelCValueList)
        levels = [cs.labelLevelList[values.index(c)] for c in cs.labelCValues]
        for t, level in zip(cs.labelTexts, levels, strict=True):
            box = t.get_window_extent(renderer).padded(pad)
            inside = (frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0
                      and box.y1 <= frame.y1)
            if inside and not any(box.overlaps(b) for b in placed):
                placed.append(box)
                keep.setdefault(level, []).append(t.get_position())   # data coordinates
            else:
                dropped += 1
        while cs.labelTexts:
            cs.pop_label()
        # the kept labels again, at the same points, now breaking their lines
        for level, points in keep.items():
            cs.clabel(levels=[level], manual=points, fmt=cs._report_fmt,
                      fontsize=CONTOUR_LABEL_PT, inline=True, inline_spacing=1)
    return dropped


def _thin(levels, most: int = COLORBAR_TICKS) -> np.ndarray:
    """Every k-th level (0 kept where it is a level), at most `most` of them."""
    levels = np.asarray(levels, float)
    k = int(np.ceil(len(levels) / most))
    if k <= 1:
        return levels
    zero = np.flatnonzero(np.isclose(levels, 0.0))
    start = int(zero[0] % k) if zero.size else 0
    return levels[start::k]


def fill_speed(V: np.ndarray) -> np.ndarray:
    """Finite coordinates for contouring: a missing speed takes its column's largest."""
    ok = np.isfinite(V)
    if ok.all():
        return V
    col = np.nanmax(np.where(ok, V, -np.inf), axis=0, keepdims=True)
    return np.where(ok, V, np.broadcast_to(col, V.shape))


def _invalid_backdrop(ax, R, V, bad) -> None:
    """Hatch the invalid states (outside the usable envelope) so they read as 'not valid'."""
    if not bad.any():
        return
    Vf = np.where(np.isfinite(V), V, np.nan)
    Zb = np.ma.masked_invalid(np.where(np.isfinite(Vf), bad.astype(float), np.nan))
    Vb = np.ma.masked_invalid(Vf)
    ax.contourf(R, Vb, Zb, levels=[0.5, 1.5], colors="none", hatches=["////"])
    ax.contourf(R, Vb, Zb, levels=[0.5, 1.5], colors=["#EEEEEE"], alpha=0.6)


def maps_figure(m: rd.MapView, title: str):
    # fixed margins, not constrained layout: these are drawn once per variant, and the layout
    # solver was a third of the drawing time (the figure shows the same). Flat panels sharing
    # the radius axis (its ticks under the lower row) and the speed label (the left column's):
    # a map prints 9.4 cm high, three to an A4 page.
    fig, axes = plt.subplots(2, 2, figsize=(FULL_IN, 0.505 * FULL_IN), sharex=True)
    fig.subplots_adjust(left=0.09, right=0.985, bottom=0.125, top=0.87, wspace=0.22,
                        hspace=0.24)
    sets = [contour_map(ax, m, field, label, levels, cmap, fmt, colorbar_ticks=7)
            for ax, (field, label, levels, cmap, fmt) in zip(axes.ravel(), MAP_PANELS,
                                                               strict=True)]
    for ax in axes[0]:
        ax.set_xlabel("")           # the lower row's say it
    for ax in axes[:, 1]:
        ax.set_ylabel("")           # the left column's says it
    fig.suptitle(wrap_text(tex_safe(title) + " — hatched: invalid (tyre slip beyond limit)", 95),
                 fontsize=9, y=0.995)
    label_contours(fig, sets)
    return fig


def wrap_text(text: str, width: int) -> str:
    import textwrap

    return "\n".join(textwrap.wrap(text, width, break_on_hyphens=False)) or text


def draw_lines(ax, lines: dict, style_override: dict | None = None, label_suffix: str = "",
               names=("phi10", "delta0", "tau0", "xi1")) -> list:
    handles = []
    for name in names:
        polys = lines.get("lines", {}).get(name) or []
        style = dict(LINE_STYLE[name], **(style_override or {}))
        first = True
        for poly in polys:
            pts = np.asarray(poly, dtype=float)
            if pts.ndim != 2 or len(pts) < 2:
                continue
            label = rd.LINE_NAMES[name] + label_suffix if first else None
            (h,) = ax.plot(pts[:, 0], pts[:, 1], label=label, **style)
            if first:
                handles.append(h)
            first = False
    return handles


def chart_figure(m: rd.MapView, lines: dict, title: str):
    """Characteristic chart (thesis Fig 4-8): regions shaded and labelled, the four lines."""
    # flat (6.9 cm printed): the legend's ten entries, tightly spaced, still fit beside it
    fig, ax = plt.subplots(figsize=(FULL_IN, 0.37 * FULL_IN), layout="constrained")
    R, V, _, reg = rd.grid(m, "region", valid_only=False)
    names = [r for r in rd.REGION_ORDER if (reg == r).any()]
    ok = np.isfinite(V)
    Vf = fill_speed(V)
    for r in names:
        ind = np.ma.masked_array(np.where(reg == r, 1.0, 0.0), mask=~ok)
        ax.contourf(R, Vf, ind, levels=[0.5, 1.5], colors=[REGION_COLOURS.get(r, "#FFFFFF")])
    for r in names:
        sel = (reg == r) & ok & (V <= V_LIM[1]) & (R <= R_LIM[1])
        if sel.sum() < 3:
            continue
        rr, vv = R[sel], V[sel]
        k = int(np.argmin((rr - np.median(rr)) ** 2 / 100 + (vv - np.median(vv)) ** 2))
        ax.text(rr[k], vv[k], r, ha="center", va="center", fontsize=10, weight="bold",
                bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.4", alpha=0.85))
    handles = draw_lines(ax, lines)
    handles += [Patch(facecolor=REGION_COLOURS.get(r, "#FFF"), edgecolor="0.5",
                      label=f"region {r}") for r in names]
    top = float(np.nanmax(m.roll_deg)) if m.roll_deg.size else 0.0
    handles.append(Patch(facecolor="white", edgecolor="0.5",
                         label=f"not computed (φ > {top:g}°)"))
    # beside the chart, not over it: inside, it hid region labels and the lines' ends
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7,
              borderaxespad=0.0, labelspacing=0.3, handleheight=0.6, borderpad=0.3)
    phi10 = lines.get("phi10_deg")
    extra = f" (φ10 = {phi10:.1f}°)" if isinstance(phi10, (int, float)) else ""
    _axes_rv(ax)
    ax.set_title(wrap_text(tex_safe(title + extra), 80), fontsize=9)
    return fig


# --------------------------------------------------------------------------- study answers
