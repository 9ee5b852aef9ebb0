"""What validation.csv reads (workflow/scripts/lib/report/validation.py), from the plan and the
thesis's published figures: only what the thesis names, so that a vehicle it does not name adds
no input to the validation job.
"""

from __future__ import annotations

from pathlib import Path

THESIS_VALUES = "workflow/resources/thesis_values.yaml"   # the published figures, from ROOT


def thesis_values(root: Path) -> dict:
    """The published figures validation.csv compares with (a file of the workflow, not input)."""
    import yaml
    return yaml.safe_load((Path(root) / THESIS_VALUES).read_text(encoding="utf-8"))


def region_variants(plan) -> dict:
    """The region tables the thesis's region rows can name: each vehicle's base map
    ('base:<vehicle>'), the banked map ('camber:bank')."""
    out = {}
    for vid, v in plan.variants.items():
        if v.spec == {"kind": "base"} and v.bank_deg == 0.0 and plan.default_options(v):
            out.setdefault(f"base:{v.vehicle}", vid)
    if "camber" in plan.studies:
        out["camber:bank"] = plan.studies["camber"]["bank"]
    return out


def validation_sources(plan, thesis: dict) -> dict:
    """What validation.csv reads besides the study tables, cut to what the thesis
    publishes (`thesis`: workflow/resources/thesis_values.yaml), so that a vehicle the
    thesis does not name adds no input to it: adding one reruns neither the validation
    nor its three figures.

    regions: {thesis key: variant id} of the region rows' maps; comparison: the rows of
    the comparison study a published value is looked up in (by variant, vehicle, rider;
    a value looked up by any other column keeps every row), solved again by the
    validation job from their own maps and lines instead of read from comparison.csv."""
    named = {it["variant"] for it in thesis.get("regions", [])}
    regions = {k: v for k, v in region_variants(plan).items() if k in named}
    rows = plan.studies.get("comparison", {"rows": []})["rows"]
    lookups = [it["where"] for it in (*thesis.get("scalars", []), *thesis.get("effects", []))
               if it["table"] == "comparison"]

    def matches(row, where):
        cells = {"variant": row["id"], "vehicle": row["vehicle"], "rider": row["rider"]}
        return all(k in cells and str(cells[k]) == str(v) for k, v in where.items())

    if any(set(w) - {"variant", "vehicle", "rider"} for w in lookups):
        wanted = list(rows)
    else:
        wanted = [r for r in rows if any(matches(r, w) for w in lookups)]
    return {"regions": regions, "comparison": wanted}
