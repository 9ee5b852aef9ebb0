"""Data of the report chapter "Model against measurement", from results/measurements/ and
results/calibrated/: the files the report rule lists as its inputs, never a glob of results/
(a stale file of a removed test is not reported). Empty (no chapter) without measurement files."""

from __future__ import annotations

from pathlib import Path

from solver.io import read_json

OUTPUT_LABEL = {"roll_deg": ("roll φ", "deg"), "steer_deg": ("steer δ", "deg"),
                "steering_torque_Nm": ("steering torque τ", "N m")}


def figure_path(vehicle, test) -> str:
    """Figure of one test, relative to results/figures/ (written by measurement_figures.py)."""
    return f"measurements/{vehicle}/{test}.png"


def g4(x) -> str:
    return "–" if x is None else f"{x:.4g}"


def _stats_rows(stats, calibrated):
    after = {r["output"]: r for r in calibrated["stats"]}
    rows = []
    for r in stats["stats"]:
        name, unit = OUTPUT_LABEL[r["output"]]
        a = after.get(r["output"], {})
        rows.append({"output": name, "unit": unit, "n": r["n_valid"], "invalid": r["n_invalid"],
                     "rms": g4(r["rms"]), "bias": g4(r["bias"]),
                     "rms_cal": g4(a.get("rms")), "bias_cal": g4(a.get("bias")),
                     "invalid_cal": a.get("n_invalid", 0)})
    return rows


def _fit_block(fit, label):
    names = [p["parameter"] for p in fit["parameters"]]
    return {
        "vehicle": fit["vehicle"], "label": label, "synthetic": fit["synthetic"],
        "tests": fit["tests"], "n_residuals": fit["n_residuals"],
        "chi2_dof": g4(fit["chi2"] / max(fit["n_residuals"] - len(names), 1)),
        "condition": g4(fit["condition_index"]), "warnings": fit["warnings"],
        "success": fit["success"], "estimated": fit.get("estimated", []),
        "parameters": [{"name": p["parameter"], "initial": g4(p["initial"]),
                        "value": g4(p["value"]), "low": g4(p["ci95_low"]),
                        "high": g4(p["ci95_high"]), "at_bound": p["at_bound"],
                        "estimated": p["parameter"] in fit.get("estimated", [])}
                       for p in fit["parameters"]],
        "names": names,
        "correlation": [[("–" if c is None else f"{c:+.2f}") for c in row]
                        for row in fit["correlation"]],
    }


def chapter(files, embed, labels=None) -> dict:
    """{"tests": [...], "fits": [...], "synthetic": bool} of the measurement `files` (the
    report's inputs: stats and fit JSON, figures); `embed(rel)` gives an image src."""
    files = [Path(f) for f in files]
    labels = labels or {}
    tests, fits = [], []
    for path in sorted(f for f in files if f.name.endswith(".stats.json")
                       and f.parent.name != "calibrated"):
        stats = read_json(path)
        calibrated = read_json(path.parent / "calibrated" / path.name)
        vid, test = stats["vehicle"], stats["test"]
        tests.append({"vehicle": vid, "label": labels.get(vid, vid), "test": test,
                      "key": f"{vid}-{test}", "synthetic": stats["synthetic"],
                      "file": stats["file"], "n_points": stats["n_points"],
                      "inputs": " + ".join(stats["inputs"]), "warnings": stats["warnings"],
                      "figure": embed(figure_path(vid, test)),
                      "rows": _stats_rows(stats, calibrated)})
    for path in sorted(f for f in files if f.name.endswith(".fit.json")):
        fit = read_json(path)
        fits.append(_fit_block(fit, labels.get(fit["vehicle"], fit["vehicle"])))
    return {"tests": tests, "fits": fits,
            "synthetic": any(t["synthetic"] for t in tests)}
