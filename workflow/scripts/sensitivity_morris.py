"""Morris screening: r trajectories of d + 1 vehicles, solved in one batch."""

import os
import sys
from pathlib import Path

import numpy as np
from scipy.stats import qmc

ROOT = Path(os.getcwd()) if "snakemake" in globals() else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from solver import sensitivity as sa  # noqa: E402
from solver.io import write_rows  # noqa: E402
from solver.vehicle import load_vehicle  # noqa: E402

HEADER = ("output", "parameter", "mu", "mu_star", "sigma")


def morris(params, vehicle_file):
    base = load_vehicle(vehicle_file)
    names, bounds = params["names"], np.asarray(params["bounds"], dtype=float)
    d, r = len(names), params["trajectories"]
    points, order, signs, delta = sa.morris_design(d, r, params["levels"], params["seed"])
    values = qmc.scale(points.reshape(-1, d), bounds[:, 0], bounds[:, 1])
    out = sa.vehicle_outputs(base, names, values, outputs=params["outputs"],
                             phi10_resolution_deg=params["phi10_resolution_deg"])
    rows = []
    for name in params["outputs"]:
        y = out[name].reshape(r, d + 1)
        if not np.isfinite(y).all():
            continue        # an invalid state in a trajectory: no effect is computed from it
        eff = sa.morris_effects(points, order, signs, delta, y)
        for i in np.argsort(-eff["mu_star"][0], kind="stable"):
            rows.append([name, names[i], eff["mu"][0, i], eff["mu_star"][0, i],
                         eff["sigma"][0, i]])
    return rows


def main(inputs, outputs, params):
    write_rows(outputs["table"], HEADER, morris(params, inputs["vehicle"]))


if "snakemake" in globals():
    sm = snakemake  # noqa: F821 (injected by Snakemake)
    main(dict(sm.input), dict(sm.output), dict(sm.params))
