"""Study tables: effects of a variant against its base, captions, loading results.

The direction rule (EFFECT_RULE) is stated once here and shown in every effect table's caption.
A change here reruns the tables, not the solves (the solve job uses maplib only).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from solver.io import Map, read_json, read_map, write_json

from .maplib import inverse_ratio, speed_on_line

# --------------------------------------------------------------------------- effects
EFFECT_RULE = (
    "Directions compare a variant's map with its base map over the states valid in both: "
    "torque 'up' when the mean signed change of the steering torque is > 0; ratio 'up' when "
    "the mean signed change of 1/xi is < 0 (1/xi stays finite where xi is infinite); a line "
    "'up' when its speed rises at every radius of line_radii_m that both lines cross, or, "
    "where they cross neither, at every grid radius both cross (column *_radii_used_m); "
    "'mixed' when those radii disagree, 'absent' when the lines share no radius; the lowest "
    "crossing speed is used where a line crosses a radius more than once."
)


def direction(delta, up_when_positive=True, eps=1e-9):
    if not math.isfinite(delta):
        return "absent"
    if abs(delta) <= eps:
        return "unchanged"
    return "up" if (delta > 0) == up_when_positive else "down"


def line_direction(base_speeds, var_speeds, eps=1e-6):
    deltas = [v - b for b, v in zip(base_speeds, var_speeds, strict=True)]
    if not deltas or any(not math.isfinite(d) for d in deltas):
        return "absent"
    if all(d > eps for d in deltas):
        return "up"
    if all(d < -eps for d in deltas):
        return "down"
    if all(abs(d) <= eps for d in deltas):
        return "unchanged"
    return "mixed"


def effect_columns(radii):
    cols = ["phi10_deg", "base_phi10_deg", "phi10_change_deg", "shared_valid_states",
            "torque_mean_change_Nm", "torque"]
    for line in ("tau0", "xi_inf"):
        cols += [f"{line}_V_R{r:g}_kmh" for r in radii]
        cols += [f"{line}_base_V_R{r:g}_kmh" for r in radii]
        cols += [f"{line}_radii_used_m", f"{line}_line"]
        if line == "tau0":
            cols += ["inv_ratio_mean_change", "ratio"]
    return cols


def line_move(base_polys, var_polys, radii, grid_radii):
    """Speeds at `radii` (variant, base), the radii the verdict used, and the verdict."""
    vs = [speed_on_line(var_polys, r) for r in radii]
    bs = [speed_on_line(base_polys, r) for r in radii]
    used = [r for r, v, b in zip(radii, vs, bs, strict=True)
            if math.isfinite(v) and math.isfinite(b)]
    if not used:  # neither stated radius is crossed by both lines: every grid radius that is
        used = [r for r in grid_radii if math.isfinite(speed_on_line(var_polys, r))
                and math.isfinite(speed_on_line(base_polys, r))]
    verdict = line_direction([speed_on_line(base_polys, r) for r in used],
                             [speed_on_line(var_polys, r) for r in used])
    text = " ".join(f"{r:g}" for r in used) if len(used) <= 4 else (
        f"{used[0]:g}..{used[-1]:g} ({len(used)} radii)")
    return vs, bs, text, verdict


def shared_grid(a: Map, b: Map):
    """Index grids selecting the (roll, radius) states two maps have in common."""
    ra, rb = np.round(a.roll_deg, 9), np.round(b.roll_deg, 9)
    qa, qb = np.round(a.radius_m, 9), np.round(b.radius_m, 9)
    roll, radius = np.intersect1d(ra, rb), np.intersect1d(qa, qb)
    ia = np.ix_(np.searchsorted(ra, roll), np.searchsorted(qa, radius))
    ib = np.ix_(np.searchsorted(rb, roll), np.searchsorted(qb, radius))
    return ia, ib, radius


def effect_values(base_map: Map, base_lines, var_map: Map, var_lines, radii):
    """The effect-table cells (same order as effect_columns) of one variant vs its base.

    The maps are compared over the (roll, radius) states both grids contain.
    """
    ib, iv, common_radii = shared_grid(base_map, var_map)
    shared = base_map.valid[ib] & var_map.valid[iv]
    n = int(shared.sum())
    with np.errstate(invalid="ignore"):
        dtau = (var_map["steering_torque"][iv] - base_map["steering_torque"][ib])[shared]
        dinv = (inverse_ratio(var_map["steering_ratio"][iv])
                - inverse_ratio(base_map["steering_ratio"][ib]))[shared]
    dtau = dtau[np.isfinite(dtau)]
    dinv = dinv[np.isfinite(dinv)]
    mean_tau = float(dtau.mean()) if dtau.size else float("nan")
    mean_inv = float(dinv.mean()) if dinv.size else float("nan")
    phi_v, phi_b = var_lines["phi10_deg"], base_lines["phi10_deg"]
    phi_v = float("nan") if phi_v is None else float(phi_v)
    phi_b = float("nan") if phi_b is None else float(phi_b)
    out = [phi_v, phi_b, phi_v - phi_b, n, mean_tau, direction(mean_tau)]
    grid_radii = [float(r) for r in common_radii]
    for line, key in (("tau0", "tau0"), ("xi_inf", "delta0")):
        vs, bs, used, verdict = line_move(base_lines["lines"][key], var_lines["lines"][key],
                                          radii, grid_radii)
        out += vs + bs + [used, verdict]
        if line == "tau0":
            out += [mean_inv, direction(mean_inv, up_when_positive=False)]
    return out


def caption(path, text, columns=None):
    """Sidecar results/tables/<name>.meta.json: the table caption and column notes."""
    path = Path(path)
    write_json(path.with_suffix(".meta.json"), {"caption": text, "columns": columns or {}},
               indent=1)


def load(ids, maps, lines):
    """{id: (Map, lines)} of the variants `ids`, from the matching map and lines files."""
    if not len(ids) == len(maps) == len(lines):
        raise ValueError(f"{len(ids)} variant ids for {len(maps)} maps and {len(lines)} lines")
    return {vid: (read_map(m), read_json(path))
            for vid, m, path in zip(ids, maps, lines, strict=True)}
