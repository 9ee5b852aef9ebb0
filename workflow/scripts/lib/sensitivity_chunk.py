"""One chunk of the Saltelli design: rows [start, stop) of [A; B; AB] (the design job's file)
solved in one batch.

Every row is a vehicle solved on its own (the batched solver's rows do not depend on their
batch), so how the rows are chunked changes no value. Values are written with 17 significant
digits: the gather job reads back exactly what was computed.
"""

import numpy as np

from solver.io import write_columns
from solver.studies import sensitivity as sa
from solver.vehicle import load_vehicle


def evaluate(params, rows):
    base = load_vehicle(params["vehicle_file"])
    out = sa.vehicle_outputs(base, params["names"], rows, outputs=params["outputs"],
                             phi10_resolution_deg=params["phi10_resolution_deg"])
    return out


def main(inputs, outputs, params):
    rows = np.load(inputs["design"], allow_pickle=False)
    start, stop = sa.chunk_slice(len(rows), params["chunks"], int(params["chunk"]))
    out = evaluate(params["design"], rows[start:stop])
    write_columns(outputs["table"], {"row": np.arange(start, stop), **out}, digits=17)
