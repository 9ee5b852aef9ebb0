"""The data of every chapter, from results/, the config and the plan. Numbers stay numbers
(None where there is none): the templates format them with the filters of render.py. Study
rows are joined to the thesis's published values by structured keys (study, variant,
quantity) of results/tables/validation.csv, never by text."""

from __future__ import annotations

import base64
from pathlib import Path

import yaml

from solver.io import read_table
from workflow.lib.report_plan import variant_figures

from ..studylib import EFFECT_RULE
from . import data as rd
from . import inputs as ri
from .metrics_table import metric_table_index

# The thesis's verdict per region and line (Table 4-4, last column; 5-9 for I', I'').
SUITABILITY = {"I": "suitable", "II": "acceptable", "III": "unsuitable",
               "IV": "invalid: beyond φ10 or outside the tyres' envelope",
               "I'": "under-steer (banked road)", "I''": "δ < 0 held with τ < 0",
               "tau0": "suitable", "delta0": "unsuitable (critical steer)"}
LINE_LABEL = {"phi10": "line φ10", "delta0": "line δ0 = ξ∞", "tau0": "line τ0",
              "xi1": "line ξ1"}
VEHICLE_COLUMNS = 6
EFFECTS = (("torque", "torque"), ("tau0", "tau0_line"), ("ratio", "ratio"),
           ("delta0", "xi_inf_line"))


class Figures:
    """Figures embedded as base64 PNG data URIs, read from results/figures/."""

    def __init__(self, root: Path):
        self.root = Path(root)
        self.used: list[str] = []

    def __call__(self, rel: str) -> str:
        payload = (self.root / rel).read_bytes()
        self.used.append(rel)
        return "data:image/png;base64," + base64.b64encode(payload).decode("ascii")


class Context:
    def __init__(self, results: Path, plan: dict, config: dict, config_file: Path,
                 vehicle_files: dict, tables: dict, notes: Path, command: str, root: Path):
        self.results, self.root, self.plan, self.config = Path(results), Path(root), plan, config
        self.tables = {name: Path(path) for name, path in tables.items()}
        self.config_file = Path(config_file)
        self.vehicle_files = vehicle_files
        self.manifest = rd.load_manifest(self.results)
        self.fig = Figures(self.results / "figures")
        self.notes = yaml.safe_load(Path(notes).read_text(encoding="utf-8")) or {}
        self.command = command
        self.validation_rows = self.table("validation")
        self.published = {(r["variant"], r["quantity"]): r for r in self.validation_rows
                          if r["unit"] == "direction" and r["variant"]}

    # ------------------------------------------------------------------ helpers
    def label(self, vid: str) -> str:
        return self.plan["labels"].get(vid, vid)

    def approximate(self, vid: str) -> bool:
        return vid in self.plan["approximate"]

    def table(self, name: str) -> list[dict]:
        """The rows of one of the report's input tables (name -> file, from the rule's inputs).
        A study the config does not run has no entry, so no rows; a listed table that is
        missing or malformed is an error naming the file, never an empty chapter."""
        path = self.tables.get(name)
        return [] if path is None else read_table(path)

    def phi10(self, vid):
        return rd.num(rd.load_lines(self.results, vid).get("phi10_deg"))

    def regions(self, vid) -> list[dict]:
        out = []
        for r in self.table(f"regions_{vid}"):
            count = int(float(r.get("count") or 0))
            if r["kind"] == "region" and count == 0:
                continue
            absent = count == 0
            out.append({"kind": r["kind"], "key": r["name"],
                        "name": LINE_LABEL.get(r["name"], r["name"]) if r["kind"] == "line"
                        else f"region {r['name']}",
                        "n": count, "delta": None if absent else r.get("steer"),
                        "tau": None if absent else r.get("torque"),
                        "xi": None if absent else r.get("ratio"),
                        "R": [rd.num(r.get("R_min_m")), rd.num(r.get("R_max_m"))],
                        "V": [rd.num(r.get("V_min_kmh")), rd.num(r.get("V_max_kmh"))],
                        "phi": [rd.num(r.get("roll_min_deg")), rd.num(r.get("roll_max_deg"))],
                        "note": "does not occur" if absent else SUITABILITY.get(r["name"], "")})
        return out

    def variant_block(self, vid: str, maps: bool = True, chart: bool = True) -> dict:
        figs = variant_figures(vid)
        return {"id": vid, "label": self.label(vid), "phi10": self.phi10(vid),
                "approximate": self.approximate(vid),
                "chart": self.fig(figs["chart"]) if chart else None,
                "maps": self.fig(figs["maps"]) if maps else None,
                "regions": self.regions(vid)}

    def effect(self, row: dict, first: str) -> dict:
        """One effect-table row: our direction per quantity beside the thesis's (joined on
        variant and quantity), φ10 and the mean torque change, as values."""
        cells, source = {}, ""
        for key, col in EFFECTS:
            pub = self.published.get((row.get("variant"), col))
            source = source or (pub["source"] if pub else "")
            cells[key] = {"ours": row.get(col, ""), "thesis": pub["thesis"] if pub else "",
                          "agree": (pub["verdict"] == "agree") if pub else None}
        return {"first": first, "variant": row.get("variant", ""),
                "label": self.label(row.get("variant", "")), "source": source, **cells,
                "phi10": rd.num(row.get("phi10_deg")),
                "dphi10": rd.num(row.get("phi10_change_deg")),
                "dtau": rd.num(row.get("torque_mean_change_Nm"))}

    def study_figure(self, key: str) -> str | None:
        spec = next((f for f in self.plan["study_figures"] if f["key"] == key), None)
        return self.fig(spec["file"]) if spec else None

    # ------------------------------------------------------------------ chapters
    def characteristics(self) -> list[dict]:
        return [self.variant_block(v) for v in self.plan["characteristics"]]

    def design(self) -> dict:
        rows = self.table("perturbation")
        groups = []
        for e in self.plan["perturbations"]:
            mine = sorted((r for r in rows if r.get("parameter") == e["parameter"]),
                          key=lambda r: rd.num(r.get("factor")) or 0.0)
            groups.append({"parameter": e["parameter"],
                           "rows": [dict(self.effect(r, ""), factor=rd.num(r["factor"]))
                                    for r in mine]})
        base = self.plan["perturbations"][0]["base"] if self.plan["perturbations"] else None
        return {"groups": groups, "base": self.label(base) if base else "",
                "base_phi10": self.phi10(base) if base else None,
                "diff_img": self.study_figure("perturb_diff"),
                "lines_img": self.study_figure("perturb_lines"),
                "tornado_img": self.study_figure("tornado"),
                "tornado": self.tornado_rows()}

    def metrics(self) -> dict:
        return metric_table_index(self.table("metrics"))

    def tornado_rows(self) -> list[dict]:
        """Per parameter: the change of each tornado metric at its factor furthest from 1
        on each side (low, high), for the finding under the tornado."""
        index = self.metrics()
        out = []
        for e in self.plan["perturbations"]:
            for x in (e["variants"][0], e["variants"][-1]):
                for metric in self.plan["tornado_metrics"]:
                    b = index.get((e["base"], metric["name"]))
                    m = index.get((x["id"], metric["name"]))
                    if b and m and b["value"] is not None and m["value"] is not None:
                        out.append({"parameter": e["parameter"], "factor": x["factor"],
                                    "metric": metric["name"], "title": metric["title"],
                                    "change": m["value"] - b["value"], "unit": m["unit"]})
        return out

    def intervals(self) -> dict:
        """{(variant, metric): uncertainty row} of results/tables/uncertainty.csv (absent when
        the config runs no uncertainty study)."""
        rows = self.table("uncertainty") if "uncertainty" in self.tables else []
        return {(r["variant"], r["metric"]): {
            "low": rd.num(r.get("low")), "high": rd.num(r.get("high")),
            "contributor": r.get("contributor") or "",
            "option_low": rd.num(r.get("option_low")),
            "option_high": rd.num(r.get("option_high"))} for r in rows}

    def dashboard(self) -> dict:
        index, intervals = self.metrics(), self.intervals()
        cols = self.plan["dashboard_metrics"]
        rows = []
        for e in self.plan["vehicles"]:
            for slot in ("base", "empty"):
                vid = e[slot]
                if vid:
                    cells = []
                    for c in cols:
                        m = index.get((vid, c["name"])) or {}
                        iv = intervals.get((vid, c["name"])) or {}
                        cells.append({"value": m.get("value"), "reason": m.get("reason", ""),
                                      "low": iv.get("low"), "high": iv.get("high"),
                                      "option_low": iv.get("option_low"),
                                      "option_high": iv.get("option_high")})
                    rows.append({"id": vid, "label": self.label(vid), "empty": slot == "empty",
                                 "approximate": self.approximate(vid), "values": cells})
        return {"columns": cols, "rows": rows, "img": self.study_figure("dashboard"),
                "has_intervals": bool(intervals)}

    def downloads(self) -> dict:
        """{table: {"file", "href", "rows"}}: the row-level tables the report links rather
        than prints (issue 24), each embedded whole as a data: URI, so the single HTML file
        keeps them; the bytes are the run's own CSV."""
        out = {}
        for name in ("validation", "reproduction", "limits", "uncertainty",
                     "uncertainty_pairs", "metrics"):
            path = self.tables.get(name)
            if path is None or not Path(path).exists():
                continue
            data = Path(path).read_bytes()
            out[name] = {"file": Path(path).name, "rows": max(data.count(b"\n") - 1, 0),
                         "href": "data:text/csv;base64," + base64.b64encode(data).decode()}
        data = self.config_file.read_bytes()
        out["config"] = {"file": self.config_file.name, "rows": data.count(b"\n"), "unit": "lines",
                         "href": "data:text/yaml;base64," + base64.b64encode(data).decode()}
        return out

    def fleet_intervals(self) -> dict:
        """The with-rider vehicles of the uncertainty study on the dashboard's metrics: each
        value with its interval and model-option range, and the fleet in order of each metric
        with the paired differences' verdicts (lib/report/comparisons.py)."""
        from .comparisons import interval_table, ordering, pair_index

        intervals = self.intervals()
        if not intervals:
            return {"vehicles": [], "rows": [], "orders": [], "contributors": [],
                    "n_intervals": 0}
        vids = [e["base"] for e in self.plan["vehicles"]
                if e["base"] and any(k[0] == e["base"] for k in intervals)]
        index = self.metrics()
        values = {(v, m["name"]): (index.get((v, m["name"])) or {}).get("value")
                  for v in vids for m in self.plan["dashboard_metrics"]}
        pairs = pair_index(self.table("uncertainty_pairs"))
        orders = []
        for m in self.plan["dashboard_metrics"]:
            order = ordering(m["name"], {v: values[(v, m["name"])] for v in vids}, pairs)
            orders.append({"metric": m, "ranked": [dict(o, label=self.label(o["variant"]))
                                                   for o in order]})
        rows = interval_table(self.plan["dashboard_metrics"], vids, intervals, values)
        named = [c["contributor"] for r in rows for c in r["cells"]
                 if c["contributor"] and c["low"] is not None]
        contributors = [{"source": k, "n": named.count(k)}
                        for k in sorted(set(named), key=lambda k: (-named.count(k), k))]
        return {"vehicles": [self.label(v) for v in vids], "rows": rows, "orders": orders,
                "contributors": contributors, "n_intervals": len(named)}

    def comparison(self) -> dict:
        rows = []
        for r in self.table("comparison"):
            rows.append({"label": self.label(r["variant"]), "phi10": rd.num(r.get("phi10_deg")),
                         "approximate": self.approximate(r["variant"]),
                         "region1": [rd.num(r.get("region_I_V_min_kmh")),
                                     rd.num(r.get("region_I_V_max_kmh"))],
                         "tau0": [rd.num(r.get(f"tau0_V_R{x:g}_kmh"))
                                  for x in self.plan["comparison_radii_m"]]})
        out = []
        for e in self.plan["vehicles"]:
            vid = e["base"] or e["empty"]
            out.append({"vehicle": e["vehicle"], "name": self.label(vid),
                        "rider": self.variant_block(e["base"]) if e["base"] else None,
                        "empty": self.variant_block(e["empty"], maps=False, chart=False)
                        if e["empty"]
                        else None})
        return {"vehicles": out, "rows": rows, "radii": self.plan["comparison_radii_m"],
                "in_appendix": self.plan["vehicles_in_appendix"]}

    def ev(self) -> dict:
        rows = self.table("powertrain")
        return {"rows": [dict(self.effect(r, self.label(r["variant"])),
                              added=rd.num(r.get("added_mass_kg"))) for r in rows],
                "base": self.label(rows[0]["base"]) if rows else "",
                "diff_img": self.study_figure("bodies_diff"),
                "lines_img": self.study_figure("bodies_lines")}

    def posture(self) -> dict:
        rows = self.table("posture")
        out = []
        for r in rows:
            e = self.effect(r, r.get("label") or self.label(r["variant"]))
            e.update(pitch=rd.num(r.get("pitch_deg")), lean=rd.num(r.get("lean_deg")),
                     speed=rd.num(r.get("check_V_kmh")),
                     speed_valid=r.get("check_valid") == "True")
            out.append(e)
        check = self.plan["posture_check"]
        return {"rows": out, "roll": check.get("roll_deg"), "radius": check.get("radius_m"),
                "diff_img": self.study_figure("posture_diff"),
                "lines_img": self.study_figure("posture_lines"),
                "speed_img": self.study_figure("posture_speed")}

    def camber(self) -> dict:
        main = self.plan["main_bank"]
        if main is None:
            return {"main": None}
        sweep = []
        for r in sorted(self.table("camber"), key=lambda r: rd.num(r.get("bank_deg")) or 0.0):
            e = self.effect(r, rd.num(r.get("bank_deg")))
            e["bank"] = rd.num(r.get("bank_deg"))
            e["tau0_v"] = [rd.num(r.get(f"tau0_V_R{x:g}_kmh")) for x in self.plan["line_radii_m"]]
            sweep.append(e)
        return {"main": self.variant_block(main), "sweep": sweep,
                "radii": self.plan["line_radii_m"],
                "diff_img": self.study_figure("bank_diff"),
                "sweep_img": self.study_figure("bank_sweep")}

    def torque(self) -> dict | None:
        vid = self.plan["torque_variant"]
        if vid is None:
            return None
        m = rd.load_map(self.results, vid)
        rows = []
        for r in self.plan["torque_radii_m"]:
            b = rd.torque_parts_vs_speed(m, r, step=20.0)
            for i, s in enumerate(b["speeds"]):
                parts = [b["parts"][k][i] for k, _ in rd.TORQUE_PARTS]
                order = sorted(range(len(parts)), key=lambda j: -abs(parts[j]))
                rows.append({"radius": r, "speed": s, "parts": parts, "total": b["total"][i],
                             "dominant": rd.TORQUE_PARTS[order[0]][1],
                             "top2": [(rd.TORQUE_PARTS[j][1], parts[j]) for j in order[:2]]})
        return {"label": self.label(vid), "img": self.study_figure("torque_parts"),
                "rows": rows, "names": [n for _, n in rd.TORQUE_PARTS],
                "radii": self.plan["torque_radii_m"]}

    def validation(self) -> dict:
        """The validation chapter (lib/report/validation_context.py)."""
        from . import validation_context

        return validation_context.chapter(self)

    def model(self) -> dict:
        from solver.studies.design_metrics import FAMILIES

        files = list(self.vehicle_files.items())
        vt = ri.vehicle_tables(files)
        # at most VEHICLE_COLUMNS vehicles per parameter table, so it stays on the page
        chunks = [ri.vehicle_tables(files[i:i + VEHICLE_COLUMNS])
                  for i in range(0, len(files), VEHICLE_COLUMNS)]
        used = sorted({(v["geometry"], v["equations"]) for v in self.manifest})
        return {"vt": vt, "vt_chunks": chunks, "options_used": used, "effect_rule": EFFECT_RULE,
                "default": self.plan["default"],
                "metrics": [{"name": n, "symbol": s, "unit": u, "text": t}
                            for n, s, u, t in FAMILIES],
                "assumptions": ri.stated_assumptions(
                    self.config_file.read_text(encoding="utf-8"))}

    def appendix(self) -> dict:
        cfg = [self.config_file] + list(self.vehicle_files.values())
        code = ri.code_files(self.root)
        return {"versions": ri.versions(), "digest": ri.digest(cfg, self.root),
                "code_digest": ri.digest(code, self.root), "n_code": len(code),
                "files": [ri.display_path(p, self.root) for p in cfg],
                "command": self.command, "n_variants": len(self.manifest)}
