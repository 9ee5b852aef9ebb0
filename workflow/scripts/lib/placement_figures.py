"""Contour maps of one variant's battery-pack sweep, the thesis's three positions and the optimum
marked; and the table of those positions for every variant. Deterministic PNGs."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import ROOT  # noqa: E402

if (ROOT / "matplotlibrc").exists():
    matplotlib.rc_file(ROOT / "matplotlibrc")

from solver.io import read_columns, read_json, write_rows  # noqa: E402

from .report.legibility import save  # noqa: E402  (checks, then solver.io.write_png)
from .report.style import fit_text, tex_safe  # noqa: E402

PANELS = (("phi10_deg", "φ10 (deg)"), ("torque_Nm_R30_phi15", "τ at R 30 m, φ 15° (N m)"),
          ("torque_gradient_Nm_per_g_V50", "dτ/da_y at 50 km/h (N m/g)"))
MARKERS = {"engine_bay": "s", "footboard": "^", "trunk": "o"}
TABLE = ("variant", "position", "x_m", "z_m", "y_m", "phi10_deg", "max_lateral_accel_g_R10",
         "torque_Nm_R30_phi15", "steering_ratio_R30_phi15", "torque_gradient_Nm_per_g_V50",
         "front_share")


def contour_figure(grid, summary):
    xs, zs = np.unique(grid["x_m"]), np.unique(grid["z_m"])
    # drawn at the column's width (in print a .triple of them is one a row): 8 x 6.4 in at a
    # third of the column printed its text at 2 pt
    # one row of three (the static front-load share, linear in x, is in the table)
    fig, axes = plt.subplots(1, 3, figsize=(6.4, 2.6), layout="constrained")
    for ax, (key, title) in zip(axes.ravel(), PANELS, strict=True):
        Z = grid[key].reshape(xs.size, zs.size).T
        if np.isfinite(Z).any():
            cs = ax.contourf(xs, zs, np.ma.masked_invalid(Z), levels=12, cmap="viridis")
            fig.colorbar(cs, ax=ax)
        if (~np.isfinite(Z)).any():      # invalid states: hatched, never coloured as valid
            ax.contourf(xs, zs, (~np.isfinite(Z)).astype(float), levels=[0.5, 1.5],
                        colors="none", hatches=["//"])
        for p in summary["positions"]:
            ax.plot(p["x_m"], p["z_m"], MARKERS.get(p["position"], "D"), color="white",
                    mec="black", ms=7, label=p["position"].replace("_", " "))
        best = summary["optimum"]
        if best["feasible"]:
            ax.plot(best["x_m"], best["z_m"], "*", color="#D55E00", mec="black", ms=13,
                    label="optimum")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("pack x (m)")
        ax.set_ylabel("pack z (m)")
    axes[0].legend(fontsize=6.5, loc="upper right")
    # wrapped to the figure's width (a long variant label was cut at both edges)
    fig.suptitle(fit_text(tex_safe(f"{summary['label']}: {summary['pack_mass_kg']:g} kg pack"),
                          fig.get_figwidth() - 0.2, 10), fontsize=10)
    return fig


def table_rows(summaries):
    rows = []
    for s in summaries:
        for p in s["positions"]:
            rows.append([s["variant"], p["position"], *(p[k] for k in TABLE[2:])])
        b = s["optimum"]
        rows.append([s["variant"], "optimum" if b["feasible"] else "optimum (infeasible)",
                     *(b.get(k) for k in TABLE[2:])])
    return rows


def main(inputs, outputs, params):
    summaries = []
    for grid_path, summary_path, figure in zip(inputs["grids"], inputs["summaries"],
                                               outputs["figures"], strict=True):
        summary = read_json(summary_path)
        save(figure, contour_figure(read_columns(grid_path), summary), "fig-place-")
        summaries.append(summary)
    write_rows(outputs["table"], TABLE, table_rows(summaries))
