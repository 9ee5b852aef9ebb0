"""Thesis-style study tables: vehicle comparison, effect tables, posture (with Fig 5-15 speeds)."""

import numpy as np
import studylib as lib

sm = snakemake  # noqa: F821 (injected by Snakemake)
study = sm.params.study
radii = [float(r) for r in sm.params.line_radii]
out = sm.output.table


def phi(lines):
    return float("nan") if lines["phi10_deg"] is None else float(lines["phi10_deg"])


def comparison():
    tau_radii = [float(r) for r in sm.params.radii]
    data = lib.load(r["id"] for r in study["rows"])
    cols = ["variant", "vehicle", "rider", "phi10_deg", "region_I_V_min_kmh",
            "region_I_V_max_kmh", *[f"tau0_V_R{r:g}_kmh" for r in tau_radii],
            *[f"xi_inf_V_R{r:g}_kmh" for r in radii]]
    rows = []
    for r in study["rows"]:
        m, lines = data[r["id"]]
        speed_I = m["speed_kmh"][m["region"] == "I"]
        rng = [float(speed_I.min()), float(speed_I.max())] if speed_I.size else [np.nan] * 2
        rows.append([r["id"], r["vehicle"], r["rider"], phi(lines), *rng,
                     *[lib.speed_on_line(lines["lines"]["tau0"], x) for x in tau_radii],
                     *[lib.speed_on_line(lines["lines"]["delta0"], x) for x in radii]])
    lib.write_csv(out, cols, rows, digits=6)
    lib.caption(out, "Vehicle comparison (thesis 5-1): phi10, the speed range of region I and "
                "the speeds of the tau0 and xi-infinity (delta0) lines at given radii; the "
                "lowest crossing speed where a line crosses a radius twice; blank = no line.")


def effects(key_cols, base_of=None):
    """One row per study row: key columns + effect columns against the base variant."""
    ids = {r["id"] for r in study["rows"]}
    ids |= {study["base"]} if "base" in study else set()
    ids |= {r["base"] for r in study["rows"] if "base" in r}
    data = lib.load(sorted(ids))
    rows = []
    for r in study["rows"]:
        base = base_of(r) if base_of else study["base"]
        bm, bl = data[base]
        vm, vl = data[r["id"]]
        rows.append([r["id"], base, *[r[k] for k in key_cols],
                     *lib.effect_values(bm, bl, vm, vl, radii)])
    return ["variant", "base", *key_cols, *lib.effect_columns(radii)], rows


def rule_caption(what):
    lib.caption(out, f"{what}. {lib.EFFECT_RULE}")


def perturbation():
    cols, rows = effects(["parameter", "factor"])
    lib.write_csv(out, cols, rows, digits=6)
    rule_caption("Parameter perturbation on the base vehicle (thesis Tables 4-7 to 4-15)")


def powertrain():
    cols, rows = effects(["key", "label", "added_mass_kg"])
    lib.write_csv(out, cols, rows, digits=6)
    rule_caption("EV and hybrid conversions compared with the base scooter (thesis Tables 5-4, "
                 "5-5); added_mass_kg = mass added minus mass removed")


def camber():
    flat = next(r["id"] for r in study["rows"] if r["bank_deg"] == 0.0)
    cols, rows = effects(["bank_deg"], base_of=lambda r: flat)
    lib.write_csv(out, cols, rows, digits=6)
    rule_caption("Road bank sweep (thesis 5-4): how phi10, the tau0 line and the xi-infinity "
                 "line move with the bank angle, each against the flat road; positive bank "
                 "tilts the road toward the turn centre")


def options():
    cols, rows = effects(["vehicle", "geometry", "equations"], base_of=lambda r: r["base"])
    lib.write_csv(out, cols, rows, digits=6)
    rule_caption("Model options (SPEC section 5) against the default geometry 'exact', "
                 "equations 'printed'")


def posture():
    lib.use_workdir_solver()
    from solver import load_vehicle, solve
    from solver.variants import build_variant

    check = study["speed_check"]
    rows_in = [{"id": study["base"], "key": "upright", "label": "Rider upright",
                "pitch_deg": 0.0, "lean_deg": 0.0}, *study["rows"]]
    data = lib.load(sorted({r["id"] for r in rows_in}))
    bm, bl = data[study["base"]]
    cols = ["variant", "base", "key", "label", "pitch_deg", "lean_deg",
            *lib.effect_columns(radii), "check_V_kmh", "check_valid"]
    rows = []
    for r in rows_in:
        job = sm.params.solve[r["id"]]
        veh = build_variant(load_vehicle(job["vehicle_file"]), job["spec"])
        st = solve(veh, roll_deg=float(check["roll_deg"]), radius_m=float(check["radius_m"]),
                   bank_deg=job["bank_deg"], geometry=job["geometry"],
                   equations=job["equations"]).table()
        vm, vl = data[r["id"]]
        rows.append([r["id"], study["base"], r["key"], r["label"], r["pitch_deg"], r["lean_deg"],
                     *lib.effect_values(bm, bl, vm, vl, radii),
                     float(np.asarray(st["speed_kmh"]).ravel()[0]),
                     bool(np.asarray(st["valid"]).ravel()[0])])
    lib.write_csv(out, cols, rows, digits=6)
    rule_caption(f"Rider posture (thesis Tables 5-7, 5-8); check_V_kmh = speed of the state "
                 f"solved at roll {check['roll_deg']:g} deg, R = {check['radius_m']:g} m "
                 f"(thesis Fig 5-15)")


BUILDERS = {"comparison_table": comparison, "posture_table": posture,
            "perturbation": perturbation, "powertrain": powertrain, "camber": camber,
            "options": options}
BUILDERS[sm.rule if sm.rule in BUILDERS else sm.wildcards.study]()
lib.note(sm, f"wrote {out}")
