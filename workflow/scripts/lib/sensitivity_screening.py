"""The two screening tables of the sensitivity study, each solved in one batch of vehicles:
Morris elementary effects (r trajectories of d + 1 vehicles) and the one-at-a-time tornado
(nominal x (1 -+ spread)). params["method"] picks the table."""

import numpy as np

from solver.io import write_rows
from solver.studies import sensitivity as sa
from solver.vehicle import load_vehicle

MORRIS_HEADER = ("output", "parameter", "mu", "mu_star", "sigma")
TORNADO_HEADER = ("output", "parameter", "nominal_value", "low_value", "high_value",
                  "output_nominal", "output_low", "output_high", "swing", "low_reason",
                  "high_reason")
# why a side of a tornado bar has no value: its vehicle breaks a rule (the batch's reason), or
# the vehicle exists and the output has no valid state (beyond the tyres' slip limit, say)
NO_VALID_STATE = "no valid state"


def _outputs(params, base, values):
    return sa.vehicle_outputs(base, params["names"], values, outputs=params["outputs"],
                              phi10_resolution_deg=params["phi10_resolution_deg"])


def morris(params, base):
    from scipy.stats import qmc  # here, not at the top: the tornado job needs no scipy.stats

    names, bounds = params["names"], np.asarray(params["bounds"], dtype=float)
    d, r = len(names), params["trajectories"]
    points, order, signs, delta = sa.morris_design(d, r, params["levels"], params["seed"])
    out = _outputs(params, base, qmc.scale(points.reshape(-1, d), bounds[:, 0], bounds[:, 1]))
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


def tornado(params, base):
    names = params["names"]
    nominal = sa.nominal_values(base, names)     # 1 for a tensor scale
    d = len(names)
    values = np.tile(nominal, (2 * d + 1, 1))
    idx = np.arange(d)
    values[1 + idx, idx] = nominal * (1 - params["spread"])
    values[1 + d + idx, idx] = nominal * (1 + params["spread"])
    out = _outputs(params, base, values)
    vehicles = sa.sample_reasons(base, names, values)
    rows = []
    for name in params["outputs"]:
        y = out[name]
        reason = np.where(np.isfinite(y), "", np.where(vehicles == "", NO_VALID_STATE, vehicles))
        swing = np.abs(y[1 + d + idx] - y[1 + idx])
        # a bar with one side invalid is kept, ranked by its valid side's change (never dropped)
        one_side = np.fmax(np.abs(y[1 + idx] - y[0]), np.abs(y[1 + d + idx] - y[0]))
        rank = np.where(np.isfinite(swing), swing, np.where(np.isfinite(one_side), one_side, -1.0))
        order = np.argsort(-rank, kind="stable")
        for i in order:
            rows.append([name, names[i], nominal[i], values[1 + i, i], values[1 + d + i, i],
                         y[0], y[1 + i], y[1 + d + i], swing[i], reason[1 + i],
                         reason[1 + d + i]])
    return rows


METHODS = {"morris": (MORRIS_HEADER, morris), "tornado": (TORNADO_HEADER, tornado)}


def main(inputs, outputs, params):
    """inputs: vehicle; outputs: table; params: the method's block and `method`."""
    header, table = METHODS[params["method"]]
    write_rows(outputs["table"], header, table(params, load_vehicle(inputs["vehicle"])))
