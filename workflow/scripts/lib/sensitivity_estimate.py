"""Gather the chunks: Sobol' S1 / ST with bootstrap intervals per output, the ranked table, the
convergence of the indices with sample size, and a summary (invalid rows per output)."""

import numpy as np

from solver.io import read_table, write_json, write_rows
from solver.studies import sensitivity as sa

HEADER = ("output", "parameter", "rank", "S1", "S1_low", "S1_high", "ST", "ST_low", "ST_high")


def read_chunks(paths, outputs):
    rows, values = [], []
    for path in paths:
        for record in read_table(path, required=["row", *outputs]):
            rows.append(int(record["row"]))
            values.append([float(record[k]) for k in outputs])
    order = np.argsort(rows)
    if not np.array_equal(np.asarray(rows)[order], np.arange(len(rows))):
        raise ValueError("sensitivity chunks do not cover every design row exactly once")
    return np.asarray(values, dtype=float).reshape(len(rows), len(outputs))[order]


def estimate(f, design, est):
    n, names, outputs = design["sample_size"], design["names"], design["outputs"]
    d = len(names)
    results = sa.sobol_estimate(f, n, d, confidence=est["confidence"],
                                n_resamples=est["bootstrap_resamples"], seed=est["seed"])
    table, summary = [], {}
    for name, res in zip(outputs, results, strict=True):
        summary[name] = {"estimated": res["estimated"], "invalid_rows": res["invalid_rows"],
                         "rows": int(len(f))}
        if not res["estimated"]:
            continue
        order = np.argsort(-res["ST"], kind="stable")
        for rank, i in enumerate(order, start=1):
            table.append([name, names[i], rank, *(res[k][i] for k in HEADER[3:])])
        summary[name]["top"] = [names[i] for i in order[:3]]
    sizes = [s for s in 2 ** np.arange(5, int(np.log2(n)) + 1)]
    conv = sa.convergence(f, n, d, sizes)
    conv_rows = []
    for size, per_output in conv.items():
        for name, res in zip(outputs, per_output, strict=True):
            if res is None:
                continue
            for i, p in enumerate(names):
                conv_rows.append([name, p, size, res["S1"][i], res["ST"][i]])
    return table, conv_rows, summary


def main(inputs, outputs, params):
    design = params["design"]
    f = read_chunks(inputs["chunks"], design["outputs"])
    table, conv_rows, summary = estimate(f, design, params["estimate"])
    write_rows(outputs["indices"], HEADER, table)
    write_rows(outputs["convergence"], ("output", "parameter", "sample_size", "S1", "ST"),
               conv_rows)
    write_json(outputs["summary"], {"sample_size": design["sample_size"],
                                    "parameters": design["names"],
                                    "bounds": design["bounds"], "outputs": summary},
               indent=1)
