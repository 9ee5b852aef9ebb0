"""The dashboard and tornado metrics (solver.studies.metrics) of the plan's variants.

One job solves every variant's metrics and writes results/tables/metrics.csv (long format:
variant, quantity, corner, radius_m, value, unit, valid; value blank when not valid). Variants
under the same model options are solved as one batch (solver.studies.metrics.fleet_metrics): the 29
variants of the default config take about 0.2 s together, where one job per variant spent
about 0.5 s each on its own start-up. A batch gives each vehicle the bits it gets alone (every
state is solved independently), so adding a vehicle changes no other vehicle's row.
"""

from __future__ import annotations

from . import data

COLUMNS = ["variant", "quantity", "corner", "radius_m", "value", "unit", "valid"]
OPTION_KEYS = ("bank_deg", "geometry", "equations")


def variants_metrics(jobs: dict, corners: list[dict], line_radius_m: float,
                     gradient_radius_m: float) -> dict[str, list[dict]]:
    """{variant: its metric records} for the solve jobs `jobs` ({variant: solve job})."""
    from solver import load_vehicle
    from solver.studies.metrics import fleet_metrics
    from solver.vehicle.variants import build_variant

    groups: dict[tuple, list[str]] = {}
    for vid, job in jobs.items():
        groups.setdefault(tuple(job[k] for k in OPTION_KEYS), []).append(vid)
    loaded, out = {}, {}
    for key, vids in groups.items():
        vehicles = []
        for vid in vids:
            path = jobs[vid]["vehicle_file"]
            if path not in loaded:
                loaded[path] = load_vehicle(path)
            vehicles.append(build_variant(loaded[path], jobs[vid]["spec"]))
        records = fleet_metrics(vehicles, corners=corners, line_radius_m=line_radius_m,
                                gradient_radius_m=gradient_radius_m,
                                **dict(zip(OPTION_KEYS, key, strict=True)))
        out.update(zip(vids, records, strict=True))
    return {vid: out[vid] for vid in jobs}


def metric_table_index(rows: list[dict]) -> dict:
    """{(variant, quantity, corner): {'quantity', 'value' (float or None), 'unit'}}."""
    out = {}
    for r in rows:
        ok = str(r.get("valid")) == "True"
        out[(r["variant"], r["quantity"], r.get("corner") or "")] = {
            "quantity": r["quantity"], "unit": r["unit"],
            "value": data.num(r.get("value")) if ok else None}
    return out


def main(inputs, outputs, params) -> str:
    """inputs: vehicles, solver, code; outputs: table; params: jobs, plan."""
    plan = params.plan
    metrics = variants_metrics(params.jobs, plan["reference_corners"], plan["line_radius_m"],
                               plan["gradient_radius_m"])
    rows = [{"variant": vid, **m} for vid in sorted(metrics) for m in metrics[vid]]
    data.write_records(outputs.table, COLUMNS, rows)
    return f"{len(metrics)} variants, {len(rows)} metrics"
