"""Reading results/ (docs/CONTRACT.md) into structured values: maps on their (roll, radius)
grid, characteristic lines, tables as dicts of typed cells, and the torque breakdown. The
pipeline's region and effect tables are read, never recomputed."""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np

from solver.io import MAP_DIGITS, Map, read_json, read_map, write_rows

TORQUE_PARTS = [
    ("tau_gravity", "gravity τ_G"),
    ("tau_centripetal", "centripetal τ_ψ"),
    ("tau_normal", "normal force τ_N"),
    ("tau_lateral", "lateral force τ_F"),
    ("tau_longitudinal", "longitudinal force τ_S"),
    ("tau_tyre_moment", "tyre moments τ_M"),
    ("tau_gyroscopic", "gyroscopic τ_ω"),
]
REGION_ORDER = ["I", "I'", "I''", "II", "III", "IV"]
LINE_NAMES = {"phi10": "φ10", "delta0": "δ0 = ξ∞", "tau0": "τ0", "xi1": "ξ1"}


def num(text) -> float | None:
    """A finite float from a table cell, else None (blank, 'nan', text)."""
    if isinstance(text, bool):
        return None
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def write_records(path, columns: list[str], rows: list[dict]) -> None:
    """A table of dict rows (missing keys blank) by the one CSV writer, at the maps' precision
    (the report's tables are read back for its numbers)."""
    write_rows(path, columns, ([r.get(c) for c in columns] for r in rows), digits=MAP_DIGITS)


def load_manifest(results: Path) -> list[dict]:
    return list(read_json(Path(results) / "manifest.json"))


class MapView:
    """One map as read-only 2-D arrays over its sorted (roll, radius) grid (solver.io.Map):
    `m[field]` has shape (rolls, radii), one radius per column; `roll_deg` and `radius_m` are
    the axes. Read-only because a job's figures share one cached copy; `with_fields` gives a
    new view with derived fields added."""

    def __init__(self, roll_deg: np.ndarray, radius_m: np.ndarray, fields: dict):
        self.roll_deg, self.radius_m = _frozen(roll_deg), _frozen(radius_m)
        self._fields = {k: _frozen(v) for k, v in fields.items()}

    @classmethod
    def of(cls, m: Map) -> MapView:
        return cls(m.roll_deg, m.radius_m, m.fields)

    def __getitem__(self, field: str) -> np.ndarray:
        return self._fields[field]

    def __contains__(self, field: str) -> bool:
        return field in self._fields

    def with_fields(self, **fields: np.ndarray) -> MapView:
        return MapView(self.roll_deg, self.radius_m, {**self._fields, **fields})


def _frozen(a) -> np.ndarray:
    a = np.asarray(a)
    if a.flags.writeable:
        a = a.view()
        a.flags.writeable = False
    return a


def from_columns(columns: dict) -> MapView:
    """A map from equal-length columns of states in any order (a full (roll, radius) grid)."""
    return MapView.of(Map(columns))


@lru_cache(maxsize=64)
def _load_map_cached(path: str) -> MapView:
    return MapView.of(read_map(path))


def load_map(results: Path, vid: str) -> MapView:
    return _load_map_cached(str(Path(results) / "maps" / f"{vid}.csv"))


def load_lines(results: Path, vid: str) -> dict:
    return read_json(Path(results) / "lines" / f"{vid}.json")


def grid(m: MapView, field: str, valid_only: bool = True):
    """(R, V, bad, Z) as 2-D arrays on the (roll, radius) grid; bad where invalid or not
    finite."""
    R = np.broadcast_to(m.radius_m, (m.roll_deg.size, m.radius_m.size)).copy()
    V = np.asarray(m["speed_kmh"], dtype=float)
    Z = m[field] if field == "region" else np.asarray(m[field], dtype=float)
    bad = ~np.isfinite(V)
    if field != "region":
        bad |= ~np.isfinite(Z)
    if valid_only:
        bad |= ~m["valid"]
    V = np.where(np.isfinite(V), V, np.nan)
    return R, V, bad, Z


def _by_speed(m: MapView, radius: float, usable: np.ndarray, speed: np.ndarray, fields):
    """The usable states of the map's columns at `radius` (np.isclose), taken in roll order and
    sorted by speed: (speed, [field values]). The sort is stable, so states of equal speed (none
    in the pipeline's maps) keep their roll order."""
    sel = usable & np.isclose(m.radius_m, radius)[None, :]
    v = speed[sel]
    order = np.argsort(v, kind="stable")
    return v[order], [np.asarray(m[f], dtype=float)[sel][order] for f in fields]


def difference_on_base(base: MapView, var: MapView, field: str):
    """(R, V, D) on the base map's (roll, radius) mesh: D = variant - base at the same turn
    radius and speed (the variant's field interpolated in speed along each radius, over its
    valid states); NaN where either is invalid or the speed lies outside the variant's valid
    range at that radius. Comparing at the same (R, V), not the same roll, is what a rider
    feels: the same corner at the same speed."""
    R, V, bad, Zb = grid(base, field)
    radii = R[0]
    out = np.full(Zb.shape, np.nan)
    speed = np.asarray(var["speed_kmh"], dtype=float)
    usable = var["valid"] & np.isfinite(speed) & np.isfinite(np.asarray(var[field], float))
    for j, r in enumerate(radii):
        vs, (zs,) = _by_speed(var, r, usable, speed, [field])
        if vs.size < 2:
            continue
        keep = np.concatenate([[True], np.diff(vs) > 0])  # speed rises with roll at one R
        vs, zs = vs[keep], zs[keep]
        v = V[:, j]
        inside = np.isfinite(v) & (v >= vs[0]) & (v <= vs[-1]) & ~bad[:, j]
        out[inside, j] = np.interp(v[inside], vs, zs) - Zb[inside, j]
    return R, V, out


def torque_parts_vs_speed(m: MapView, radius: float, step: float = 5.0) -> dict:
    """The seven torque parts at one radius on a regular speed grid, interpolated (linearly in
    speed) between the valid map states at that radius; empty when fewer than two are valid."""
    speed = np.asarray(m["speed_kmh"], dtype=float)
    names = [k for k, _ in TORQUE_PARTS] + ["steering_torque"]
    v, columns = _by_speed(m, radius, m["valid"] & np.isfinite(speed), speed, names)
    if v.size < 2:
        return {"radius": radius, "speeds": [], "parts": {}, "total": []}
    lo = math.ceil(max(v.min(), step) / step) * step
    speeds = np.arange(lo, v.max() + 1e-9, step)
    *parts, total = (np.interp(speeds, v, z) for z in columns)
    return {"radius": radius, "speeds": speeds.tolist(),
            "parts": {k: p.tolist() for (k, _), p in zip(TORQUE_PARTS, parts, strict=True)},
            "total": total.tolist()}
