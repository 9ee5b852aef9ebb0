"""The two studies of issue 14: air against none, and longitudinal acceleration in a turn.

`aero_study` solves one vehicle with and without its aerodynamic keys on the same (speed,
radius) grid (speed-radius mode, so the differences are at the same rider's inputs) and returns
the per-state columns (roll and torque of each, their differences, validity, drag and lift),
phi10 of each and the speed of each phi10 line over the radii. `accel_study` solves one radius at
a few speeds over a range of a_x and returns the steering torque and every part of it, in the
form of Cossalter, Lot, Massaro & Peretto (2010): the torque as a sum of parts, each against
a_x; the summary names the part that changes most over the valid states.
"""

from __future__ import annotations

import numpy as np

from ..states import ALL_TORQUE_PARTS, phi10, solve


def with_air(vehicle, air):
    """The vehicle with the aerodynamic keys of `air` (CxA, CzA, b_a, h_a, ...)."""
    return vehicle.with_params(**{k: float(v) for k, v in air.items()}).with_note(
        "with air: " + ", ".join(f"{k} = {v:g}" for k, v in air.items()))


def _state(record):
    keys = ("speed_kmh", "radius_m", "roll_deg", "steer_deg", "steering_torque", "valid",
            "invalid_reason", "converged", "residual", "drag_N", "lift_N", "N_f", "N_r",
            "S_f", "S_r")
    return {**{k: record[k] for k in keys}, "torque_parts": record["torque_parts"]}


def aero_study(vehicle, air, speeds_kmh, radii_m, check, options, air_density_kg_m3):
    """(columns, summary): the states with and without air on speeds x radii.

    `check` = {"speed_kmh", "radius_m"}: one state reported in full for both."""
    speeds = np.asarray(speeds_kmh, dtype=float)
    radii = np.asarray(radii_m, dtype=float)
    runs = {"none": vehicle, "air": with_air(vehicle, air)}
    V, R = np.meshgrid(speeds, radii, indexing="ij")
    out = {"speed_kmh": V.ravel(), "radius_m": R.ravel()}
    summary = {"air": dict(air), "air_density_kg_m3": air_density_kg_m3, "options": options,
               "phi10_deg": {}, "phi10_line": {}, "check": {}}
    fields = {}
    for name, veh in runs.items():
        f10 = phi10(veh, air_density_kg_m3=air_density_kg_m3, **options)
        st = solve(veh, speed_kmh=V, radius_m=R, phi10_deg=f10,
                   air_density_kg_m3=air_density_kg_m3, **options)
        fields[name] = st.fields
        summary["phi10_deg"][name] = f10
        line = solve(veh, roll_deg=f10, radius_m=radii, phi10_deg=f10,
                     air_density_kg_m3=air_density_kg_m3, **options).fields
        summary["phi10_line"][name] = {
            "radius_m": radii.tolist(),
            "speed_kmh": np.where(line["converged"], line["speed_kmh"], np.nan).tolist()}
        one = solve(veh, speed_kmh=check["speed_kmh"], radius_m=check["radius_m"], phi10_deg=f10,
                    air_density_kg_m3=air_density_kg_m3, **options).record(0)
        summary["check"][name] = _state(one)
    for name in runs:
        f = fields[name]
        out[f"roll_deg_{name}"] = f["roll_deg"]
        out[f"steering_torque_{name}"] = f["steering_torque"]
        out[f"valid_{name}"] = f["valid"]
        out[f"invalid_reason_{name}"] = f["invalid_reason"]
        out[f"residual_{name}"] = f["residual"]
    both = fields["none"]["valid"] & fields["air"]["valid"]
    out["delta_roll_deg"] = np.where(both, fields["air"]["roll_deg"] - fields["none"]["roll_deg"],
                                     np.nan)
    out["delta_torque_Nm"] = np.where(
        both, fields["air"]["steering_torque"] - fields["none"]["steering_torque"], np.nan)
    out["drag_N"] = fields["air"]["drag_N"]
    out["lift_N"] = fields["air"]["lift_N"]
    out["valid_both"] = both
    summary["phi10_shift_deg"] = summary["phi10_deg"]["air"] - summary["phi10_deg"]["none"]
    summary["largest"] = {}
    for key in ("delta_roll_deg", "delta_torque_Nm"):
        values = out[key]
        if np.isfinite(values).any():
            i = int(np.nanargmax(np.abs(values)))
            summary["largest"][key] = {"value": float(values[i]),
                                       "speed_kmh": float(out["speed_kmh"][i]),
                                       "radius_m": float(out["radius_m"][i])}
    summary["states"] = {"total": int(V.size), "valid_both": int(both.sum())}
    return out, summary


def accel_study(vehicle, radius_m, accels_mps2, speeds_kmh, report_accels_mps2, options):
    """(columns, summary): steering torque and its parts over a_x at a few speeds, one radius."""
    accels = np.asarray(accels_mps2, dtype=float)
    speeds = np.asarray(speeds_kmh, dtype=float)
    wanted = np.asarray(report_accels_mps2, dtype=float)
    grid = np.union1d(accels, wanted)            # the reported a_x are solved exactly
    f10 = phi10(vehicle, **options)
    S, A = np.meshgrid(speeds, grid, indexing="ij")
    st = solve(vehicle, speed_kmh=S, radius_m=radius_m, accel_mps2=A, phi10_deg=f10, **options)
    f = st.fields
    columns = {"speed_kmh": S.ravel(), "accel_mps2": A.ravel()}
    keys = ("roll_deg", "steer_deg", "steering_torque", *(f"tau_{p}" for p in ALL_TORQUE_PARTS),
            "N_f", "N_r", "S_f", "S_r", "valid", "invalid_reason", "converged", "residual")
    columns.update({k: f[k] for k in keys})
    shape = S.shape
    valid = f["valid"].reshape(shape)
    per_speed = []
    spans = {p: 0.0 for p in ("steering_torque", *ALL_TORQUE_PARTS)}
    for i, v in enumerate(speeds):
        at = {}
        for a in wanted:
            j = int(np.flatnonzero(grid == a)[0])
            k = i * grid.size + j
            at[f"{a:g}"] = {"valid": bool(f["valid"][k]),
                            "invalid_reason": str(f["invalid_reason"][k]),
                            "steering_torque": float(f["steering_torque"][k]),
                            "parts": {p: float(f[f"tau_{p}"][k]) for p in ALL_TORQUE_PARTS}}
        ok = valid[i]
        span = {}
        for p in spans:
            key = p if p == "steering_torque" else f"tau_{p}"
            values = f[key].reshape(shape)[i][ok]
            span[p] = float(np.ptp(values)) if values.size else float("nan")
            if values.size:
                spans[p] = max(spans[p], span[p])
        valid_a = grid[ok]
        per_speed.append({"speed_kmh": float(v), "at": at, "span": span,
                          "valid_accel_mps2": [float(valid_a.min()), float(valid_a.max())]
                          if valid_a.size else None})
    parts_only = {p: spans[p] for p in ALL_TORQUE_PARTS}
    most = max(parts_only, key=parts_only.get)
    summary = {"radius_m": float(radius_m), "phi10_deg": f10, "options": options,
               "accel_mps2": [float(grid.min()), float(grid.max())],
               "speeds": per_speed, "span_max": spans, "most_changing_part": most,
               "states": {"total": int(S.size), "valid": int(valid.sum())}}
    return columns, summary
