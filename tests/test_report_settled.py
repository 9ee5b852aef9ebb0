"""The validation questions settled by computation (lib/report/settled.py, issue 24): each rule on
rows made to pass it and rows made to fail it."""

from __future__ import annotations

import pytest
from lib.report import settled


def vrow(**kw):
    base = {"source": "Table 4-7", "variant": "gk-p", "item": "p x1.2", "quantity": "tau0_line",
            "unit": "direction", "thesis": "down", "ours": "up", "verdict": "disagree"}
    return {**base, **kw}


def repro(variant, tau, delta, who="thesis_program", radii=(50, 150)):
    row = {"variant": variant}
    for line, speeds in (("tau0", tau), ("delta0", delta)):
        for r, v in zip(radii, speeds, strict=True):
            row[f"{line}_{who}_R{r:g}_kmh"] = str(v)
            row[f"{line}_ours_R{r:g}_kmh"] = "1"   # ours: not read for the program's verdict
    return row


def test_the_program_direction_explains_a_disagreement_only_when_it_is_the_thesiss():
    rows = [vrow(), vrow(quantity="xi_inf_line", thesis="up"),
            vrow(quantity="tau0_line", verdict="agree", variant="gk-other")]
    table = [repro("gk", (20, 21), (40, 41)), repro("gk-p", (19, 20), (39, 40))]
    out = settled.program_line_directions(rows, table, {"gk-p": "gk"}, [50, 150])
    # only the disagreeing rows; tau0 goes down under the program (the thesis's), delta0 down
    # too (the thesis says up)
    assert [(r["line"], r["program"], r["explained"]) for r in out["rows"]] == [
        ("tau0_line", "down", True), ("xi_inf_line", "down", False)]
    assert not out["settled"]
    assert settled.open_questions({"lines": out, "bank": {"rows": []},
                                   "upper": {"rows": []}})[0].startswith("1 of 2 ")


def test_a_line_missing_at_a_radius_has_no_program_direction():
    out = settled.program_line_directions(
        [vrow()], [repro("gk", (20, ""), (40, 41)), repro("gk-p", (19, 20), (39, 40))],
        {"gk-p": "gk"}, [50, 150])
    assert out["rows"][0]["program"] == "absent" and not out["rows"][0]["explained"]


def bank_row(item, quantity, thesis, ours, variant="gk-bank10"):
    return vrow(source="Table 5-9", variant=variant, item=item, quantity=quantity, unit="deg",
                thesis=str(thesis), ours=str(ours), verdict="over")


def test_the_upper_ends_on_the_envelope_decide_the_roll_convention():
    rows = [bank_row("II", "roll_max", 24, 24), bank_row("III", "roll_max", 24, 23.8),
            bank_row("I", "roll_max", 16, 23.6), bank_row("I", "roll_min", 1.5, -4),
            bank_row("flat", "roll_max", 24, 24, variant="gk")]      # a flat road: not compared
    out = settled.bank_roll_conventions(rows, {"gk-bank10": 10.0, "gk": 0.0})
    # region I reaches our envelope but not the thesis's (its tau0 line ends it there): left out
    assert len(out["rows"]) == 4 and out["n_envelope"] == 2
    assert out["settled"] and out["convention"] == "normal"
    assert out["envelope_gap_max"] == pytest.approx(0.2)
    assert out["envelope_other_gap_min"] == pytest.approx(9.8)
    # had the thesis printed the same ends from the vertical, the rule says so
    shifted = [bank_row(r["item"], r["quantity"], float(r["thesis"]) + 10, r["ours"])
               for r in rows[:4]]
    assert settled.bank_roll_conventions(shifted, {"gk-bank10": 10.0})["convention"] == "vertical"
    # ends that disagree between themselves settle nothing (both on both envelopes, one nearer
    # each convention)
    mixed = [bank_row("II", "roll_max", 29.2, 24), bank_row("III", "roll_max", 28.8, 24)]
    out = settled.bank_roll_conventions(mixed, {"gk-bank10": 10.0})
    assert not out["settled"] and out["convention"] is None


def flat_row(item, thesis, ours, source="Table 4-6"):
    return vrow(source=source, variant="gk", item=item, quantity="roll_max", unit="deg",
                thesis=str(thesis), ours=str(ours), verdict="over")


def test_upper_roll_ends_are_the_envelope_or_a_boundary():
    rows = [flat_row("I", 20, 24), flat_row("II", 24.4, 24), flat_row("III", 24.4, 24.5)]
    out = settled.upper_roll_ends(rows)
    kinds = {r["item"]: (r["kind"], r["explained"]) for r in out["rows"]}
    assert kinds == {"I": ("boundary", True), "II": ("envelope", True),
                     "III": ("envelope", True)}
    assert out["settled"] and out["n_envelope"] == 2 and out["n_boundary"] == 1
    # a region below the envelope in ours but not in the thesis is not explained by either
    out = settled.upper_roll_ends([flat_row("I", 24.4, 20), flat_row("II", 24.4, 24.5)])
    assert [r["kind"] for r in out["rows"]] == ["ours below", "envelope"]
    assert not out["settled"]
    assert "1 upper roll ends" in settled.open_questions(
        {"lines": {"rows": []}, "bank": {"rows": []}, "upper": out})[0]
    # an envelope end further off than the envelopes are is not explained
    out = settled.upper_roll_ends([flat_row("II", 24.4, 24.5), flat_row("III", 22.0, 24.5)])
    assert out["rows"][1]["kind"] == "boundary"
    out = settled.upper_roll_ends([flat_row("II", 24.4, 24.5), flat_row("III", 24.0, 22.5),
                                   flat_row("IV", 24.4, 22.6)])
    assert not all(r["explained"] for r in out["rows"])
