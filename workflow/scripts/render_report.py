"""Render reports/report.html from results/ and config/ with the jinja2 templates.

One self-contained file: figures embedded as base64 PNG, CSS inline, no script, no fetch.
Chapters, figures and tables are numbered automatically; cross-references resolve in a second
pass, so a reference to a later figure works and an unknown reference is an error.

Snakemake script (see workflow/rules/report.smk) or CLI:
    python workflow/scripts/render_report.py --results results --config config --out FILE
"""


import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # snakemake adds the real script dir

import jinja2  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
if "snakemake" in globals():
    ROOT = Path.cwd()  # the script runs from a copy; the workdir is the repository
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))  # the solver package, for the tyre defaults of each vehicle

import report_context as rctx  # noqa: E402, I001
import measurement_report as mrep  # noqa: E402
TEMPLATES = ROOT / "reports" / "templates"
NOTES = ROOT / "reports" / "validation_notes.yaml"
DEFAULT_COMMAND = "snakemake --cores 2"


class Numbering:
    """Chapter / figure / table numbers, and references to them from the previous pass."""

    def __init__(self, known: dict | None = None):
        self.known = known
        self.labels: dict[str, str] = {}
        self.toc: list[tuple[str, str, str]] = []
        self.chapter_no = 0
        self.appendix_no = 0
        self.current = ""
        self.counts = {"fig": 0, "tab": 0}

    def _label(self, key: str, value: str) -> str:
        if key in self.labels:
            raise ValueError(f"report label used twice: {key!r}")
        self.labels[key] = value
        return value

    def chapter(self, key: str, title: str) -> str:
        self.chapter_no += 1
        self.current = str(self.chapter_no)
        self.counts = {"fig": 0, "tab": 0}
        self.toc.append((key, self.current, title))
        return self._label(key, self.current)

    def appendix(self, key: str, title: str) -> str:
        self.current = chr(ord("A") + self.appendix_no)
        self.appendix_no += 1
        self.counts = {"fig": 0, "tab": 0}
        self.toc.append((key, f"Appendix {self.current}", title))
        return self._label(key, self.current)

    def fig(self, key: str) -> str:
        self.counts["fig"] += 1
        return self._label(key, f"{self.current}.{self.counts['fig']}")

    def tab(self, key: str) -> str:
        self.counts["tab"] += 1
        return self._label(key, f"{self.current}.{self.counts['tab']}")

    def ref(self, key: str) -> str:
        if self.known is None:
            return "?"
        if key not in self.known:
            raise KeyError(f"reference to unknown report label {key!r}")
        return self.known[key]

    def n(self, prefix: str) -> int:
        return sum(1 for k in self.labels if k.startswith(prefix))


def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters["slug"] = lambda s: "".join(c if c.isalnum() else "-" for c in str(s)).lower()
    return env


def findings(d: dict) -> list[str]:
    """The summary's findings, each a sentence with numbers taken from the chapters' data."""
    out = []
    rows = d["comparison"]["rows"]
    if rows:
        parts = "; ".join(f"{r['label']} {r['phi10']}°" for r in rows)
        out.append(f"Largest valid roll angle at R = 10 m (φ10): {parts}.")
    for c in d["characteristics"]:
        reg = {r["name"]: r for r in c["regions"]}
        if "region I" in reg:
            tau0 = reg.get("line τ0", {})
            where = (f"the τ0 line runs at {tau0['V']} km/h" if tau0.get("n")
                     else "there is no τ0 line in the usable envelope")
            out.append(f"{c['label']}: region I (δ > 0, τ < 0, the thesis's 'suitable' region) "
                       f"covers {reg['region I']['V']} km/h and roll {reg['region I']['phi']}°; "
                       f"{where}.")
    moves = [(abs(r["dphi10_value"]), g["parameter"], r) for g in d["design"]["groups"]
             for r in g["rows"] if r["dphi10_value"] is not None]
    if moves:
        moves.sort(key=lambda m: (-m[0], m[1]))
        _, p, r = moves[0]
        out.append(f"Of the design parameters, {p} moves φ10 most: {p} {r['first']} gives "
                   f"{r['phi10']}° ({r['dphi10']}° from the base).")
    for r in d["ev"]["rows"]:
        out.append(f"{r['label']}: φ10 {r['phi10']}° ({r['dphi10']}° from {d['ev']['base']}).")
    prow = d["posture"]["rows"]
    if prow:
        sp = "; ".join(f"{r['first']} {r['speed']} km/h" for r in prow)
        out.append(f"Speed at R = {d['posture']['radius']} m, φ = {d['posture']['roll']}°: "
                   f"{sp}.")
    if d["camber"]["main"] and d["camber"]["sweep"]:
        sw = ", ".join(f"{r['first']}° → {r['phi10']}°" for r in d["camber"]["sweep"])
        out.append(f"Road bank angle against φ10: {sw}.")
    if d["torque"] and d["torque"]["rows"]:
        hi = max(d["torque"]["rows"], key=lambda r: (float(r["radius"]), float(r["speed"])))
        (n1, v1), (n2, v2) = hi["top2"]
        out.append(f"{d['torque']['label']} at R = {hi['radius']} m and {hi['speed']} km/h: "
                   f"the two largest torque parts are {n1} ({v1} N m) and {n2} ({v2} N m), "
                   f"while the total the rider holds is {hi['total']} N m.")
    chars = {c["id"]: c for c in d["characteristics"]}
    for o in d["validation"]["options"]:
        regs = [r["name"].removeprefix("region ") for r in o["regions"] if r["kind"] == "region"]
        tau0 = next((r for r in o["regions"] if r["name"] == "line τ0"), None)
        base = chars.get(o["vehicle"])
        base_regs = ([r["name"].removeprefix("region ") for r in base["regions"]
                      if r["kind"] == "region"] if base else None)
        text = (f"{o['first']}: φ10 {o['phi10']}° ({o['dphi10']}° from the default), regions "
                f"{', '.join(regs)}")
        text += f" (default: {', '.join(base_regs)})" if base_regs is not None else ""
        text += (f"; τ0 line at {tau0['V']} km/h." if tau0 and tau0["n"] else
                 "; no τ0 line.")
        out.append(text)
    v = d["validation"]
    if v["rows"]:
        def tally(rows):
            return sum(r["status"] == "ok" for r in rows), sum(r["status"] == "over" for r in rows)

        ranges = [r for r in v["rows"]
                  if r["case"].startswith("Table") and r["unit"] != "direction"]
        scalars = [r for r in v["rows"] if not r["case"].startswith("Table")]
        c = v["counts"]
        (s_ok, s_over), (r_ok, r_over) = tally(scalars), tally(ranges)
        signs = (f"; of {c['sign_n']} region and line signs {c['sign_agree']} agree"
                 if c["sign_n"] else "")
        out.append(f"Validation: of {s_ok + s_over} published values (φ10, speeds) {s_ok} are "
                   f"matched within 5 %; of {r_ok + r_over} region-table range ends {r_ok}; of "
                   f"{c['direction_n']} effect directions {c['direction_agree']} agree{signs}; "
                   f"{c['missing']} published values have no counterpart here (a line or region "
                   "that does not occur). Each mismatch is explained in the validation chapter.")
    out += diagnostics_findings(d["validation"])
    return out


def diagnostics_findings(v: dict) -> list[str]:
    """The two diagnostics of the validation chapter: the thesis's own program, the limits."""
    out = []
    moved = sorted((r for r in v["repro"] if r["dphi10"] not in ("", "–", None)),
                   key=lambda r: -abs(float(r["dphi10"])))[:3]
    if moved:
        parts = "; ".join(f"{r['label']} {r['phi10_prog']}° (ours {r['phi10']}°)" for r in moved)
        out.append("Re-run with the thesis's own program (the appendix's choices including its "
                   f"rear-tyre D0 typo, N0 recalibrated to {v['repro_n0']} N on the same case), "
                   f"φ10 moves most for: {parts}. The validation chapter sets every such value "
                   "beside the published one: the typo explains most of the φ10 gaps.")
    whipple = [r for r in v["limits"] if r.get("limit", "").startswith("Whipple")]
    if whipple:
        worst = max(abs(float(r["difference"])) for r in whipple
                    if r["quantity"].startswith("steer torque"))
        out.append(f"Exact limit: the Whipple benchmark bicycle (no slip, knife-edge wheels) "
                   f"matches the linearised benchmark's steady turns to {worst:.1e} N m of steer "
                   f"torque over {len(whipple) // 2} cases.")
    return out


def build(results: Path, config_file: Path, vehicles_dir: Path,
          command: str = DEFAULT_COMMAND, notes: Path = NOTES) -> tuple[str, dict]:
    c = rctx.Context(results, config_file, vehicles_dir, notes, command, ROOT)
    data = {
        "characteristics": c.characteristics(), "design": c.design(),
        "comparison": c.comparison(), "ev": c.ev(),
        "posture": c.posture(), "camber": c.camber(), "torque": c.torque(),
        "validation": c.validation(), "model": c.model(), "appendix": c.appendix(),
        "manifest": c.manifest,
        "measurement": mrep.chapter(results, c.fig, {v["id"]: v["label"] for v in c.manifest}),
    }
    data["findings"] = findings(data)
    env = environment()
    template = env.get_template("report.html.j2")
    first = Numbering()
    template.render(num=first, **data)
    final = Numbering(known=first.labels)
    html = template.render(num=final, toc=first.toc, **data)
    stats = {"chapters": sum(1 for _, n, _ in first.toc if not n.startswith("Appendix")),
             "appendices": sum(1 for _, n, _ in first.toc if n.startswith("Appendix")),
             "figures": first.n("fig-"), "tables": first.n("tab-"),
             "figure_files": len(set(c.fig.used))}
    return html, stats


def write(html: str, out: Path) -> None:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(out.suffix + ".tmp")
    tmp.write_text(html, encoding="utf-8", newline="\n")
    tmp.replace(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--config", type=Path, default=Path("config/config.yaml"))
    ap.add_argument("--vehicles", type=Path, default=Path("config/vehicles"))
    ap.add_argument("--out", type=Path, default=Path("reports/report.html"))
    ap.add_argument("--command", default=DEFAULT_COMMAND)
    a = ap.parse_args(argv)
    html, stats = build(a.results, a.config, a.vehicles, a.command)
    write(html, a.out)
    print(f"{a.out}: {len(html.encode()) / 1e6:.2f} MB, " +
          ", ".join(f"{k} {v}" for k, v in stats.items()))
    return 0


if "snakemake" in globals():
    sm = snakemake  # noqa: F821
    html, stats = build(Path(sm.input.manifest).parent, Path(sm.input.config),
                        Path(sm.input.vehicles[0]).parent, sm.params.command)
    write(html, Path(sm.output[0]))
    Path(sm.log[0]).parent.mkdir(parents=True, exist_ok=True)
    Path(sm.log[0]).write_text(f"{sm.output[0]}: {len(html.encode())} bytes, " +
                               ", ".join(f"{k} {v}" for k, v in stats.items()) + "\n")
elif __name__ == "__main__":
    sys.exit(main())
