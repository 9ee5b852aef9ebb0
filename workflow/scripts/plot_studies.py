"""Study figures (report_plan.study_figures): line overlays of the design, EV/hybrid, posture,
road-camber and model-option variants against their base, the φ10 comparison, the posture
speed bars, the bank sweep and the torque breakdown.

Snakemake script (input: manifest; output: directory) or CLI:
    python workflow/scripts/plot_studies.py RESULTS
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # snakemake adds the real script dir

import figures  # noqa: E402
import report_data as rd  # noqa: E402
import report_plan as rp  # noqa: E402


def _label(v: dict) -> str:
    return str(v.get("label") or v["id"])


def _overlay(results, manifest, spec):
    v = next(m for m in manifest if m["id"] == spec["variant"])
    base = rp.base_of(v, manifest)
    entries = ([(_label(base), rd.load_lines(results, base["id"]))] if base else [])
    entries.append((_label(v), rd.load_lines(results, v["id"])))
    return figures.overlay_figure(entries, f"{_label(v)} against {_label(base) if base else '–'}",
                                  base=_label(base) if base else None)


def _perturb(results, manifest, spec):
    e = next(p for p in rp.perturbations(manifest)
             if p["vehicle"] == spec["vehicle"] and p["parameter"] == spec["parameter"])
    entries = []
    ordered = list(e["variants"])
    if e["base"]:
        ordered.append((1.0, e["base"]))
    for f, v in sorted(ordered, key=lambda fv: fv[0]):
        entries.append((f"×{f:g}", rd.load_lines(results, v["id"])))
    name = _label(e["base"]) if e["base"] else e["vehicle"]
    return figures.overlay_figure(entries, f"{name}: {e['parameter']} ×factor", base="×1")


def _vehicles_phi10(results, manifest, spec):
    labels, rider, empty = [], [], []
    for e in rp.vehicles(manifest):
        labels.append(_label(e["base"] or e["empty"]))
        rider.append(rd.load_lines(results, e["base"]["id"])["phi10_deg"] if e["base"] else None)
        empty.append(rd.load_lines(results, e["empty"]["id"])["phi10_deg"]
                     if e["empty"] else None)
    return figures.bars_figure(labels, rider, "φ10 (deg)", "Largest valid roll at R = 10 m",
                               ref=empty, label="with rider", ref_label="empty (rider removed)")


def _table(results, name):
    import csv

    path = Path(results) / "tables" / f"{name}.csv"
    if not path.exists():
        return []
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def norm(text) -> str:
    return "".join(c for c in str(text).lower() if c.isalnum())


def _num(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _posture_speed(results, manifest, spec):
    roll, radius = rp.POSTURE_POINT
    rows = _table(results, "posture")
    labels = [r.get("label") or r["variant"] for r in rows]
    vals = [_num(r.get("check_V_kmh")) if r.get("check_valid") == "True" else None
            for r in rows]
    # The thesis's Fig 5-15 speeds, where validation.csv has one for the posture's key.
    speed_cases = [(norm(c["case"]), _num(c["thesis"])) for c in _table(results, "validation")
                   if c.get("unit") == "km/h" and c["case"].startswith("Grand King V at")]
    thesis = [next((v for case, v in speed_cases if norm(r.get("key", "")) in case), None)
              for r in rows]
    return figures.bars_figure(labels, vals, "Speed V (km/h)",
                               f"Speed at R = {radius:g} m, φ = {roll:g}° by rider posture",
                               ref=thesis if any(v is not None for v in thesis) else None,
                               label="this model", ref_label="thesis (Fig 5-15)")


def _bank_sweep(results, manifest, spec):
    rows = sorted(_table(results, "camber"), key=lambda r: _num(r.get("bank_deg")) or 0.0)
    xs = [_num(r.get("bank_deg")) for r in rows]
    speeds = {}
    for key in (rows[0].keys() if rows else []):
        for line, name in (("tau0", "τ0"), ("xi_inf", "ξ∞ = δ0")):
            if key.startswith(f"{line}_V_R"):
                radius = key[len(f"{line}_V_R"):-len("_kmh")]
                speeds[f"{name} at R = {radius} m"] = [_num(r.get(key)) for r in rows]
    return figures.sweep_figure(
        xs, [("φ10 (deg)", {"φ10": [_num(r.get("phi10_deg")) for r in rows]}),
             ("Speed of the line (km/h)", speeds)],
        "Road bank angle (deg, > 0 toward the centre)", "Road camber sweep")


def _torque_parts(results, manifest, spec):
    v = next(m for m in manifest if m["id"] == spec["variant"])
    df = rd.load_map(results, v["id"])
    blocks = [rd.torque_parts_vs_speed(df, r) for r in rp.TORQUE_RADII]
    return figures.torque_parts_figure(blocks, f"{_label(v)}: the seven steering-torque parts")


MAKERS = {"overlay": _overlay, "perturb": _perturb, "vehicles_phi10": _vehicles_phi10,
          "posture_speed": _posture_speed, "bank_sweep": _bank_sweep,
          "torque_parts": _torque_parts}


def main(results: Path, outdir: Path, bank_deg: float = 10.0) -> None:
    manifest = rd.load_manifest(results)
    outdir.mkdir(parents=True, exist_ok=True)
    for spec in rp.study_figures(manifest, bank_deg):
        fig = MAKERS[spec["type"]](results, manifest, spec)
        figures.save(fig, outdir / Path(spec["file"]).name)


if "snakemake" in globals():
    sm = snakemake  # noqa: F821
    main(Path(sm.input.manifest).parent, Path(sm.params.outdir), float(sm.params.bank_deg))
    Path(sm.log[0]).parent.mkdir(parents=True, exist_ok=True)
    Path(sm.log[0]).write_text(f"{len(sm.output)} study figures\n")
elif __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[1]) / "figures")
