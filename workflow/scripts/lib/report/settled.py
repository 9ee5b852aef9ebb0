"""Validation disagreements settled by computation (issue 24): three questions the causes of the
validation chapter used to leave open, each answered from the run's own tables by a stated
rule, so the report prints a finding or an open question, never an unchecked guess.

- `program_line_directions`: the line directions that disagree with the thesis, again under the
  thesis's own program (results/tables/reproduction.csv: the tau0 and delta0 line speeds at the
  line radii under both models). Does the program give the thesis's direction?
- `bank_roll_conventions`: every roll end of a banked-road region table (Table 5-9) as we
  measure it (from the road normal) and from the vertical (normal + bank). Which is nearer?
- `upper_roll_ends`: every upper roll end of the flat-road region tables (Tables 4-4, 4-6):
  does the region reach the table's envelope (its largest roll) in the thesis and in ours?

Each returns {"rows": [...], "settled": bool, ...}: the rows for a table and whether the rule
explains every row. Pure functions over the CSV rows (dicts of strings).
"""

from __future__ import annotations

import math

from ..studylib import line_direction
from . import data as rd

# validation quantity -> the line's prefix in reproduction.csv
LINE_OF = {"tau0_line": "tau0", "xi_inf_line": "delta0"}
# a region reaches its table's envelope when its upper roll end is within this of the table's
# largest: one step of the roll grid (0.5 deg), the resolution of both works' tables
ENVELOPE_STEP_DEG = 0.5


def _speeds(row: dict, line: str, who: str, radii) -> list[float]:
    out = []
    for r in radii:
        v = rd.num(row.get(f"{line}_{who}_R{r:g}_kmh"))
        out.append(math.nan if v is None else v)
    return out


def program_line_directions(validation_rows, reproduction_rows, base_of, radii) -> dict:
    """The disagreeing line-direction rows, each with the direction the thesis's program gives.
    base_of: variant id -> the id of the vehicle it varies (its base in the reproduction
    table). A row counts as explained when the program gives the thesis's direction."""
    repro = {r["variant"]: r for r in reproduction_rows}
    rows = []
    for v in validation_rows:
        if v["quantity"] not in LINE_OF or v["verdict"] != "disagree":
            continue
        var, base = repro.get(v["variant"]), repro.get(base_of.get(v["variant"], ""))
        if var is None or base is None:
            continue
        line = LINE_OF[v["quantity"]]
        program = line_direction(_speeds(base, line, "thesis_program", radii),
                                 _speeds(var, line, "thesis_program", radii))
        ours = line_direction(_speeds(base, line, "ours", radii), _speeds(var, line, "ours", radii))
        rows.append({"source": v["source"], "variant": v["variant"], "item": v["item"],
                     "line": v["quantity"], "thesis": v["thesis"], "ours": v["ours"],
                     "ours_recomputed": ours, "program": program,
                     "explained": program == v["thesis"],
                     "base_program": _speeds(base, line, "thesis_program", radii),
                     "variant_program": _speeds(var, line, "thesis_program", radii)})
    return {"rows": rows, "radii": list(radii),
            "settled": bool(rows) and all(r["explained"] for r in rows)}


def bank_roll_conventions(validation_rows, bank_of) -> dict:
    """Every roll end of the banked-road region tables with a number on both sides: ours (from
    the road normal), ours from the vertical (+ bank, docs: a roll phi from the normal of a road
    banked gamma toward the centre is phi + gamma from the vertical) and the nearer of the two.
    bank_of: variant id -> bank angle (deg), 0 for a flat road."""
    rows = []
    for v in validation_rows:
        bank = bank_of.get(v["variant"], 0.0)
        if not bank or v["quantity"] not in ("roll_min", "roll_max"):
            continue
        thesis, ours = rd.num(v["thesis"]), rd.num(v["ours"])
        if thesis is None or ours is None:
            continue
        vertical = ours + bank
        normal_gap, vertical_gap = abs(ours - thesis), abs(vertical - thesis)
        rows.append({"source": v["source"], "variant": v["variant"], "item": v["item"],
                     "quantity": v["quantity"], "bank": bank, "thesis": thesis,
                     "normal": ours, "vertical": vertical, "normal_gap": normal_gap,
                     "vertical_gap": vertical_gap,
                     "nearer": "normal" if normal_gap <= vertical_gap else "vertical"})
    n_normal = sum(r["nearer"] == "normal" for r in rows)
    # the upper ends on the envelope in both works (each table's largest roll, within a grid
    # step; a shift of convention moves all of ours alike): there no region boundary decides
    # the end, only the convention and the envelope do
    top, top_thesis = {}, {}
    for r in rows:
        top[r["variant"]] = max(top.get(r["variant"], -math.inf), r["normal"])
        top_thesis[r["variant"]] = max(top_thesis.get(r["variant"], -math.inf), r["thesis"])
    envelope = [r for r in rows if r["quantity"] == "roll_max"
                and r["normal"] >= top[r["variant"]] - ENVELOPE_STEP_DEG
                and r["thesis"] >= top_thesis[r["variant"]] - ENVELOPE_STEP_DEG]
    conventions = {r["nearer"] for r in envelope}
    one = conventions.pop() if len(conventions) == 1 else None
    return {"rows": rows, "n_normal": n_normal, "n_vertical": len(rows) - n_normal,
            "n_envelope": len(envelope), "convention": one, "settled": one is not None,
            "envelope_gap_max": max((r[f"{one}_gap"] for r in envelope), default=None)
            if one else None,
            "envelope_other_gap_min": min(
                (r["vertical_gap" if one == "normal" else "normal_gap"] for r in envelope),
                default=None) if one else None}


def upper_roll_ends(validation_rows, sources=("Table 4-4", "Table 4-6")) -> dict:
    """Every upper roll end of the flat-road region tables: the region reaches the table's
    envelope (its largest roll end, within ENVELOPE_STEP_DEG) in the thesis and in ours, or not.
    Where both reach it, the gap is the envelopes' (phi10 at large radius); where only ours does,
    the region's upper boundary line (tau0 for region I) runs to the envelope here but ends
    below it in the thesis."""
    by_table: dict[tuple, list] = {}
    for v in validation_rows:
        if v["source"] in sources and v["quantity"] == "roll_max":
            thesis, ours = rd.num(v["thesis"]), rd.num(v["ours"])
            if thesis is not None and ours is not None:
                by_table.setdefault((v["source"], v["variant"]), []).append((v, thesis, ours))
    rows = []
    for (source, variant), items in sorted(by_table.items()):
        top_thesis = max(t for _, t, _ in items)
        top_ours = max(o for _, _, o in items)
        for v, thesis, ours in items:
            reach_t = thesis >= top_thesis - ENVELOPE_STEP_DEG
            reach_o = ours >= top_ours - ENVELOPE_STEP_DEG
            kind = ("envelope" if reach_t and reach_o else
                    "boundary" if reach_o else "ours below" if reach_t else "both below")
            rows.append({"source": source, "variant": variant, "item": v["item"],
                         "thesis": thesis, "ours": ours, "top_thesis": top_thesis,
                         "top_ours": top_ours, "kind": kind,
                         "gap": ours - thesis, "envelope_gap": top_ours - top_thesis})
    # explained: an envelope row differs by no more than the envelopes do (plus a grid step);
    # a boundary row is the region's line, the cause of the tau0 line's position
    for r in rows:
        r["explained"] = (r["kind"] == "boundary" or
                          (r["kind"] == "envelope"
                           and abs(r["gap"]) <= abs(r["envelope_gap"]) + ENVELOPE_STEP_DEG))
    return {"rows": rows, "settled": bool(rows) and all(r["explained"] for r in rows),
            "n_envelope": sum(r["kind"] == "envelope" for r in rows),
            "n_boundary": sum(r["kind"] == "boundary" for r in rows)}


def _unexplained(part: dict) -> tuple[list[dict], str]:
    """The rows a rule leaves unexplained and the first four named for a sentence."""
    left = [r for r in part["rows"] if not r["explained"]]
    cases = ", ".join(f"{r['source']} {r['item']}" for r in left[:4])
    return left, cases + (" and more" if len(left) > 4 else "")


def open_questions(settled: dict) -> list[str]:
    """What the three computations leave open, each with what would settle it."""
    out = []
    left, cases = _unexplained(settled["lines"])
    if left:
        out.append(f"{len(left)} of {len(settled['lines']['rows'])} line directions that "
                   f"disagree with the thesis do not take the thesis's direction under the "
                   f"thesis's program either ({cases}); the thesis's line speeds at fixed radii "
                   f"(its tables give only the ranges of its regions) would settle them.")
    bank = settled["bank"]
    if bank["rows"] and not bank["settled"]:
        out.append("The upper roll ends on the envelope of the banked-road table point to "
                   "neither roll convention; the thesis's definition of roll on a banked road "
                   "would settle it.")
    left, cases = _unexplained(settled["upper"])
    if left:
        out.append(f"{len(left)} upper roll ends of the flat-road region tables differ by more "
                   f"than their envelopes do ({cases}); the thesis's states along its region "
                   f"boundaries would settle them.")
    return out
