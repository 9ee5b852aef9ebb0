"""Which variant plays which part in the report, decided from results/manifest.json alone.

Variants are grouped by what they are (their spec kind, bank angle and model options), not by
study name, so a new vehicle or study variant appears in the report without template changes.
"""

from __future__ import annotations

DEFAULT_OPTIONS = ("exact", "printed")   # config/config.yaml maps.geometry / equations
TORQUE_RADII = (10.0, 50.0, 150.0)
TORQUE_VEHICLE = "grand_king"
POSTURE_POINT = (15.0, 30.0)   # roll (deg), radius (m) of thesis Fig 5-15


def kind(v: dict) -> str:
    return str((v.get("spec") or {}).get("kind", "base"))


def options(v: dict) -> tuple[str, str]:
    return (str(v.get("geometry", "thesis")), str(v.get("equations", "printed")))


def bank(v: dict) -> float:
    return float(v.get("bank_deg") or 0.0)


def is_plain(v: dict) -> bool:
    """Base or empty machine on a flat road with the default model options."""
    return kind(v) in ("base", "empty") and bank(v) == 0.0 and options(v) == DEFAULT_OPTIONS


def base_of(v: dict, manifest: list[dict]) -> dict | None:
    """The variant `v` is compared with: same vehicle, kind base, flat road, default options."""
    for cand in manifest:
        if (cand["vehicle"] == v["vehicle"] and kind(cand) == "base" and bank(cand) == 0.0
                and options(cand) == DEFAULT_OPTIONS):
            return cand
    return None


def vehicles(manifest: list[dict]) -> list[dict]:
    """One entry per vehicle in manifest order: {'vehicle', 'base', 'empty'}, either None."""
    out: dict[str, dict] = {}
    for v in manifest:
        if not is_plain(v):
            continue
        e = out.setdefault(v["vehicle"], {"vehicle": v["vehicle"], "base": None, "empty": None})
        slot = "base" if kind(v) == "base" else "empty"
        if e[slot] is None:
            e[slot] = v
    return list(out.values())


def perturbations(manifest: list[dict]) -> list[dict]:
    """[{'vehicle', 'parameter', 'base', 'variants': [(factor, v), ...] sorted by factor}]."""
    out: dict[tuple, dict] = {}
    for v in manifest:
        if kind(v) != "perturb" or options(v) != DEFAULT_OPTIONS or bank(v) != 0.0:
            continue
        p = str(v["spec"].get("parameter"))
        e = out.setdefault((v["vehicle"], p), {"vehicle": v["vehicle"], "parameter": p,
                                               "base": base_of(v, manifest), "variants": []})
        e["variants"].append((float(v["spec"].get("factor")), v))
    for e in out.values():
        e["variants"].sort(key=lambda fv: fv[0])
    return list(out.values())


def of_kind(manifest: list[dict], k: str) -> list[dict]:
    return [v for v in manifest if kind(v) == k and options(v) == DEFAULT_OPTIONS
            and bank(v) == 0.0]


def banked(manifest: list[dict]) -> list[dict]:
    return sorted([v for v in manifest if bank(v) != 0.0 and kind(v) == "base"
                   and options(v) == DEFAULT_OPTIONS], key=lambda v: (v["vehicle"], bank(v)))


def main_banked(manifest: list[dict], bank_deg: float = 10.0) -> dict | None:
    """The banked variant the camber chapter shows in full (config camber.bank_deg)."""
    b = banked(manifest)
    return next((v for v in b if bank(v) == float(bank_deg)), b[-1] if b else None)


def figure_variants(manifest: list[dict], bank_deg: float = 10.0) -> list[dict]:
    """Variants that get their own contour maps and characteristic chart."""
    main = main_banked(manifest, bank_deg)
    return [v for v in manifest if is_plain(v) or (main is not None and v["id"] == main["id"])]


def option_variants(manifest: list[dict]) -> list[dict]:
    return [v for v in manifest if options(v) != DEFAULT_OPTIONS]


def torque_variant(manifest: list[dict]) -> dict | None:
    for v in manifest:
        if v["vehicle"] == TORQUE_VEHICLE and is_plain(v) and kind(v) == "base":
            return v
    plain = [v for v in manifest if is_plain(v) and kind(v) == "base"]
    return plain[0] if plain else None


def variant_figures(vid: str) -> dict[str, str]:
    return {"maps": f"{vid}_maps.png", "chart": f"{vid}_chart.png"}


def study_figures(manifest: list[dict], bank_deg: float = 10.0) -> list[dict]:
    """Every study figure: {'key', 'file' (under results/figures/), 'type', ...}."""
    figs = []
    plain_base = [e for e in vehicles(manifest) if e["base"]]
    if plain_base:
        figs.append({"key": "vehicles_phi10", "file": "study-vehicles_phi10.png",
                     "type": "vehicles_phi10"})
    for e in perturbations(manifest):
        figs.append({"key": f"perturb_{e['vehicle']}_{e['parameter']}",
                     "file": f"study-perturb_{e['vehicle']}_{e['parameter']}.png",
                     "type": "perturb", "vehicle": e["vehicle"], "parameter": e["parameter"]})
    for k in ("bodies", "posture"):
        for v in of_kind(manifest, k):
            figs.append({"key": f"{k}_{v['id']}", "file": f"study-{k}_{v['id']}.png",
                         "type": "overlay", "variant": v["id"]})
    if of_kind(manifest, "posture"):
        figs.append({"key": "posture_speed", "file": "study-posture_speed.png",
                     "type": "posture_speed"})
    main = main_banked(manifest, bank_deg)
    for v in [main] if main else []:
        figs.append({"key": f"bank_{v['id']}", "file": f"study-bank_{v['id']}.png",
                     "type": "overlay", "variant": v["id"]})
    if banked(manifest):
        figs.append({"key": "bank_sweep", "file": "study-bank_sweep.png", "type": "bank_sweep"})
    for v in option_variants(manifest):
        if base_of(v, manifest):
            figs.append({"key": f"option_{v['id']}", "file": f"study-option_{v['id']}.png",
                         "type": "overlay", "variant": v["id"]})
    tv = torque_variant(manifest)
    if tv:
        figs.append({"key": "torque_parts", "file": "study-torque_parts.png",
                     "type": "torque_parts", "variant": tv["id"]})
    return figs
