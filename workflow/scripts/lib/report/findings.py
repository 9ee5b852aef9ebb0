"""The summary's findings, as structured items (kind + values) picked from the chapters' data;
reports/templates/chapters/01_summary.html.j2 words and formats each kind."""

from __future__ import annotations

QUANTITY_TEXT = {"phi10": "φ10", "torque": "τ", "ratio": "ξ"}


def _region(c: dict, key: str) -> dict | None:
    return next((r for r in c["regions"] if r["key"] == key), None)


def tornado_leader(rows: list[dict], corners: list[dict]) -> list[dict]:
    """Per (quantity, corner): the parameter whose change moves it most (largest |change|)."""
    out = []
    for q, corner in [("phi10", "")] + [(q, c["key"]) for c in corners
                                        for q in ("torque", "ratio")]:
        mine = [r for r in rows if r["quantity"] == q and r["corner"] == corner]
        if mine:
            top = max(mine, key=lambda r: (abs(r["change"]), r["parameter"]))
            out.append(dict(top, what=QUANTITY_TEXT[q],
                            where=next((c["text"] for c in corners if c["key"] == corner),
                                       "")))
    return out


def findings(d: dict) -> list[dict]:
    out = []
    rows = d["comparison"]["rows"]
    if rows:
        out.append({"kind": "phi10", "rows": rows})
    for c in d["characteristics"]:
        reg1 = _region(c, "I")
        if reg1 and reg1["n"]:
            tau0 = _region(c, "tau0")
            out.append({"kind": "characteristics", "label": c["label"], "region": reg1,
                        "tau0": tau0 if tau0 and tau0["n"] else None})
    moves = [(abs(r["dphi10"]), g["parameter"], r) for g in d["design"]["groups"]
             for r in g["rows"] if r["dphi10"] is not None]
    if moves:
        _, p, r = max(moves, key=lambda m: (m[0], m[1]))
        out.append({"kind": "design", "parameter": p, "row": r})
    leaders = tornado_leader(d["design"]["tornado"], d["model"]["corners"])
    if leaders:
        out.append({"kind": "tornado", "leaders": leaders})
    if d["dashboard"]["rows"]:
        out.append({"kind": "dashboard", "table": d["dashboard"]})
    for r in d["ev"]["rows"]:
        out.append({"kind": "ev", "row": r, "base": d["ev"]["base"]})
    if d["posture"]["rows"]:
        out.append({"kind": "posture", "posture": d["posture"]})
    if d["camber"]["main"] and d["camber"]["sweep"]:
        out.append({"kind": "camber", "sweep": d["camber"]["sweep"]})
    t = d["torque"]
    if t and t["rows"]:
        out.append({"kind": "torque", "label": t["label"],
                    "row": max(t["rows"], key=lambda r: (r["radius"], r["speed"]))})
    chars = {c["id"]: c for c in d["characteristics"]}
    for o in d["validation"]["options"]:
        base = chars.get(d["plan"]["bases"].get(o["id"]))
        out.append({"kind": "option", "option": o,
                    "regions": [r["key"] for r in o["regions"] if r["kind"] == "region"],
                    "base_regions": [r["key"] for r in base["regions"] if r["kind"] == "region"]
                    if base else None,
                    "tau0": next((r for r in o["regions"] if r["key"] == "tau0" and r["n"]),
                                 None)})
    v = d["validation"]
    if v["rows"]:
        def tally(rs):
            return (sum(r["verdict"] == "ok" for r in rs), sum(r["verdict"] == "over"
                                                                for r in rs))
        scalars = [r for r in v["rows"] if r["study"] != "regions" and r["unit"] != "direction"]
        ranges = [r for r in v["rows"] if r["study"] == "regions" and r["unit"] != "sign"]
        out.append({"kind": "validation", "counts": v["counts"], "scalars": tally(scalars),
                    "ranges": tally(ranges), "tolerance": v["tolerance"]})
    moved = sorted((r for r in v["repro"] if r["dphi10"] is not None),
                   key=lambda r: (-abs(r["dphi10"]), r["label"]))[:3]
    if moved:
        out.append({"kind": "reproduction", "rows": moved, "n0": v["repro_n0"]})
    whipple = [r for r in v["limits"] if r.get("limit", "").startswith("Whipple")
               and r.get("quantity", "").startswith("steer torque")]
    if whipple:
        out.append({"kind": "whipple", "worst": max(abs(float(r["difference"]))
                                                     for r in whipple),
                    "n": len(whipple)})
    return out
