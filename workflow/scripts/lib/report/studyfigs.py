"""The study figures of the plan, one per job: each leads with the study's answer (differences
from the base on one diverging scale per study, the tornado, the dashboard), the line
overlays second; plus the posture speeds, the bank sweep, the torque breakdown and the
validation pictures. Everything is read from results/ as structured data."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from solver.io import read_table

from . import compare_grids, legibility, metric_charts, rv_plane, scales, validation_charts
from . import data as rd
from .metrics_table import metric_table_index

# The differences each comparison study shows; each is drawn on the report's one colour range
# of its quantity (scales: the plan's `scales`, from config report.scales, else the defaults).
DIFF_COLUMNS = [
    {"key": "d_tau", "field": "steering_torque", "label": scales.LABELS["d_tau"]},
    {"key": "d_inv_xi", "field": "inv_ratio", "label": scales.LABELS["d_inv_xi"]},
]
def _with_inverse_ratio(m: rd.MapView) -> rd.MapView:
    if "inv_ratio" in m:
        return m
    with np.errstate(divide="ignore"):
        r = np.asarray(m["steering_ratio"], dtype=float)
        return m.with_fields(inv_ratio=np.where(np.isinf(r), 0.0, 1.0 / r))


def _load(results: Path, vid: str):
    return _with_inverse_ratio(rd.load_map(results, vid))


def _differences(results: Path, pairs: list[tuple[str, str]]) -> list[dict]:
    out = []
    for vid, base in pairs:
        bm, vm = _load(results, base), _load(results, vid)
        entry = {}
        for col in DIFF_COLUMNS:
            R, V, D = rd.difference_on_base(bm, vm, col["field"])
            entry.update(R=R, V=V, **{col["key"]: D})
        out.append(entry)
    return out


def _phi10(results, vid):
    v = rd.load_lines(results, vid).get("phi10_deg")
    return None if v is None else float(v)


def _dphi10_text(results, vid, base):
    a, b = _phi10(results, vid), _phi10(results, base)
    return "Δφ10 –" if a is None or b is None else f"Δφ10 {a - b:+.1f}°"


def _label(plan, vid):
    mark = " (approx.)" if vid in plan["approximate"] else ""
    return plan["labels"].get(vid, vid) + mark


def perturb_diff(results, plan, spec, tables):
    pairs, meta = [], []
    ncols = 5   # five a row: four rows of the twenty thesis perturbations
    for e in plan["perturbations"]:
        for x in e["variants"]:
            k = len(pairs)
            pairs.append((x["id"], e["base"]))
            meta.append({"row": k // ncols, "col": k % ncols,
                         "title": f"{e['parameter']} ×{x['factor']:g}, "
                                  f"{_dphi10_text(results, x['id'], e['base'])}"})
    entries = _differences(results, pairs)
    cols = DIFF_COLUMNS[:1]   # Δτ: the 1/ξ changes are in the tornado and tables
    panels = [dict(m, **e) for m, e in zip(meta, entries, strict=True)]
    base = plan["perturbations"][0]["base"]
    return compare_grids.diff_grid_figure(
        panels, -(-len(panels) // ncols), ncols, cols,
        f"{_label(plan, base)}: steering-torque change from the base, same (R_c, V)",
        width=rv_plane.FULL_IN, scale_set=plan.get("scales"))


def perturb_lines(results, plan, spec, tables):
    panels = []
    for e in plan["perturbations"]:
        for x in e["variants"]:
            panels.append({"title": f"{e['parameter']} ×{x['factor']:g}",
                           "base": rd.load_lines(results, e["base"]),
                           "variant": rd.load_lines(results, x["id"])})
    # five a row, as the differences (at least a parameter's factors a row)
    ncols = max(5, max(len(e["variants"]) for e in plan["perturbations"]))
    ncols = min(ncols, len(panels))
    return compare_grids.lines_grid_figure(panels, ncols, "Characteristic lines, scaled against "
                                      "the base (black)", width=rv_plane.FULL_IN)


def _study_ids(plan, spec):
    """The study's own variants (not the bases) in plan order."""
    return plan[spec["own_list"]]


def diff(results, plan, spec, tables):
    ids = _study_ids(plan, spec)
    pairs = [(v, plan["bases"][v]) for v in ids]
    entries = _differences(results, pairs)
    cols = DIFF_COLUMNS
    ncols = 2 if len(ids) > 1 else 1
    panels = [dict(e, row=i // ncols, col=i % ncols,
                   title=f"{_short(plan, v)}, {_dphi10_text(results, v, plan['bases'][v])}")
              for i, (v, e) in enumerate(zip(ids, entries, strict=True))]
    return compare_grids.diff_grid_figure(
        panels, -(-len(ids) // ncols), ncols, cols,
        f"Change from {_label(plan, plan['bases'][ids[0]])} at the same (R_c, V)",
        width=rv_plane.FULL_IN, scale_set=plan.get("scales"))


def _short(plan, vid):
    """A variant's label without its vehicle's name in front (the figure title has it)."""
    label, base = _label(plan, vid), plan["labels"].get(plan["bases"].get(vid) or "", "")
    for sep in (": ", ", "):
        if base and label.startswith(base + sep):
            return label[len(base) + len(sep):]
    return label


def overlay(results, plan, spec, tables):
    ids = _study_ids(plan, spec)
    panels = [{"title": _short(plan, v), "base": rd.load_lines(results, plan["bases"][v]),
               "variant": rd.load_lines(results, v)} for v in ids]
    return compare_grids.lines_grid_figure(panels, min(2, len(ids)),
                                      f"Characteristic lines against "
                                      f"{_label(plan, plan['bases'][ids[0]])} (black)")


def tornado(results, plan, spec, tables):
    index = metric_table_index(tables["metrics"])
    panels, missing = [], []
    for m in plan["tornado_metrics"]:
        rows = []
        for e in plan["perturbations"]:
            lows = [x for x in e["variants"] if x["factor"] < 1]
            highs = [x for x in e["variants"] if x["factor"] > 1]
            # the factor furthest from 1 on each side (the thesis's x0.8 / x1.2 unless extra
            # factors widen it)
            rows.append({"parameter": e["parameter"],
                         "low": _change(index, e["base"], lows[0]["id"] if lows else None,
                                        m["name"]),
                         "high": _change(index, e["base"], highs[-1]["id"] if highs else None,
                                         m["name"]),
                         "label": f"{e['parameter']} ×{lows[0]['factor']:g}/"
                                  f"{highs[-1]['factor']:g}" if lows and highs
                         else e["parameter"]})
        unit = f" ({m['unit']})" if m["unit"] else ""
        if any(r["low"] is not None or r["high"] is not None for r in rows):
            # short (a narrow panel's label reached past the figure's edge): the title says
            # what Δ is
            panels.append({"title": m["title"], "xlabel": f"Δ{unit or ' (–)'}",
                           "rows": rows})
        else:
            missing.append(m["title"])
    title = "Perturbed parameters ranked by their effect: Δ, the change from the base"
    if missing:  # said in the figure, not silently left out
        title += f"\nnot shown (base or every variant beyond the envelope): {', '.join(missing)}"
    return metric_charts.tornado_figure(panels, title)


def _change(index, base, vid, metric):
    b, m = index.get((base, metric)), index.get((vid, metric)) if vid else None
    if b is None or m is None or b["value"] is None or m["value"] is None:
        return None
    return m["value"] - b["value"]


def dashboard(results, plan, spec, tables):
    index = metric_table_index(tables["metrics"])
    vehicles = [{"name": _label(plan, e["base"] or e["empty"]), "ids": (e["base"], e["empty"]),
                 "approximate": tuple(i in plan["approximate"] for i in (e["base"],
                                                                          e["empty"]))}
                for e in plan["vehicles"]]
    intervals = uncertainty_index(tables.get("uncertainty") or [])
    metrics = []
    for m in plan["dashboard_metrics"]:
        values = [tuple(_value(index, i, m["name"]) if i else None for i in v["ids"])
                  for v in vehicles]
        # the 5-95 % interval of the vehicle with its rider (the uncertainty study)
        bars = [intervals.get((v["ids"][0], m["name"])) for v in vehicles]
        metrics.append({"title": m["title"], "unit": m["unit"], "values": values,
                        "intervals": bars})
    return metric_charts.dashboard_figure(vehicles, metrics, "Vehicle dashboard")


def uncertainty_index(rows) -> dict:
    """{(variant, metric): (low, high)} of results/uncertainty rows with both ends."""
    out = {}
    for r in rows:
        low, high = rd.num(r.get("low")), rd.num(r.get("high"))
        if low is not None and high is not None:
            out[(r["variant"], r["metric"])] = (low, high)
    return out


def _value(index, vid, metric):
    m = index.get((vid, metric))
    return None if m is None else m["value"]


def posture_speed(results, plan, spec, tables):
    rows = tables["posture"]
    labels = [r.get("label") or r["variant"] for r in rows]
    vals = [rd.num(r.get("check_V_kmh")) if r.get("check_valid") == "True" else None
            for r in rows]
    published = {r["variant"]: rd.num(r["thesis"]) for r in tables["validation"]
                 if r["study"] == "posture" and r["quantity"] == "speed"}
    thesis = [published.get(r["variant"]) for r in rows]
    check = plan["posture_check"]   # the validated config's (schema default filled in)
    return metric_charts.bars_figure(
        labels, vals, "Speed V (km/h)",
        f"Speed at R = {check['radius_m']:g} m, φ = {check['roll_deg']:g}° "
        "by rider posture", ref=thesis if any(v is not None for v in thesis) else None,
        label="this model", ref_label="thesis (Fig 5-15)")


def bank_sweep(results, plan, spec, tables):
    rows = sorted(tables["camber"], key=lambda r: rd.num(r.get("bank_deg")) or 0.0)
    xs = [rd.num(r.get("bank_deg")) for r in rows]
    speeds = {}
    for radius in plan["line_radii_m"]:
        for line, name in (("tau0", "τ0"), ("xi_inf", "ξ∞ = δ0")):
            speeds[f"{name} at R = {radius:g} m"] = [rd.num(r.get(f"{line}_V_R{radius:g}_kmh"))
                                                    for r in rows]
    return metric_charts.sweep_figure(
        xs, [("φ10 (deg)", {"φ10": [rd.num(r.get("phi10_deg")) for r in rows]}),
             ("Speed of the line (km/h)", speeds)],
        "Road bank angle (deg, > 0 toward the centre)", "Road camber sweep")


def torque_parts(results, plan, spec, tables):
    vid = plan["torque_variant"]
    m = rd.load_map(results, vid)
    blocks = [rd.torque_parts_vs_speed(m, r) for r in plan["torque_radii_m"]]
    return metric_charts.torque_parts_figure(blocks, f"{_label(plan, vid)}: the seven "
                                             "steering-torque parts")


UNIT_TITLES = {"deg": "angles", "km/h": "speeds", "m": "radii"}


def parity(results, plan, spec, tables):
    from .validation import TOLERANCE

    groups = {}
    for r in tables["validation"]:
        th, ours = rd.num(r["thesis"]), rd.num(r["ours"])
        if r["unit"] not in UNIT_TITLES or th is None or ours is None:
            continue
        groups.setdefault(r["unit"], []).append(
            {"thesis": th, "ours": ours, "over": r["verdict"] == "over",
             "label": f"{r['source'].replace('Table ', 'T')} {r['item']} "
                      f"{r['quantity'].replace('_', ' ')}" if r["item"] else r["case"]})
    out = [{"unit": u, "title": UNIT_TITLES[u], "points": pts}
           for u, pts in sorted(groups.items(), key=lambda kv: list(UNIT_TITLES).index(kv[0]))]
    if not out:
        out = [{"unit": "–", "title": "no published number", "points": []}]
    return validation_charts.parity_figure(out, TOLERANCE, "Published values against this model")


AGREEMENT_COLUMNS = [("torque", "torque"), ("tau0_line", "τ0 line"), ("ratio", "ratio"),
                     ("xi_inf_line", "ξ∞ line")]
ARROW = {"up": "↑", "down": "↓", "unchanged": "=", "mixed": "↕", "absent": "–", "": "·"}


def agreement(results, plan, spec, tables):
    rows, cells = [], {}
    keys = [k for k, _ in AGREEMENT_COLUMNS]
    for r in tables["validation"]:
        if r["unit"] != "direction":
            continue
        name = f"{r['source'].replace('Table ', 'T')}: {r['item']}"   # T4-7: Table 4-7
        if name not in rows:
            rows.append(name)
        cells[(rows.index(name), keys.index(r["quantity"]))] = {
            "verdict": r["verdict"],
            "text": f"{ARROW.get(r['ours'], r['ours'])}/{ARROW.get(r['thesis'], '')}"}
    if not rows:
        rows = ["no effect direction published"]
    return validation_charts.agreement_figure(rows, [c for _, c in AGREEMENT_COLUMNS], cells,
                                              "Effect directions: ours / thesis "
                                              "(T4-7: the thesis's Table 4-7)")


MAKERS = {"perturb_diff": perturb_diff, "perturb_lines": perturb_lines, "diff": diff,
          "overlay": overlay, "tornado": tornado, "dashboard": dashboard,
          "posture_speed": posture_speed, "bank_sweep": bank_sweep,
          "torque_parts": torque_parts, "parity": parity, "agreement": agreement}


# the <figure> id of a study figure in the templates, where it is not fig-<key with dashes>
FIGURE_IDS = {"validation_parity": "fig-parity", "validation_matrix": "fig-agreement"}


def figure_id(spec: dict) -> str:
    return FIGURE_IDS.get(spec["key"]) or "fig-" + spec["key"].replace("_", "-")


def draw(results: Path, plan: dict, spec: dict, tables: dict, out: Path) -> None:
    rv_plane.configure(plan)
    legibility.save(out, MAKERS[spec["type"]](results, plan, spec, tables), figure_id(spec))


def main(inputs, outputs, params) -> str:
    """The study figures of one group (plan.figure_groups): params.plans (plan.figure_job of
    each, in the order of outputs.figures), params.tables (name -> csv, the group's)."""
    tables = {name: read_table(path) for name, path in dict(params.tables).items()}
    for plan, out in zip(params.plans, outputs.figures, strict=True):
        draw(Path(params.results), plan, plan["figure"], tables, Path(out))
    return ", ".join(str(out) for out in outputs.figures)
