"""The report's figures: contour maps and characteristic charts in the (R_c, V) plane,
difference maps and line overlays for the studies, the tornado, the vehicle dashboard, the
validation parity plot and agreement matrix, and the torque breakdown. One style (root
matplotlibrc), Okabe-Ito colours; invalid states are masked, never drawn as valid."""

from __future__ import annotations

import io
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import BoundaryNorm, TwoSlopeNorm  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from . import data as rd  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
matplotlib.rc_file(ROOT / "matplotlibrc")
os.environ.setdefault("SOURCE_DATE_EPOCH", "0")

OKABE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"]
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
MAP_SPECS = [
    ("roll_deg", "Roll angle φ (deg)", np.arange(0, 31, 2.5), "cividis", "%.1f°"),
    ("steer_deg", "Steering angle δ (deg)", None, "PuOr_r", "%.2f°"),
    ("steering_ratio", "Steering ratio ξ (–)", None, "PuOr_r", "%g"),
    ("steering_torque", "Steering torque τ (N m)", None, "RdBu_r", "%.1f"),
]


def tex_safe(text: str) -> str:
    """Plain text for matplotlib (a `$` in a vehicle name must not start mathtext)."""
    return str(text).replace("$", r"\$")


def save(fig, path) -> None:  # noqa: D401
    """Deterministic PNG: no metadata, quantised to a 256-colour palette without dithering
    (the figures are flat colour fields and lines, so this is lossless to the eye and makes
    the embedded report about three times smaller)."""
    from PIL import Image

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    plt.close(fig)
    buf.seek(0)
    with Image.open(buf) as im:
        q = im.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT,
                                       dither=Image.Dither.NONE)
    tmp = path.with_name(path.name + ".tmp")
    q.save(tmp, format="PNG", optimize=True)
    tmp.replace(path)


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


def contour_map(ax, df, field, label, levels, cmap, fmt) -> None:
    R, V, bad, Z = rd.grid(df, field)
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
    if Zm.count() >= 4:
        if field in ("steer_deg", "steering_ratio", "roll_deg"):
            norm = BoundaryNorm(levels, plt.get_cmap(cmap).N, extend="both")
        else:
            norm = TwoSlopeNorm(0.0, vmin=min(levels[0], -1e-9), vmax=max(levels[-1], 1e-9))
        Vf = _fill_speed(V)
        cf = ax.contourf(R, Vf, Zm, levels=levels, cmap=cmap, norm=norm, extend="both",
                         alpha=0.85)
        cs = ax.contour(R, Vf, Zm, levels=levels, colors="k", linewidths=0.6)
        ax.clabel(cs, fmt=fmt, fontsize=7, inline=True, inline_spacing=2)
        cb = plt.colorbar(cf, ax=ax, label=label, shrink=0.9, ticks=levels)
        if field == "steering_ratio":
            cb.ax.set_yticklabels([_xi_label(u) for u in levels])
    _axes_rv(ax, label)


def _fill_speed(V: np.ndarray) -> np.ndarray:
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


def maps_figure(df, title: str):
    # fixed margins, not constrained layout: these are drawn once per variant, and the layout
    # solver was a third of the drawing time (the figure shows the same)
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.2))
    fig.subplots_adjust(left=0.06, right=0.98, bottom=0.07, top=0.93, wspace=0.22, hspace=0.3)
    for ax, (field, label, levels, cmap, fmt) in zip(axes.ravel(), MAP_SPECS, strict=True):
        contour_map(ax, df, field, label, levels, cmap, fmt)
    fig.suptitle(tex_safe(title) + " — hatched: invalid (tyre slip beyond limit)", fontsize=10)
    return fig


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


def chart_figure(df, lines: dict, title: str):
    """Characteristic chart (thesis Fig 4-8): regions shaded and labelled, the four lines."""
    fig, ax = plt.subplots(figsize=(8.4, 5.6))
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.09, top=0.93)
    R, V, _, reg = rd.grid(df, "region", valid_only=False)
    names = [r for r in rd.REGION_ORDER if (reg == r).any()]
    ok = np.isfinite(V)
    Vf = _fill_speed(V)
    for r in names:
        ind = np.ma.masked_array(np.where(reg == r, 1.0, 0.0), mask=~ok)
        ax.contourf(R, Vf, ind, levels=[0.5, 1.5], colors=[REGION_COLOURS.get(r, "#FFFFFF")])
    for r in names:
        sel = (reg == r) & ok & (V <= V_LIM[1]) & (R <= R_LIM[1])
        if sel.sum() < 3:
            continue
        rr, vv = R[sel], V[sel]
        k = int(np.argmin((rr - np.median(rr)) ** 2 / 100 + (vv - np.median(vv)) ** 2))
        ax.text(rr[k], vv[k], r, ha="center", va="center", fontsize=13, weight="bold",
                bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.4", alpha=0.85))
    handles = draw_lines(ax, lines)
    handles += [Patch(facecolor=REGION_COLOURS.get(r, "#FFF"), edgecolor="0.5",
                      label=f"region {r}") for r in names]
    top = float(np.nanmax(df["roll_deg"])) if len(df) else 0.0
    handles.append(Patch(facecolor="white", edgecolor="0.5",
                         label=f"not computed (φ > {top:g}°)"))
    ax.legend(handles=handles, loc="upper left", ncol=2)
    phi10 = lines.get("phi10_deg")
    extra = f" (φ10 = {phi10:.1f}°)" if isinstance(phi10, (int, float)) else ""
    _axes_rv(ax, title + extra)
    return fig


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


# --------------------------------------------------------------------------- study answers
def symmetric_limit(arrays, floor: float) -> float:
    """One colour limit for a study: the 99th percentile of |difference| over all its
    variants (so one outlier state does not wash out the scale), at least `floor`."""
    vals = np.concatenate([np.abs(a[np.isfinite(a)]).ravel() for a in arrays] or [np.zeros(1)])
    lim = float(np.percentile(vals, 99)) if vals.size else 0.0
    return _nice(max(lim, floor))


def diff_grid_figure(panels: list[dict], nrows: int, ncols: int, columns: list[dict],
                     title: str, panel_size=(3.1, 2.3)):
    """Small multiples of differences from the base over (R_c, V): `panels` hold row, col,
    title, R, V and one array per entry of `columns` ({'key', 'label', 'limit'}); every panel
    of one column shares one diverging scale centred on 0 (RdBu_r, red = variant higher).
    Blank: invalid in either variant, or outside the variant's valid speeds there."""
    ncol_total = ncols * len(columns)
    fig, axes = plt.subplots(nrows, ncol_total, squeeze=False, sharex=True, sharey=True,
                             figsize=(panel_size[0] * ncol_total, panel_size[1] * nrows + 0.9),
                             layout="constrained")
    used = np.zeros((nrows, ncol_total), bool)
    mappables = {}
    for p in panels:
        for k, col in enumerate(columns):
            i, j = p["row"], p["col"] * len(columns) + k
            ax = axes[i, j]
            used[i, j] = True
            D = np.ma.masked_invalid(p[col["key"]])
            lim = col["limit"]
            levels = np.linspace(-lim, lim, 13)
            if D.count() >= 4:
                Vf = _fill_speed(p["V"])
                mappables[col["key"]] = ax.contourf(
                    p["R"], Vf, np.clip(D, -lim, lim), levels=levels, cmap="RdBu_r",
                    extend="both")
            else:
                ax.text(0.5, 0.5, "no shared valid state", transform=ax.transAxes,
                        ha="center", va="center", fontsize=7)
            ax.set_title(tex_safe(p["title"]) + (f"\n{col['label']}" if len(columns) > 1
                                                 else ""), fontsize=8)
            ax.set_xlim(*R_LIM)
            ax.set_ylim(*V_LIM)
    for i in range(nrows):
        for j in range(ncol_total):
            if not used[i, j]:
                axes[i, j].set_visible(False)
        axes[i, 0].set_ylabel("V (km/h)")
    for ax in axes[-1]:
        ax.set_xlabel("R$_c$ (m)")
    for col in columns:
        if col["key"] in mappables:
            fig.colorbar(mappables[col["key"]], ax=axes, label=col["label"], shrink=0.6,
                         location="right" if len(columns) == 1 else "bottom", aspect=40)
    fig.suptitle(tex_safe(title), fontsize=10)
    return fig


def lines_grid_figure(panels: list[dict], ncols: int, title: str, panel_size=(3.6, 2.6)):
    """Small multiples of characteristic lines: each panel one variant (colour) over its base
    (black); line style = line (φ10 solid, δ0 dashed, τ0 dash-dot, ξ1 dotted)."""
    from matplotlib.lines import Line2D

    nrows = max(1, -(-len(panels) // ncols))
    fig, axes = plt.subplots(nrows, ncols, squeeze=False, sharex=True, sharey=True,
                             figsize=(panel_size[0] * ncols, panel_size[1] * nrows + 0.8),
                             layout="constrained")
    seen = set()
    for ax, p in zip(axes.ravel(), panels, strict=False):
        for lines, colour, lw in ((p["base"], "#000000", 1.2), (p["variant"], OKABE[1], 1.7)):
            for name in ("phi10", "delta0", "tau0", "xi1"):
                for poly in lines.get("lines", {}).get(name) or []:
                    pts = np.asarray(poly, dtype=float)
                    if pts.ndim != 2 or len(pts) < 2:
                        continue
                    seen.add(name)
                    ax.plot(pts[:, 0], pts[:, 1], color=colour, ls=LINE_STYLE[name]["ls"],
                            lw=lw)
        ax.set_title(tex_safe(p["title"]), fontsize=8)
        ax.set_xlim(*R_LIM)
        ax.set_ylim(*V_LIM)
    for ax in axes.ravel()[len(panels):]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("V (km/h)")
    for ax in axes[-1]:
        ax.set_xlabel("R$_c$ (m)")
    handles = [Line2D([], [], color="#000000", lw=1.2, label="base"),
               Line2D([], [], color=OKABE[1], lw=1.7, label="variant")]
    handles += [Line2D([], [], color="0.3", ls=LINE_STYLE[n]["ls"], lw=1.4,
                       label=rd.LINE_NAMES[n]) for n in ("phi10", "delta0", "tau0", "xi1")
                if n in seen]
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=7)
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
