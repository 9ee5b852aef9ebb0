"""Figures of the sensitivity study: S1 / ST bars with their intervals per output, the indices
against sample size, the tornado; and the placement contour maps. Deterministic PNGs."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import ROOT  # noqa: E402

if (ROOT / "matplotlibrc").exists():
    matplotlib.rc_file(ROOT / "matplotlibrc")

from solver.io import read_json, read_table  # noqa: E402
from solver.studies.sensitivity import output_label  # noqa: E402

from .report.legibility import save  # noqa: E402  (checks, then solver.io.write_png)

TOP = 5           # parameters shown per output (every index: sensitivity/indices.csv)
# Drawn at the column's width, two panels a row (issue 24: one 7 in wide panel per output, in
# half the column, printed its text at 4 pt); the convergence plot at .half's width.
WIDTH_IN, HALF_IN = 6.4, 4.98


def _grid(n, width, panel_height, extra=0.3):
    """Panels two a row (one when there is one), and the axes in reading order; `extra`: the
    height of what is outside the panels (a legend below them)."""
    ncols = min(2, n)
    nrows = -(-n // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, panel_height * nrows + extra),
                             squeeze=False, layout="constrained")
    fig.get_layout_engine().set(h_pad=0.02, hspace=0.03)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    return fig, axes.ravel()[:n]


def _lowest(axes, k, ncols=2):
    """Whether panel k is the lowest of its column (the one to name the shared x axis)."""
    return k + ncols >= len(axes)


def _wrap(text, width):
    import textwrap

    return "\n".join(textwrap.wrap(text, width, break_on_hyphens=False)) or text


def label(output):
    name, unit = output_label(output)
    return f"{name} ({unit})" if unit else name


def by_output(rows):
    out = {}
    for r in rows:
        out.setdefault(r["output"], []).append(r)
    return out


def indices_figure(rows, summary):
    groups = by_output(rows)
    names = list(groups) or ["none"]
    # the x axis (the index, [-0.2, 1.2] in every panel) named under the lowest panels, one
    # legend below them all
    fig, axes = _grid(len(names), WIDTH_IN, 0.95, extra=0.35)
    for k, (ax, name) in enumerate(zip(axes, names, strict=True)):
        if name not in groups:
            ax.text(0.5, 0.5, "no output could be estimated", ha="center", transform=ax.transAxes)
            continue
        top = groups[name][:TOP]
        y = np.arange(len(top))
        for shift, key, colour in ((-0.2, "S1", "#0072B2"), (0.2, "ST", "#D55E00")):
            v = np.array([float(r[key]) for r in top])
            lo = np.array([float(r[f"{key}_low"]) for r in top])
            hi = np.array([float(r[f"{key}_high"]) for r in top])
            ax.barh(y + shift, v, height=0.38, color=colour, label=key,
                    xerr=[np.clip(v - lo, 0, None), np.clip(hi - v, 0, None)], capsize=2)
        ax.set_yticks(y, [r["parameter"] for r in top], fontsize=7)
        ax.tick_params(axis="x", labelsize=7)
        ax.invert_yaxis()
        # indices live in [0, 1]; an estimate or interval beyond (a heavy-tailed output) is
        # clipped at the frame and said so in the title
        wide = any(float(r[k]) > 1.2 or float(r[k]) < -0.2 for r in top
                   for k in ("S1_low", "S1_high", "ST_low", "ST_high", "S1", "ST"))
        ax.set_xlim(-0.2, 1.2)
        if _lowest(axes, k):
            ax.set_xlabel("Sobol' index (bars: 95 % interval)", fontsize=7)
        ax.set_title(_wrap(f"{label(name)}, N = {summary['sample_size']}"
                           + (" (clipped: estimates outside [-0.2, 1.2])" if wide else ""), 44),
                     fontsize=8, pad=3)
    handles, labels = axes[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=7)
    return fig


def convergence_figure(rows, indices):
    groups, conv = by_output(indices), by_output(rows)
    names = [n for n in groups if n in conv] or ["none"]
    # three rows within the half-width box's 12.5 cm (else it prints shrunk, its text too)
    # the sample size named under the lowest panels, the index beside the left ones
    fig, axes = _grid(len(names), HALF_IN, 1.0)
    for k, (ax, name) in enumerate(zip(axes, names, strict=True)):
        if name not in groups:
            continue
        for r in groups[name][:3]:
            pts = [(int(c["sample_size"]), float(c["ST"])) for c in conv[name]
                   if c["parameter"] == r["parameter"]]
            ax.plot(*zip(*pts, strict=True), marker="o", ms=3.5, label=r["parameter"])
        ax.set_xscale("log", base=2)
        if _lowest(axes, k):
            ax.set_xlabel("base samples N", fontsize=7)
        if k % 2 == 0:
            ax.set_ylabel("total index ST", fontsize=7)
        ax.tick_params(labelsize=6.5)
        ax.locator_params(axis="y", nbins=3)
        ax.set_title(output_label(name)[0], fontsize=8, pad=3)
        ax.legend(fontsize=6.5, labelspacing=0.2, borderpad=0.25, handlelength=1.5,
                  markerscale=0.8)
    return fig


def _finite(cell) -> bool:
    return cell not in ("", "nan", None) and np.isfinite(float(cell))


def tornado_figure(rows):
    groups = by_output(rows)
    names = list(groups)
    # a side with no value names its reason in the label, two lines: taller panels then
    reasons = any(not _finite(r["output_low"]) or not _finite(r["output_high"]) for r in rows)
    # one legend below the panels
    fig, axes = _grid(max(len(names), 1), WIDTH_IN, 1.9 if reasons else 1.05, extra=0.35)
    for ax, name in zip(axes, names, strict=False):
        top = [r for r in groups[name] if _finite(r["output_low"]) or _finite(r["output_high"])]
        top = top[:TOP]
        if not top:
            ax.text(0.5, 0.5, f"{output_label(name)[0]}: no valid state at the nominal vehicle",
                    ha="center", transform=ax.transAxes)
            ax.set_axis_off()
            continue
        nominal = float(top[0]["output_nominal"])
        y = np.arange(len(top))
        for key, colour, text in (("output_low", "#0072B2", "-20 %"),
                                  ("output_high", "#D55E00", "+20 %")):
            v = np.array([float(r[key]) if _finite(r[key]) else np.nan for r in top])
            ax.barh(y, v - nominal, left=nominal, color=colour, alpha=0.8, label=text)
        ax.axvline(nominal, color="k", lw=0.8)
        # a side with no value is marked on the nominal line and its reason named in the label
        labels = []
        for j, r in enumerate(top):
            missing = [f"{side}: {r[f'{key}_reason'] or 'no value'}"
                       for side, key in (("-20 %", "low"), ("+20 %", "high"))
                       if not _finite(r[f"output_{key}"])]
            if missing:
                ax.plot([nominal], [j], marker="x", color="k", ms=6)
            labels.append(r["parameter"] + (f" ({'; '.join(missing)})" if missing else ""))
        ax.set_yticks(y, [_wrap(lab, 36) for lab in labels], fontsize=6.5)
        ax.tick_params(axis="x", labelsize=7)
        ax.invert_yaxis()
        ax.set_xlabel(_wrap(label(name), 44), fontsize=7)
        ax.locator_params(axis="x", nbins=5)
    handles, labels = next(((h, lab) for h, lab in (ax.get_legend_handles_labels()
                                                    for ax in axes) if h), ([], []))
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=6.5)
    return fig


def main(inputs, outputs, params):
    indices = read_table(inputs["indices"])
    summary = read_json(inputs["summary"])
    save(outputs["indices"], indices_figure(indices, summary), "fig-sens-indices")
    save(outputs["convergence"], convergence_figure(read_table(inputs["convergence"]), indices),
         "fig-sens-convergence")
    save(outputs["tornado"], tornado_figure(read_table(inputs["tornado"])), "fig-sens-tornado")
