"""One variant's map: characteristic lines and region table (I/O is solver.io).

Used by the solve job (so a change here reruns every solve) and by the study tables. Kept free
of Snakemake so it can be imported and tested on its own.
"""

from __future__ import annotations

import math

import numpy as np

from solver.io import Map

REGIONS = ("I", "II", "III", "IV", "I'", "I''")
LINES = ("phi10", "delta0", "tau0", "xi1")
# The line of zero steer is also the line of infinite steering ratio (docs/MODEL.md §9.4).
LINE_ALIASES = {"xi_inf": "delta0"}


# --------------------------------------------------------------------------- lines
def inverse_ratio(ratio):
    """1/xi: finite and smooth through the xi = infinity line (delta = 0)."""
    ratio = np.asarray(ratio, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.where(np.isinf(ratio), 0.0, 1.0 / ratio)
    return inv


def _interp(m: Map, values2d, roll, radius):
    """Bilinear interpolation of a (roll, radius) field at points; nan outside the grid."""
    roll, radius = np.asarray(roll, float), np.asarray(radius, float)
    if m.roll_deg.size < 2 or m.radius_m.size < 2:
        return np.full(roll.shape, np.nan)
    i = np.clip(np.searchsorted(m.roll_deg, roll, side="right") - 1, 0, m.roll_deg.size - 2)
    j = np.clip(np.searchsorted(m.radius_m, radius, side="right") - 1, 0, m.radius_m.size - 2)
    t = (roll - m.roll_deg[i]) / (m.roll_deg[i + 1] - m.roll_deg[i])
    u = (radius - m.radius_m[j]) / (m.radius_m[j + 1] - m.radius_m[j])
    v = np.asarray(values2d, float)
    out = ((1 - t) * (1 - u) * v[i, j] + t * (1 - u) * v[i + 1, j]
           + (1 - t) * u * v[i, j + 1] + t * u * v[i + 1, j + 1])
    eps = 1e-9
    outside = ((roll < m.roll_deg[0] - eps) | (roll > m.roll_deg[-1] + eps)
               | (radius < m.radius_m[0] - eps) | (radius > m.radius_m[-1] + eps))
    return np.where(outside, np.nan, out)


def contour(m: Map, values2d, level):
    """Polylines [(radius, roll) arrays] of values2d == level over the valid states."""
    import contourpy

    if m.roll_deg.size < 2 or m.radius_m.size < 2:
        return []
    z = np.ma.masked_array(values2d, mask=~m.valid | ~np.isfinite(values2d))
    if z.mask.all():
        return []
    gen = contourpy.contour_generator(x=m.radius_m, y=m.roll_deg, z=z, line_type="Separate")
    out = []
    for seg in gen.lines(level):
        seg = np.asarray(seg, float)
        if len(seg) >= 2:
            out.append(seg)
    # Stable order: by starting radius, then roll.
    out.sort(key=lambda s: (float(s[0, 0]), float(s[0, 1]), len(s)))
    return out


def line_fields():
    return {"delta0": ("steer_deg", 0.0), "tau0": ("steering_torque", 0.0), "xi1": (None, 1.0)}


def characteristic_lines(m: Map, phi10_states=None):
    """The lines of docs/MODEL.md §9.4 as polylines of points (R, V km/h, roll deg).

    delta0, tau0, xi1 are contours over the grid of valid states (xi1 is drawn as 1/xi = 1,
    which stays finite across delta = 0); phi10 comes from states solved at roll = phi10.
    """
    lines = {}
    for name, (field, level) in line_fields().items():
        values = inverse_ratio(m["steering_ratio"]) if field is None else m[field]
        polys = []
        for seg in contour(m, values, level):
            radius, roll = seg[:, 0], seg[:, 1]
            speed = _interp(m, m["speed_kmh"], roll, radius)
            keep = np.isfinite(speed)
            if keep.sum() >= 2:
                polys.append(np.column_stack([radius[keep], speed[keep], roll[keep]]))
        lines[name] = polys
    polys = []
    if phi10_states is not None:
        radius, speed, roll, ok = phi10_states
        cur = []
        for r, v, ph, good in zip(radius, speed, roll, ok, strict=True):
            if good and math.isfinite(v):
                cur.append((r, v, ph))
            elif cur:
                polys.append(np.array(cur))
                cur = []
        if cur:
            polys.append(np.array(cur))
    lines["phi10"] = [p for p in polys if len(p) >= 1]
    return {name: lines[name] for name in LINES}


def lines_json(variant, phi10_deg, lines):
    return {
        "variant": variant,
        "phi10_deg": phi10_deg,
        "lines": {name: [[[float(p[0]), float(p[1])] for p in poly] for poly in lines[name]]
                  for name in LINES},
    }


def speed_on_line(polylines, radius):
    """Lowest speed (km/h) at which a line crosses `radius`, or nan if it does not."""
    found = []
    for poly in polylines:
        pts = np.asarray(poly, float)
        if len(pts) == 1:
            if abs(pts[0, 0] - radius) < 1e-9:
                found.append(pts[0, 1])
            continue
        r, v = pts[:, 0], pts[:, 1]
        for i in range(len(pts) - 1):
            r0, r1 = r[i], r[i + 1]
            if (r0 - radius) * (r1 - radius) <= 0 and r0 != r1:
                t = (radius - r0) / (r1 - r0)
                found.append(v[i] + t * (v[i + 1] - v[i]))
            elif r0 == r1 == radius:
                found.extend([v[i], v[i + 1]])
    return float(min(found)) if found else float("nan")


# --------------------------------------------------------------------------- regions
def sign_text(values, exact=None):
    values = np.asarray(values, float)
    values = values[np.isfinite(values)]
    if exact is not None:
        return exact
    if values.size == 0:
        return ""
    if np.all(values > 0):
        return "> 0"
    if np.all(values < 0):
        return "< 0"
    if np.all(values == 0):
        return "= 0"
    return "mixed"


def ratio_class(inv):
    """Classes of xi met, from 1/xi: '> 1', '0..1' (under-steer), '< 0', 'inf'."""
    inv = np.asarray(inv, float)
    inv = inv[np.isfinite(inv)]
    if inv.size == 0:
        return ""
    classes = []
    if np.any((inv > 0) & (inv < 1)):
        classes.append("> 1")
    if np.any(inv == 1):
        classes.append("= 1")
    if np.any(inv > 1):
        classes.append("0..1")
    if np.any(inv == 0):
        classes.append("inf")
    if np.any(inv < 0):
        classes.append("< 0")
    return " / ".join(classes)


REGION_COLUMNS = [
    "kind", "name", "count", "R_min_m", "R_max_m", "V_min_kmh", "V_max_kmh", "roll_min_deg",
    "roll_max_deg", "steer", "torque", "ratio",
]


def _rng(values):
    values = np.asarray(values, float)
    values = values[np.isfinite(values)]
    if values.size == 0:
        return [float("nan"), float("nan")]
    return [float(values.min()), float(values.max())]


def region_rows(m: Map, lines):
    """Rows of a thesis-style region table (Tables 4-4, 4-6, 5-9)."""
    rows = []
    region = m["region"]
    for name in REGIONS:
        sel = region == name
        rows.append(["region", name, int(sel.sum()), *_rng(m["radius_m"][sel]),
                     *_rng(m["speed_kmh"][sel]), *_rng(m["roll_deg"][sel]),
                     sign_text(m["steer_deg"][sel]), sign_text(m["steering_torque"][sel]),
                     ratio_class(inverse_ratio(m["steering_ratio"][sel]))])
    inv = inverse_ratio(m["steering_ratio"])
    for name in LINES:
        polys = lines[name]
        pts = np.vstack(polys) if polys else np.zeros((0, 3))
        radius, speed, roll = pts[:, 0], pts[:, 1], pts[:, 2]
        steer = _interp(m, m["steer_deg"], roll, radius) if len(pts) else []
        torque = _interp(m, m["steering_torque"], roll, radius) if len(pts) else []
        ratio = _interp(m, inv, roll, radius) if len(pts) else []
        rows.append([
            "line", name, int(len(pts)), *_rng(radius), *_rng(speed), *_rng(roll),
            "= 0" if name == "delta0" else sign_text(steer),
            "= 0" if name == "tau0" else sign_text(torque),
            "inf" if name == "delta0" else ("= 1" if name == "xi1" else ratio_class(ratio)),
        ])
    return rows
