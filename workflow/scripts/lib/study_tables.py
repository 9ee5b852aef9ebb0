"""Thesis-style study tables: vehicle comparison, effect tables, posture (with Fig 5-15 speeds)."""

import numpy as np

from solver.io import TABLE_DIGITS, write_rows

from . import maplib
from . import studylib as lib


def phi(lines):
    return float("nan") if lines["phi10_deg"] is None else float(lines["phi10_deg"])


def comparison(study, data, params, inputs):
    radii = [float(r) for r in params.line_radii]
    tau_radii = [float(r) for r in params.radii]
    cols = ["variant", "vehicle", "rider", "phi10_deg", "region_I_V_min_kmh",
            "region_I_V_max_kmh", *[f"tau0_V_R{r:g}_kmh" for r in tau_radii],
            *[f"xi_inf_V_R{r:g}_kmh" for r in radii]]
    rows = []
    for r in study["rows"]:
        m, lines = data[r["id"]]
        speed_I = m["speed_kmh"][m["region"] == "I"]
        rng = [float(speed_I.min()), float(speed_I.max())] if speed_I.size else [np.nan] * 2
        rows.append([r["id"], r["vehicle"], r["rider"], phi(lines), *rng,
                     *[maplib.speed_on_line(lines["lines"]["tau0"], x) for x in tau_radii],
                     *[maplib.speed_on_line(lines["lines"]["delta0"], x) for x in radii]])
    caption = ("Vehicle comparison (thesis 5-1): phi10, the speed range of region I and the "
               "speeds of the tau0 and xi-infinity (delta0) lines at given radii; the lowest "
               "crossing speed where a line crosses a radius twice; blank = no line.")
    return cols, rows, caption


def effects(study, data, radii, key_cols, base_of=None):
    """One row per study row: key columns + effect columns against the base variant."""
    radii = [float(r) for r in radii]
    rows = []
    for r in study["rows"]:
        base = base_of(r) if base_of else study["base"]
        bm, bl = data[base]
        vm, vl = data[r["id"]]
        rows.append([r["id"], base, *[r[k] for k in key_cols],
                     *lib.effect_values(bm, bl, vm, vl, radii)])
    return ["variant", "base", *key_cols, *lib.effect_columns(radii)], rows


def perturbation(study, data, params, inputs):
    cols, rows = effects(study, data, params.line_radii, ["parameter", "factor"])
    return cols, rows, "Parameter perturbation on the base vehicle (thesis Tables 4-7 to 4-15)"


def powertrain(study, data, params, inputs):
    cols, rows = effects(study, data, params.line_radii, ["key", "label", "added_mass_kg"])
    return cols, rows, ("EV and hybrid conversions compared with the base scooter (thesis "
                        "Tables 5-4, 5-5); added_mass_kg = mass added minus mass removed")


def camber(study, data, params, inputs):
    flat = next(r["id"] for r in study["rows"] if r["bank_deg"] == 0.0)
    cols, rows = effects(study, data, params.line_radii, ["bank_deg"], base_of=lambda r: flat)
    return cols, rows, ("Road bank sweep (thesis 5-4): how phi10, the tau0 line and the "
                        "xi-infinity line move with the bank angle, each against the flat road; "
                        "positive bank tilts the road toward the turn centre")


def options(study, data, params, inputs):
    cols, rows = effects(study, data, params.line_radii, ["vehicle", "geometry", "equations"],
                         base_of=lambda r: r["base"])
    return cols, rows, ("Model options (geometry, equations) against the default geometry 'exact', "
                        "equations 'printed'")


def posture(study, data, params, inputs):
    from solver import load_vehicle, solve
    from solver.vehicle.variants import build_variant

    radii = [float(r) for r in params.line_radii]
    check = study["speed_check"]
    rows_in = [{"id": study["base"], "key": "upright", "label": "Rider upright",
                "pitch_deg": 0.0, "lean_deg": 0.0}, *study["rows"]]
    bm, bl = data[study["base"]]
    cols = ["variant", "base", "key", "label", "pitch_deg", "lean_deg",
            *lib.effect_columns(radii), "check_V_kmh", "check_valid"]
    vehicle = load_vehicle(inputs.vehicle)       # every posture variant edits the base vehicle
    rows = []
    for r in rows_in:
        job = params.solve[r["id"]]
        veh = build_variant(vehicle, job["spec"])
        st = solve(veh, roll_deg=float(check["roll_deg"]), radius_m=float(check["radius_m"]),
                   bank_deg=job["bank_deg"], geometry=job["geometry"],
                   equations=job["equations"]).table()
        vm, vl = data[r["id"]]
        rows.append([r["id"], study["base"], r["key"], r["label"], r["pitch_deg"], r["lean_deg"],
                     *lib.effect_values(bm, bl, vm, vl, radii),
                     float(np.asarray(st["speed_kmh"]).ravel()[0]),
                     bool(np.asarray(st["valid"]).ravel()[0])])
    return cols, rows, (f"Rider posture (thesis Tables 5-7, 5-8); check_V_kmh = speed of the "
                        f"state solved at roll {check['roll_deg']:g} deg, R = "
                        f"{check['radius_m']:g} m (thesis Fig 5-15)")


BUILDERS = {"comparison": comparison, "perturbation": perturbation, "powertrain": powertrain,
            "posture": posture, "camber": camber, "options": options}
PLAIN_CAPTION = {"comparison"}      # the others also state the direction rule


def main(inputs, outputs, params):
    """inputs.maps / inputs.lines: the files of params.ids (same order), inputs.vehicle: the
    posture base; params.kind: the study."""
    data = lib.load(params.ids, inputs.maps, inputs.lines)
    cols, rows, caption = BUILDERS[params.kind](params.study, data, params, inputs)
    write_rows(outputs.table, cols, rows, TABLE_DIGITS)
    if params.kind not in PLAIN_CAPTION:
        caption = f"{caption}. {lib.EFFECT_RULE}"
    lib.caption(outputs.table, caption)
    return f"wrote {outputs.table}"
