"""The data of every chapter of the report, from results/ and config/ (no HTML here: the
templates escape everything they print). Numbers in tables come from the pipeline's tables
(results/tables/*.csv); figures from results/figures/."""

from __future__ import annotations

import base64
import csv
import fnmatch
import math
import re
from pathlib import Path

import report_config as rc
import report_data as rd
import report_plan as rp
import yaml

DIRECTION = {"up": "↑ up", "down": "↓ down", "unchanged": "= unchanged", "mixed": "↕ mixed",
             "absent": "– absent", "": "–"}
LINE_LABEL = {"phi10": "line φ10", "delta0": "line δ0 = ξ∞", "tau0": "line τ0", "xi1": "line ξ1"}
CHARACTERISTIC_VEHICLES = ("motorcycle1", "grand_king")
# The thesis's verdict per region and line (Table 4-4, last column; 5-9 for I', I'').
SUITABILITY = {"I": "suitable", "II": "acceptable", "III": "unsuitable",
               "IV": "invalid: beyond φ10 or outside the tyres' envelope",
               "I'": "under-steer (banked road)", "I''": "δ < 0 held with τ < 0",
               "tau0": "suitable", "delta0": "unsuitable (critical steer)"}
EFFECT_CASE = re.compile(r"^(Table [0-9-]+) (.+): (torque|tau0 line|steering ratio|"
                         r"xi-infinity line)$")
EFFECT_KEY = {"torque": "torque", "tau0 line": "tau0", "steering ratio": "ratio",
              "xi-infinity line": "delta0"}


def norm(text) -> str:
    return re.sub(r"[^a-z0-9]", "", str(text).lower())


def num(text) -> float | None:
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def f1(v, digits=1) -> str:
    v = num(v)
    if v is None:
        return "–"
    text = f"{v:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def rng(lo, hi, digits=0) -> str:
    a, b = num(lo), num(hi)
    if a is None or b is None:
        return "–"
    return f"{a:.{digits}f}" if f"{a:.{digits}f}" == f"{b:.{digits}f}" else \
        f"{a:.{digits}f}–{b:.{digits}f}"


def read_csv(path: Path) -> list[dict]:
    if not Path(path).exists():
        return []
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


class Figures:
    """Figures embedded as base64 PNG data URIs, read from results/figures/."""

    def __init__(self, root: Path):
        self.root = Path(root)
        self.used: list[str] = []

    def __call__(self, rel: str) -> str:
        data = (self.root / rel).read_bytes()
        self.used.append(rel)
        return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


class Context:
    def __init__(self, results: Path, config_file: Path, vehicles_dir: Path, notes: Path,
                 command: str, root: Path):
        self.results, self.root = Path(results), Path(root)
        self.config_file, self.vehicles_dir = Path(config_file), Path(vehicles_dir)
        self.manifest = rd.load_manifest(self.results)
        self.by_id = {v["id"]: v for v in self.manifest}
        self.fig = Figures(self.results / "figures")
        self.notes = yaml.safe_load(Path(notes).read_text(encoding="utf-8")) or {}
        self.command = command
        self.config_text = self.config_file.read_text(encoding="utf-8")
        self.config = yaml.safe_load(self.config_text) or {}
        self.bank_deg = float((self.config.get("camber") or {}).get("bank_deg", 10.0))

    # ------------------------------------------------------------------ helpers
    def label(self, vid_or_v) -> str:
        v = self.by_id.get(vid_or_v, {"id": vid_or_v}) if isinstance(vid_or_v, str) else vid_or_v
        return str(v.get("label") or v["id"])

    def table(self, name: str) -> list[dict]:
        return read_csv(self.results / "tables" / f"{name}.csv")

    def phi10(self, vid):
        return rd.load_lines(self.results, vid).get("phi10_deg")

    def regions(self, vid) -> list[dict]:
        out = []
        for r in self.table(f"regions_{vid}"):
            count = int(float(r.get("count") or 0))
            if r["kind"] == "region" and count == 0:
                continue
            absent = count == 0
            out.append({"kind": r["kind"],
                        "name": LINE_LABEL.get(r["name"], r["name"]) if r["kind"] == "line"
                        else f"region {r['name']}",
                        "n": count, "delta": "–" if absent else r.get("steer", ""),
                        "tau": "–" if absent else r.get("torque", ""),
                        "xi": "–" if absent else r.get("ratio", ""),
                        "R": rng(r.get("R_min_m"), r.get("R_max_m")),
                        "V": rng(r.get("V_min_kmh"), r.get("V_max_kmh")),
                        "phi": rng(r.get("roll_min_deg"), r.get("roll_max_deg"), 1),
                        "note": "does not occur" if absent else SUITABILITY.get(r["name"], "")})
        return out

    def variant_block(self, v: dict, maps: bool = True) -> dict:
        figs = rp.variant_figures(v["id"])
        return {"id": v["id"], "label": self.label(v), "phi10": f1(self.phi10(v["id"])),
                "chart": self.fig(figs["chart"]), "maps": self.fig(figs["maps"]) if maps else None,
                "regions": self.regions(v["id"]), "bank": rp.bank(v)}

    def thesis_effects(self) -> list[tuple[str, str, dict]]:
        """(normalised name, source table, {direction column: thesis word}) from the
        validation rows, e.g. 'Table 4-7 p x1.2: torque' -> ('px12', 'Table 4-7', ...)."""
        if not hasattr(self, "_thesis_effects"):
            found: dict[tuple[str, str], dict] = {}
            for r in self.table("validation"):
                m = EFFECT_CASE.match(r["case"])
                if m and r.get("unit") == "direction":
                    found.setdefault((m[2], m[1]), {})[EFFECT_KEY[m[3]]] = r.get("thesis", "")
            self._thesis_effects = [(norm(n), src, d) for (n, src), d in found.items()]
        return self._thesis_effects

    def thesis_for(self, row: dict) -> tuple[str, dict]:
        """The thesis's arrows for one effect-table row (matched by name), or ('', {})."""
        if row.get("parameter"):
            keys = [norm(f"{row['parameter']} x{num(row.get('factor')):g}")]
            exact = True
        else:
            keys, exact = [norm(row.get("key", ""))], False
        for name, src, d in self.thesis_effects():
            if any(k and (k == name or (not exact and k in name)) for k in keys):
                return src, d
        return "", {}

    def effect(self, row: dict, first: str) -> dict:
        src, th = self.thesis_for(row)
        cells = {}
        for key, col in (("torque", "torque"), ("tau0", "tau0_line"), ("ratio", "ratio"),
                         ("delta0", "xi_inf_line")):
            ours = row.get(col, "")
            cells[key] = {"ours": DIRECTION.get(ours, ours),
                          "thesis": DIRECTION.get(th[key], th[key]) if th.get(key) else "",
                          "agree": (th[key] == ours) if th.get(key) else None}
        return {"first": first, "label": self.label(row.get("variant", "")), "source": src,
                **cells,
                "phi10": f1(row.get("phi10_deg")), "dphi10": f1(row.get("phi10_change_deg")),
                "dtau": f1(row.get("torque_mean_change_Nm"), 2),
                "phi10_value": num(row.get("phi10_deg")),
                "dphi10_value": num(row.get("phi10_change_deg"))}

    def vehicle_files(self) -> list[tuple[str, Path]]:
        vdir = self.vehicles_dir
        out, seen = [], set()
        for v in self.manifest:
            if v["vehicle"] not in seen and (vdir / f"{v['vehicle']}.yaml").exists():
                seen.add(v["vehicle"])
                out.append((v["vehicle"], vdir / f"{v['vehicle']}.yaml"))
        return out

    # ------------------------------------------------------------------ chapters
    def characteristics(self) -> list[dict]:
        plain = {e["vehicle"]: e for e in rp.vehicles(self.manifest) if e["base"]}
        chosen = [plain[k] for k in CHARACTERISTIC_VEHICLES if k in plain] or \
            list(plain.values())[:2]
        return [self.variant_block(e["base"]) for e in chosen]

    def design(self) -> dict:
        rows = self.table("perturbation")
        groups = []
        for e in rp.perturbations(self.manifest):
            mine = [r for r in rows if r.get("parameter") == e["parameter"]]
            mine.sort(key=lambda r: num(r.get("factor")) or 0.0)
            key = f"perturb_{e['vehicle']}_{e['parameter']}"
            groups.append({"parameter": e["parameter"], "key": key,
                           "vehicle": self.label(e["base"]) if e["base"] else e["vehicle"],
                           "img": self.fig(f"study-{key}.png"),
                           "base_phi10": f1(self.phi10(e["base"]["id"])) if e["base"] else "–",
                           "rows": [self.effect(r, f"×{num(r['factor']):g}") for r in mine]})
        return {"groups": groups}

    def comparison(self) -> dict:
        radii = [float(r) for r in self.config.get("comparison_radii_m", [10, 50, 150])]
        rows = []
        for r in self.table("comparison"):
            rows.append({"label": self.label(r["variant"]), "phi10": f1(r.get("phi10_deg")),
                         "region1": rng(r.get("region_I_V_min_kmh"), r.get("region_I_V_max_kmh")),
                         "tau0": [f1(r.get(f"tau0_V_R{x:g}_kmh"), 0) for x in radii]})
        out = []
        for e in rp.vehicles(self.manifest):
            out.append({"vehicle": e["vehicle"], "name": self.label(e["base"] or e["empty"]),
                        "rider": self.variant_block(e["base"]) if e["base"] else None,
                        "empty": self.variant_block(e["empty"], maps=False) if e["empty"]
                        else None})
        return {"vehicles": out, "rows": rows, "radii": [f"{r:g}" for r in radii],
                "phi10_img": self.fig("study-vehicles_phi10.png") if out else None}

    def overlays(self, kind: str, prefix: str) -> list[dict]:
        out = []
        for v in rp.of_kind(self.manifest, kind):
            base = rp.base_of(v, self.manifest)
            out.append({"label": self.label(v), "key": f"{prefix}_{v['id']}",
                        "img": self.fig(f"study-{prefix}_{v['id']}.png"),
                        "base": self.label(base) if base else "–"})
        return out

    def ev(self) -> dict:
        rows = self.table("powertrain")
        return {"entries": self.overlays("bodies", "bodies"),
                "rows": [dict(self.effect(r, self.label(r["variant"])),
                              added=f1(r.get("added_mass_kg"), 1)) for r in rows],
                "base": self.label(rows[0]["base"]) if rows else "–"}

    def posture(self) -> dict:
        rows = self.table("posture")
        check = (self.config.get("posture") or {}).get("speed_check", {})
        out = []
        for r in rows:
            e = self.effect(r, r.get("label") or self.label(r["variant"]))
            e.update(pitch=f1(r.get("pitch_deg"), 0), lean=f1(r.get("lean_deg"), 0),
                     speed=f1(r.get("check_V_kmh"), 2) if r.get("check_valid") == "True"
                     else f"{f1(r.get('check_V_kmh'), 2)} (invalid)")
            out.append(e)
        return {"entries": self.overlays("posture", "posture"), "rows": out,
                "roll": f"{float(check.get('roll_deg', 15)):g}",
                "radius": f"{float(check.get('radius_m', 30)):g}",
                "speed_img": self.fig("study-posture_speed.png") if rows else None}

    def camber(self) -> dict:
        main = rp.main_banked(self.manifest, self.bank_deg)
        if main is None:
            return {"main": None}
        radii = [float(r) for r in self.config.get("line_radii_m", [50, 150])]
        sweep = []
        for r in sorted(self.table("camber"), key=lambda r: num(r.get("bank_deg")) or 0.0):
            e = self.effect(r, f1(r.get("bank_deg"), 0))
            e["tau0_v"] = [f1(r.get(f"tau0_V_R{x:g}_kmh"), 0) for x in radii]
            sweep.append(e)
        return {"main": self.variant_block(main), "sweep": sweep,
                "radii": [f"{r:g}" for r in radii],
                "overlay": {"key": f"bank_{main['id']}", "label": self.label(main),
                            "img": self.fig(f"study-bank_{main['id']}.png")},
                "sweep_img": self.fig("study-bank_sweep.png")}

    def torque(self) -> dict | None:
        v = rp.torque_variant(self.manifest)
        if v is None:
            return None
        df = rd.load_map(self.results, v["id"])
        rows = []
        for r in rp.TORQUE_RADII:
            b = rd.torque_parts_vs_speed(df, r, step=20.0)
            for i, s in enumerate(b["speeds"]):
                parts = [b["parts"][k][i] for k, _ in rd.TORQUE_PARTS]
                big = max(range(len(parts)), key=lambda j: abs(parts[j]))
                order = sorted(range(len(parts)), key=lambda j: -abs(parts[j]))
                rows.append({"radius": f"{r:g}", "speed": f"{s:.0f}",
                             "parts": [f"{p:.2f}" for p in parts], "total": f"{b['total'][i]:.2f}",
                             "dominant": rd.TORQUE_PARTS[big][1],
                             "top2": [(rd.TORQUE_PARTS[j][1], f"{parts[j]:+.1f}")
                                      for j in order[:2]]})
        return {"label": self.label(v), "img": self.fig("study-torque_parts.png"),
                "rows": rows, "names": [n for _, n in rd.TORQUE_PARTS],
                "radii": [f"{r:g}" for r in rp.TORQUE_RADII]}

    def note_for(self, case: str, status: str = "") -> str:
        cases = self.notes.get("cases") or {}
        if case in cases:
            return str(cases[case])
        groups = (["missing_patterns"] if status == "missing" else []) + ["patterns"]
        for group in groups:
            for pattern, text in (self.notes.get(group) or {}).items():
                if fnmatch.fnmatchcase(case, pattern):
                    return str(text)
        return str(self.notes.get("default", "TODO: explain this disagreement."))

    def validation(self) -> dict:
        rows = []
        for r in self.table("validation"):
            status, rel = classify(r)
            note = (self.note_for(r["case"], status) if status in ("over", "disagree", "missing")
                    else "")
            rows.append({"case": r["case"], "thesis": r.get("thesis", ""),
                         "ours": r.get("ours", "") or "–", "unit": r.get("unit", ""),
                         "difference": r.get("difference", "") or "–", "rel": rel,
                         "status": status, "flag": status in ("over", "disagree", "missing"),
                         "note": note, "todo": "TODO" in note})
        options = []
        for r in self.table("options"):
            v = self.by_id.get(r["variant"])
            if v is None:
                continue
            options.append(dict(self.effect(r, self.label(v)), key=f"option_{v['id']}",
                                img=self.fig(f"study-option_{v['id']}.png"), id=v["id"],
                                vehicle=v["vehicle"],
                                regions=self.regions(v["id"]),
                                geometry=r.get("geometry"), equations=r.get("equations")))
        groups: dict[str, list[dict]] = {}
        for r in rows:
            if r["flag"]:
                groups.setdefault(r["note"], []).append(r)
        explanations = [{"note": note, "todo": "TODO" in note, "rows": rs}
                        for note, rs in groups.items()]
        repro = []
        for r in self.table("reproduction"):
            a, b = num(r.get("phi10_ours_deg")), num(r.get("phi10_thesis_program_deg"))
            repro.append({"label": self.label(r["variant"]), "phi10": f1(a, 2),
                          "phi10_prog": f1(b, 2),
                          "dphi10": f1(b - a if a is not None and b is not None else None, 2),
                          "speed": f1(r.get("speed_ours_kmh"), 2),
                          "speed_prog": f1(r.get("speed_thesis_program_kmh"), 2)})
        meta_path = self.results / "tables" / "reproduction.meta.json"
        meta = rd.read_json(meta_path) if meta_path.exists() else {}
        limits = self.table("limits")
        counts = {s: sum(1 for r in rows if r["status"] == s)
                  for s in ("ok", "over", "agree", "disagree", "missing")}
        for unit in ("direction", "sign"):
            counts[f"{unit}_agree"] = sum(1 for r in rows
                                          if r["unit"] == unit and r["status"] == "agree")
            counts[f"{unit}_n"] = sum(1 for r in rows if r["unit"] == unit
                                      and r["status"] in ("agree", "disagree"))
        return {"rows": rows, "counts": counts, "n_flag": sum(r["flag"] for r in rows),
                "explanations": explanations, "repro": repro,
                "repro_n0": f1(meta.get("N0_thesis_program_N"), 1),
                "repro_check": (meta.get("calibration") or {}).get("speed_check") or {},
                "options": options, "limits": limits,
                "limit_cols": list(limits[0].keys()) if limits else []}

    def model(self) -> dict:
        vt = rc.vehicle_tables(self.vehicle_files())
        used = sorted({(v.get("geometry", "thesis"), v.get("equations", "printed"))
                       for v in self.manifest})
        try:
            import studylib
            rule = studylib.EFFECT_RULE
        except ImportError:  # pragma: no cover - studylib sits beside this module
            rule = "see the effect tables' captions"
        return {"vt": vt, "options_used": used, "effect_rule": rule,
                "assumptions": rc.config_assumptions(self.config_text)}

    def appendix(self) -> dict:
        cfg = [self.config_file] + [p for _, p in self.vehicle_files()]
        code = rc.code_files(self.root)
        return {"versions": rc.versions(), "digest": rc.digest(cfg, self.root),
                "code_digest": rc.digest(code, self.root), "n_code": len(code),
                "files": [rc.display_path(p, self.root) for p in cfg],
                "command": self.command, "n_variants": len(self.manifest)}


def classify(row: dict) -> tuple[str, str]:
    """Validation status of one row: ok / over (> 5 %) / agree / disagree / missing."""
    verdict = str(row.get("difference", ""))
    if row.get("unit") in ("direction", "sign") or verdict in ("agree", "disagree") \
            or verdict.startswith("n/a"):
        return (verdict if verdict in ("agree", "disagree") else "missing"), "–"
    thesis, ours = num(row.get("thesis")), num(row.get("ours"))
    if thesis is None or ours is None:
        return "missing", "–"
    denom = max(abs(thesis), abs(ours))
    rel = 0.0 if denom == 0 else abs(ours - thesis) / denom
    return ("over" if rel > 0.05 else "ok"), f"{100 * rel:.1f} %"
