"""results/tables/validation.csv: every published figure of SPEC section 4 beside ours."""

import csv
import math
from pathlib import Path

import studylib as lib
import yaml

sm = snakemake  # noqa: F821 (injected by Snakemake)
thesis = yaml.safe_load(Path(sm.input.thesis).read_text(encoding="utf-8"))
tables = {}
for name, path in sm.params.tables.items():
    with open(path, newline="", encoding="utf-8") as fh:
        tables[name] = list(csv.DictReader(fh))


def find(table, where):
    for row in tables.get(table, []):
        if all(str(row.get(k)) == str(v) for k, v in where.items()):
            return row
    return None


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return float("nan")
    return value


def sign_class(text):
    """Our sign or ratio-class cell; several classes at once read as 'mixed'."""
    return "mixed" if " / " in text else text


rows = []
for item in thesis["scalars"]:
    row = find(item["table"], item["where"])
    ours = number(row[item["column"]]) if row else float("nan")
    diff = ours - float(item["thesis"]) if math.isfinite(ours) else float("nan")
    rows.append([item["case"], item["thesis"], "" if not math.isfinite(ours) else ours,
                 item["unit"], "" if not math.isfinite(diff) else round(diff, 6)])

DIRECTIONS = (("torque", "torque"), ("tau0_line", "tau0 line"), ("ratio", "steering ratio"),
              ("xi_inf_line", "xi-infinity line"))
for item in thesis["effects"]:
    row = find(item["table"], item["where"])
    for key, label in DIRECTIONS:
        ours = row[key] if row else ""
        if ours in ("up", "down", "unchanged"):
            verdict = "agree" if ours == item[key] else "disagree"
        else:  # absent / mixed / not computed: no direction to compare
            verdict = f"n/a ({ours or 'not computed'})"
        rows.append([f"{item['source']} {item['name']}: {label}", item[key], ours,
                     "direction", verdict])

UNITS = {"R": ("R_min_m", "R_max_m", "m"), "V": ("V_min_kmh", "V_max_kmh", "km/h"),
         "roll": ("roll_min_deg", "roll_max_deg", "deg")}
for item in thesis["regions"]:
    vid = sm.params.regions.get(item["variant"])
    ours_rows = {}
    if vid:
        with open(f"results/tables/regions_{vid}.csv", newline="", encoding="utf-8") as fh:
            ours_rows = {r["name"]: r for r in csv.DictReader(fh)}
    for name, quantities in item["rows"].items():
        ours_row = ours_rows.get(name)
        quantities = dict(quantities)
        signs = quantities.pop("signs", None)
        if signs:
            found = ours_row and int(ours_row["count"]) > 0
            ours = " / ".join(sign_class(ours_row[c]) for c in ("steer", "torque", "ratio")) \
                if found else ""
            theirs = " / ".join(signs)
            verdict = ("agree" if ours == theirs else "disagree") if found else "n/a (absent)"
            rows.append([f"{item['source']} {item['name']}, {name}: signs of steer / torque / "
                         "ratio", theirs, ours, "sign", verdict])
        for q, (lo, hi) in quantities.items():
            col_lo, col_hi, unit = UNITS[q]
            for end, col, value in (("min", col_lo, lo), ("max", col_hi, hi)):
                ours = number(ours_row[col]) if ours_row else float("nan")
                ok = math.isfinite(ours)
                rows.append([f"{item['source']} {item['name']}, {name}: {q} {end}", value,
                             ours if ok else "", unit, round(ours - value, 6) if ok else ""])

lib.write_csv(sm.output.table, ["case", "thesis", "ours", "unit", "difference"], rows, digits=6)
lib.caption(sm.output.table, (
    "Published figures of LIN (2009) beside ours (SPEC section 4). difference = ours - thesis "
    "for numbers; 'agree' / 'disagree' for effect directions (rule: see the effect tables), "
    "'n/a' where our line is absent or moves both ways; "
    "blank = not computed (study disabled or line / region absent). Thesis speeds are km/h."))
lib.note(sm, f"{len(rows)} rows")
