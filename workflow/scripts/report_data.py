"""Reading `results/` (docs/CONTRACT.md) for the figures: maps on their (roll, radius) grid,
characteristic lines, and the torque breakdown. Region and effect tables are the pipeline's
(results/tables/*.csv); this module does not recompute them.
"""

from __future__ import annotations

import json
import math
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd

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


def read_json(path: Path):
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)


def load_manifest(results: Path) -> list[dict]:
    return list(read_json(Path(results) / "manifest.json"))


def _as_bool(col: pd.Series) -> pd.Series:
    if col.dtype == bool:
        return col
    return col.astype(str).str.strip().str.lower().isin(["true", "1"])


@lru_cache(maxsize=64)
def _load_map_cached(path: str) -> pd.DataFrame:
    df = pd.read_csv(path, keep_default_na=False, na_values=["nan", "NaN", "inf"])
    for col in ("valid", "converged"):
        df[col] = _as_bool(df[col])
    df["region"] = df["region"].astype(str)
    df["invalid_reason"] = df["invalid_reason"].astype(str)
    for col in df.columns:
        if col not in ("valid", "converged", "region", "invalid_reason"):
            df[col] = pd.to_numeric(df[col], errors="coerce")
    return df.sort_values(["roll_deg", "radius_m"], kind="stable").reset_index(drop=True)


def load_map(results: Path, vid: str) -> pd.DataFrame:
    return _load_map_cached(str(Path(results) / "maps" / f"{vid}.csv"))


def load_lines(results: Path, vid: str) -> dict:
    return read_json(Path(results) / "lines" / f"{vid}.json")


def grid(df: pd.DataFrame, field: str, valid_only: bool = True):
    """(R, V, Z) as 2-D arrays on the (roll, radius) grid; Z masked where invalid or not finite."""
    rolls = np.unique(df["roll_deg"].to_numpy())
    radii = np.unique(df["radius_m"].to_numpy())
    shape = (rolls.size, radii.size)
    full = pd.MultiIndex.from_product([rolls, radii], names=["roll_deg", "radius_m"])
    d = df.set_index(["roll_deg", "radius_m"]).reindex(full).reset_index()
    R = np.broadcast_to(radii, shape).copy()
    V = d["speed_kmh"].to_numpy(dtype=float).reshape(shape)
    Z = d[field].to_numpy(dtype=float).reshape(shape) if field != "region" else \
        d[field].to_numpy().reshape(shape)
    bad = ~np.isfinite(V)
    if field != "region":
        bad |= ~np.isfinite(Z)
    if valid_only:
        bad |= ~d["valid"].fillna(False).to_numpy(dtype=bool).reshape(shape)
    V = np.where(np.isfinite(V), V, np.nan)
    return R, V, bad, Z


def line_speed_at(lines: dict, name: str, radius: float) -> float | None:
    """Lowest speed at which line `name` passes radius `radius` (None if it does not)."""
    best = None
    for poly in lines.get("lines", {}).get(name, []) or []:
        pts = np.asarray(poly, dtype=float)
        if pts.ndim != 2 or len(pts) < 2:
            continue
        for (r0, v0), (r1, v1) in zip(pts[:-1], pts[1:], strict=True):
            if min(r0, r1) <= radius <= max(r0, r1) and r0 != r1:
                v = v0 + (radius - r0) / (r1 - r0) * (v1 - v0)
                best = v if best is None else min(best, v)
            elif r0 == r1 == radius:
                best = min(v0, v1) if best is None else min(best, v0, v1)
    return None if best is None else float(best)




def torque_parts_vs_speed(df: pd.DataFrame, radius: float, step: float = 5.0) -> dict:
    """The seven torque parts at one radius on a regular speed grid, interpolated (linearly in
    speed) between the valid map states at that radius; empty when fewer than two are valid."""
    g = df[np.isclose(df["radius_m"], radius) & df["valid"]].sort_values("speed_kmh")
    g = g[np.isfinite(g["speed_kmh"])]
    if len(g) < 2:
        return {"radius": radius, "speeds": [], "parts": {}, "total": []}
    v = g["speed_kmh"].to_numpy(float)
    lo = math.ceil(max(v.min(), step) / step) * step
    speeds = np.arange(lo, v.max() + 1e-9, step)
    parts = {k: np.interp(speeds, v, g[k].to_numpy(float)) for k, _ in TORQUE_PARTS}
    total = np.interp(speeds, v, g["steering_torque"].to_numpy(float))
    return {"radius": radius, "speeds": speeds.tolist(),
            "parts": {k: p.tolist() for k, p in parts.items()}, "total": total.tolist()}
