"""results/tables/validation.csv: every published value of docs/MODEL.md §12 beside ours, one row
per (source, study, variant, item, quantity) with numbers kept as numbers.

Columns: source (thesis table / section), study (our study table), variant (our variant id),
item (effect case or region / line name; empty for single values), quantity, unit, thesis,
ours, difference (ours - thesis, numbers only), relative (|ours - thesis| / max of both),
verdict (ok / over / agree / disagree / missing) and case (display text of the row, never
parsed back). Numeric rows are 'over' when relative > TOLERANCE.
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

from solver.io import read_table, write_json

from . import data

TOLERANCE = 0.05
COLUMNS = ["source", "study", "variant", "item", "quantity", "unit", "thesis", "ours",
           "difference", "relative", "verdict", "case"]
DIRECTIONS = (("torque", "steering torque"), ("tau0_line", "τ0 line"),
              ("ratio", "steering ratio"), ("xi_inf_line", "ξ∞ line"))
RANGES = {"R": ("R_min_m", "R_max_m", "m"), "V": ("V_min_kmh", "V_max_kmh", "km/h"),
          "roll": ("roll_min_deg", "roll_max_deg", "deg")}
SIGN_COLUMNS = ("steer", "torque", "ratio")
COLUMN_NOTES = {
    "source": "thesis table, figure or section of the published value",
    "study": "our study table the row is read from ('regions': a region table)",
    "variant": "our variant id",
    "item": "effect case or region / line name; empty for single values",
    "quantity": "phi10, speed, a direction (torque, tau0_line, ratio, xi_inf_line), signs, "
                "or a range end (R_min ... roll_max)",
    "difference": "ours - thesis (numbers only)",
    "relative": "|ours - thesis| / max(|ours|, |thesis|)",
    "verdict": f"ok / over (relative > {TOLERANCE:g}) for numbers; agree / disagree for "
               "directions and signs (rule: see the effect tables); missing where our line "
               "or region is absent, moves both ways, or the study is not run",
    "case": "display text of the row (never parsed)",
}


def _find(rows: list[dict], where: dict) -> dict | None:
    for row in rows:
        if all(str(row.get(k)) == str(v) for k, v in where.items()):
            return row
    return None


def numeric_verdict(thesis: float, ours: float | None) -> tuple[float | None, float | None, str]:
    """(difference, relative, verdict) of one published number against ours."""
    if ours is None or not math.isfinite(ours):
        return None, None, "missing"
    denom = max(abs(thesis), abs(ours))
    rel = 0.0 if denom == 0 else abs(ours - thesis) / denom
    return round(ours - thesis, 6), round(rel, 6), ("over" if rel > TOLERANCE else "ok")


def _row(**kw) -> dict:
    out = dict.fromkeys(COLUMNS, None)
    out.update(kw)
    return out


def _sign_class(text: str) -> str:
    """Our sign or ratio-class cell; several classes at once read as 'mixed'."""
    return "mixed" if " / " in text else text


def build_rows(thesis: dict, tables: dict[str, list[dict]],
               regions: dict[str, tuple[str, list[dict]]]) -> list[dict]:
    """`tables`: study name -> rows; `regions`: thesis variant key -> (variant id, rows)."""
    rows = []
    for it in thesis["scalars"]:
        found = _find(tables.get(it["table"], []), it["where"])
        ours = data.num(found.get(it["column"])) if found else None
        diff, rel, verdict = numeric_verdict(float(it["thesis"]), ours)
        rows.append(_row(source=it["source"], study=it["table"],
                         variant=found["variant"] if found else "", item="",
                         quantity=it["quantity"], unit=it["unit"], thesis=float(it["thesis"]),
                         ours=ours, difference=diff, relative=rel, verdict=verdict,
                         case=it["case"]))
    for it in thesis["effects"]:
        found = _find(tables.get(it["table"], []), it["where"])
        for key, text in DIRECTIONS:
            ours = found.get(key, "") if found else ""
            if ours in ("up", "down", "unchanged"):
                verdict = "agree" if ours == it[key] else "disagree"
            else:  # absent / mixed / not computed: no direction to compare
                verdict = "missing"
            rows.append(_row(source=it["source"], study=it["table"],
                             variant=found["variant"] if found else "", item=it["name"],
                             quantity=key, unit="direction", thesis=it[key], ours=ours or "",
                             verdict=verdict, case=f"{it['name']}: {text}"))
    for it in thesis["regions"]:
        vid, ours_rows = regions.get(it["variant"], ("", []))
        by_name = {r["name"]: r for r in ours_rows}
        for name, quantities in it["rows"].items():
            ours_row = by_name.get(name)
            found = bool(ours_row) and int(float(ours_row.get("count") or 0)) > 0
            quantities = dict(quantities)
            signs = quantities.pop("signs", None)
            if signs:
                ours = " / ".join(_sign_class(ours_row[c]) for c in SIGN_COLUMNS) if found \
                    else ""
                theirs = " / ".join(signs)
                rows.append(_row(source=it["source"], study="regions", variant=vid, item=name,
                                 quantity="signs", unit="sign", thesis=theirs, ours=ours,
                                 verdict=("agree" if ours == theirs else "disagree") if found
                                 else "missing",
                                 case=f"{it['name']}, {name}: signs of δ / τ / ξ"))
            for q, (lo, hi) in quantities.items():
                col_lo, col_hi, unit = RANGES[q]
                for end, col, value in (("min", col_lo, lo), ("max", col_hi, hi)):
                    ours = data.num(ours_row.get(col)) if found else None
                    diff, rel, verdict = numeric_verdict(float(value), ours)
                    rows.append(_row(source=it["source"], study="regions", variant=vid,
                                     item=name, quantity=f"{q}_{end}", unit=unit,
                                     thesis=float(value), ours=ours, difference=diff,
                                     relative=rel, verdict=verdict,
                                     case=f"{it['name']}, {name}: {q} {end}"))
    return rows


def comparison_rows(comparison: dict, maps, lines) -> list[dict]:
    """The vehicle-comparison rows of the variants the thesis names, by the comparison table's
    own builder (study_tables.comparison) from their maps and lines: the same values as
    comparison.csv, at full precision."""
    from types import SimpleNamespace

    from .. import study_tables, studylib

    ids = [r["id"] for r in comparison["rows"]]
    cols, rows, _ = study_tables.comparison(
        {"rows": comparison["rows"]}, studylib.load(ids, maps, lines),
        SimpleNamespace(radii=comparison["radii"], line_radii=comparison["line_radii"]), None)
    return [dict(zip(cols, row, strict=True)) for row in rows]


def main(inputs, outputs, params) -> str:
    thesis = yaml.safe_load(Path(inputs.thesis).read_text(encoding="utf-8"))
    tables = {name: read_table(path) for name, path in params.tables.items()}
    if params.comparison is not None:
        tables["comparison"] = comparison_rows(params.comparison, inputs.comparison_maps,
                                               inputs.comparison_lines)
    files = {Path(p).name: p for p in inputs.regions}
    regions = {key: (vid, read_table(files[f"regions_{vid}.csv"]))
               for key, vid in params.regions.items()}
    rows = build_rows(thesis, tables, regions)
    data.write_records(outputs.table, COLUMNS, rows)
    write_json(Path(outputs.table).with_suffix(".meta.json"), {
        "caption": "Published figures of LIN (2009) beside ours (thesis chapters 4-5), one row per "
                   "published value. Thesis speeds are km/h.",
        "columns": COLUMN_NOTES})
    return f"{outputs.table}: {len(rows)} rows"
