"""Data of the report chapter on air and longitudinal acceleration (issue 14), from
results/aero/, for the studies the report rule lists. Empty (no chapter) without them. Numbers
stay numbers (the template formats them); the findings sentence is built from the summaries'
structured fields."""

from __future__ import annotations

from pathlib import Path

from solver.io import read_json

PART_NAMES = {
    "gravity": "gravity τ_G", "centripetal": "centripetal τ_ψ", "normal": "normal force τ_N",
    "lateral": "lateral force τ_F", "longitudinal": "longitudinal force τ_S",
    "tyre_moment": "tyre moment τ_M", "gyroscopic": "gyroscopic τ_ω",
    "aerodynamic": "aerodynamic", "acceleration": "−m_f a_x at G_f",
}


def aero_part(summary, embed) -> dict:
    check = summary["check"]
    rows = [{"case": name, "phi10": summary["phi10_deg"][name], "roll": check[name]["roll_deg"],
             "torque": check[name]["steering_torque"] if check[name]["valid"] else None,
             "valid": check[name]["valid"],
             "reason": check[name]["invalid_reason"], "drag": check[name]["drag_N"],
             "lift": check[name]["lift_N"], "N_f": check[name]["N_f"],
             "N_r": check[name]["N_r"], "S_r": check[name]["S_r"]}
            for name in ("none", "air")]
    return {"vehicle": summary["vehicle_name"], "air": summary["air"],
            "density": summary["air_density_kg_m3"], "rows": rows,
            "check_speed": check["none"]["speed_kmh"], "check_radius": check["none"]["radius_m"],
            "largest": summary["largest"], "phi10_shift": summary["phi10_shift_deg"],
            "states": summary["states"], "img": embed("aero/aero_maps.png")}


def accel_part(summary, embed) -> dict:
    speeds = summary["speeds"]
    accels = list(speeds[0]["at"])
    parts = [p for p in PART_NAMES if summary["span_max"][p] > 0]
    rows = []
    for p in [*parts, "steering_torque"]:
        cells = []
        for s in speeds:
            for a in accels:
                at = s["at"][a]
                value = at["steering_torque"] if p == "steering_torque" else at["parts"][p]
                # an invalid state's numbers never reach the page ("–")
                cells.append({"value": value if at["valid"] else None, "valid": at["valid"]})
        rows.append({"part": PART_NAMES.get(p, "τ"), "total": p == "steering_torque",
                     "cells": cells})
    most = summary["most_changing_part"]
    fastest = max(speeds, key=lambda s: s["span"][most])
    return {"vehicle": summary["vehicle_name"], "radius": summary["radius_m"],
            "range": summary["accel_mps2"], "speeds": [s["speed_kmh"] for s in speeds],
            "accels": [float(a) for a in accels], "rows": rows,
            "most": {"key": most, "name": PART_NAMES[most], "span": fastest["span"][most],
                     "speed": fastest["speed_kmh"],
                     "total_span": fastest["span"]["steering_torque"]},
            "invalid": summary["states"]["total"] - summary["states"]["valid"],
            "total": summary["states"]["total"], "img": embed("aero/accel_parts.png")}


def chapter(results, embed, aero=True, accel=True) -> dict:
    """The chapter's data; `aero` / `accel`: whether the run has that study (the report rule's
    inputs say so). A study the run has whose summary is missing is an error naming the file."""
    results = Path(results)
    return {"aero": aero_part(read_json(results / "aero" / "aero.json"), embed) if aero else None,
            "accel": (accel_part(read_json(results / "aero" / "accel.json"), embed) if accel
                      else None)}
