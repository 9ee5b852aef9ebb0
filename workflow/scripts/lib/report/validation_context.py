"""The data of the validation chapter: every value the thesis publishes beside ours
(results/tables/validation.csv, joined by structured keys, never by text), each flagged row's
cause (reports/validation_notes.yaml), the questions settled by computation (settled.py), the
model options, the thesis's own program, the calibration targets and point Q. Functions of the
report's Context (context.py), which holds the run's tables."""

from __future__ import annotations

import fnmatch

from solver.io import read_json

from . import data as rd
from . import settled
from .validation import TOLERANCE


def cause(notes: dict, row: dict) -> dict:
    """The explanation of one flagged validation row: the first cause in
    reports/validation_notes.yaml one of whose selectors matches the row's structured
    fields (shell-style globs per field), else the default."""
    for c in notes.get("causes") or []:
        for sel in c.get("match") or []:
            if all(fnmatch.fnmatchcase(str(row.get(k) or ""), str(v))
                   for k, v in sel.items()):
                return c
    return notes.get("default") or {"cause": "Not explained", "text": "",
                                    "open": "This disagreement is not explained."}


def chapter(c) -> dict:
    """The data of the validation chapter: every published value beside ours, the flagged rows
    grouped by cause, the settled questions, the model options, the thesis's own program, the
    calibration targets, point Q and the exact limits."""
    rows = []
    for r in c.validation_rows:
        flag = r["verdict"] in ("over", "disagree", "missing")
        row = dict(r, thesis_value=rd.num(r["thesis"]), ours_value=rd.num(r["ours"]),
                   difference=rd.num(r["difference"]), relative=rd.num(r["relative"]),
                   flag=flag, label=c.label(r["variant"]) if r["variant"] else "")
        if flag:
            why = cause(c.notes, row)
            row.update(cause=why["cause"], note=why["text"], open=why.get("open", ""))
        rows.append(row)
    groups: dict[str, dict] = {}
    for r in rows:
        if r["flag"]:
            g = groups.setdefault(r["cause"], {"cause": r["cause"], "note": r["note"],
                                               "open": r["open"], "rows": [], "cases": {}})
            g["rows"].append(r)
            # one entry per published case (source, variant, item): its flagged
            # quantities listed together, so a region's six range ends take one line
            key = (r["source"], r["variant"], r["item"] or r["quantity"])
            case = g["cases"].setdefault(key, {"source": r["source"], "label": r["label"],
                                               "item": r["item"], "case": r["case"],
                                               "quantities": [], "verdicts": []})
            case["quantities"].append(r["quantity"])
            if r["verdict"] not in case["verdicts"]:
                case["verdicts"].append(r["verdict"])
    for g in groups.values():
        g["cases"] = list(g["cases"].values())
    counts = {s: sum(1 for r in rows if r["verdict"] == s)
              for s in ("ok", "over", "agree", "disagree", "missing")}
    for unit in ("direction", "sign"):
        counts[f"{unit}_agree"] = sum(1 for r in rows
                                      if r["unit"] == unit and r["verdict"] == "agree")
        counts[f"{unit}_n"] = sum(1 for r in rows if r["unit"] == unit
                                  and r["verdict"] in ("agree", "disagree"))
    options = []
    for r in c.table("options"):
        vid = r["variant"]
        if vid not in c.plan["options"]:
            continue
        options.append(dict(c.effect(r, c.label(vid)), id=vid,
                            vehicle=r.get("vehicle"), regions=c.regions(vid),
                            geometry=r.get("geometry"), equations=r.get("equations")))
    repro = []
    for r in c.table("reproduction"):
        a, b = rd.num(r.get("phi10_ours_deg")), rd.num(r.get("phi10_thesis_program_deg"))
        repro.append({"label": c.label(r["variant"]), "phi10": a, "phi10_prog": b,
                      "dphi10": b - a if a is not None and b is not None else None,
                      "speed": rd.num(r.get("speed_ours_kmh")),
                      "speed_prog": rd.num(r.get("speed_thesis_program_kmh"))})
    meta = (read_json(c.tables["reproduction"].with_suffix(".meta.json"))
            if "reproduction" in c.tables else {})
    found = settled_questions(c)
    limits = c.table("limits")
    return {"calibration": calibration(c), "q_placement": q_placement(c),
            "rows": rows, "counts": counts, "n_flag": sum(r["flag"] for r in rows),
            "tolerance": TOLERANCE, "explanations": list(groups.values()),
            "repro": repro, "repro_n0": rd.num(meta.get("N0_thesis_program_N")),
            "settled": found, "settled_open": settled.open_questions(found),
            "repro_check": (meta.get("calibration") or {}).get("speed_check") or {},
            "options": options, "options_diff_img": c.study_figure("options_diff"),
            "options_lines_img": c.study_figure("options_lines"),
            "parity_img": c.study_figure("validation_parity"),
            "matrix_img": c.study_figure("validation_matrix"),
            "limits": limits, "limit_cols": list(limits[0].keys()) if limits else []}


def settled_questions(c) -> dict:
    """The three validation questions settled by computation (lib/report/settled.py)."""
    base_of = {v["id"]: v["vehicle"] for v in c.manifest}
    bank_of = {v["id"]: float(v.get("bank_deg") or 0.0) for v in c.manifest}
    return {"lines": settled.program_line_directions(
                c.validation_rows, c.table("reproduction"), base_of,
                c.plan["line_radii_m"]),
            "bank": settled.bank_roll_conventions(c.validation_rows, bank_of),
            "upper": settled.upper_roll_ends(c.validation_rows)}


def calibration(c) -> dict | None:
    """results/tables/calibration.csv: N0 under each printed calibration target and the
    phi10 of every published variant under it (issue 15 item 2)."""
    rows = c.table("calibration")
    if not rows:
        return None
    targets = []
    for r in rows:
        t = (r["target_case"], r["target_source"], rd.num(r["target_phi10_deg"]),
             rd.num(r["N0_N"]))
        if t not in targets:
            targets.append(t)
    variants: dict[str, dict] = {}
    for r in rows:
        v = variants.setdefault(r["variant"], {
            "variant": r["variant"], "label": c.label(r["variant"]),
            "thesis": rd.num(r["thesis_phi10_deg"]), "source": r["thesis_source"],
            "thesis_alt": rd.num(r["thesis_phi10_alt_deg"]),
            "alt_source": r["thesis_alt_source"], "phi10": []})
        v["phi10"].append(rd.num(r["phi10_deg"]))
    shifts = [rd.num(r["phi10_shift_deg"]) for r in rows
              if len(targets) > 1 and r["target_case"] == targets[1][0]
              and rd.num(r["phi10_shift_deg"]) is not None]
    return {"targets": [{"case": c, "source": s, "phi10": p, "N0": n}
                        for c, s, p, n in targets],
            "variants": list(variants.values()),
            "shift": [min(shifts), max(shifts)] if shifts else None}


def q_placement(c) -> list[dict]:
    """results/tables/q_placement.csv: the GTR / Venox steering torque with Q on the axis
    and at the tabled b_q (issue 15 item 3)."""
    out = []
    for r in c.table("q_placement"):
        out.append({"vehicle": r["vehicle"], "label": c.label(r["vehicle"]),
                    "offset_mm": rd.num(r["q_axis_offset_mm"]), "corner": r["corner"],
                    "valid": r.get("valid") == "True",
                    **{k: rd.num(r.get(k)) for k in (
                        "tau_default_q_axis_Nm", "tau_default_q_tabled_Nm",
                        "tau_program_q_axis_Nm", "tau_program_q_tabled_Nm",
                        "q_effect_default_Nm", "q_effect_program_Nm", "gap_Nm",
                        "q_share_of_gap")}})
    return out
