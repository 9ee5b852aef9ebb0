"""The report: self-contained, escaped, numbered, complete and byte-identical on rerun.

Runs on synthetic results (tests/test_report_fixtures.py) shaped like docs/CONTRACT.md, so it
needs neither the solver nor a pipeline run; tests/test_report_e2e.py runs the real rules.
"""

from __future__ import annotations

import csv
import html as htmlmod
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import report_checks
from test_report_fixtures import CHAPTERS, EVIL_NAME, make_figures, render

pytest_plugins = ["test_report_fixtures"]  # the shared `synth` fixture
# a whole synthetic report is built (about 50 CPU-s, shared by the workers): not in test-fast
pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parents[1]

def test_every_chapter_in_order(synth):
    heads = re.findall(r'<h2 id="[^"]+" class="chapter[^"]*"><span class="num">[^<]+</span> '
                       r'([^<]+)</h2>', synth["html"])
    assert len(heads) == len(CHAPTERS)
    for want, got in zip(CHAPTERS, heads, strict=True):
        assert got.startswith(want), (want, got)
    assert synth["stats"]["chapters"] == 10 and synth["stats"]["appendices"] == 3


def test_self_contained_no_fetch(synth):
    h = synth["html"]
    assert "<script" not in h and "<link" not in h and "@import" not in h
    assert "url(" not in h
    srcs = re.findall(r'\ssrc="([^"]*)"', h)
    assert srcs and all(s.startswith("data:image/png;base64,") for s in srcs)
    hrefs = re.findall(r'\shref="([^"]*)"', h)
    # references within the file, and the row-level tables embedded whole as downloads
    embedded = ("data:text/csv;base64,", "data:text/yaml;base64,")
    assert hrefs and all(x.startswith("#") or x.startswith(embedded) for x in hrefs)
    assert any(x.startswith(embedded) for x in hrefs)
    assert "Content-Security-Policy" in h


def test_every_reference_resolves_and_labels_are_unique(synth):
    h = synth["html"]
    ids = re.findall(r'\sid="([^"]+)"', h)
    assert len(ids) == len(set(ids)), "duplicate ids"
    for target in set(re.findall(r'\shref="#([^"]+)"', h)):
        assert target in ids, target
    assert "?" not in re.findall(r'class="ref"[^>]*>[^<]*?(\?)', h)
    fig_nums = re.findall(r'<span class="num">Figure ([0-9A-Z.]+)\.</span>', h)
    tab_nums = re.findall(r'<span class="num">Table ([0-9A-Z.]+)\.</span>', h)
    assert len(fig_nums) == len(set(fig_nums)) == synth["stats"]["figures"]
    assert len(tab_nums) == len(set(tab_nums)) == synth["stats"]["tables"]
    assert fig_nums[0] == "3.1"  # chapter-relative numbering


def test_html_in_names_is_escaped_everywhere(synth):
    h = synth["html"]
    assert "<b>x</b>" not in h and "<i>with markup</i>" not in h
    escaped = htmlmod.escape(EVIL_NAME, quote=True).replace("&#x27;", "&#39;")
    assert escaped.replace("&quot;", "&#34;") in h
    # the vehicle is there as data: a parameter-table column, a comparison section, figures
    assert h.count(escaped.replace("&quot;", "&#34;")) >= 5
    assert "&lt;i&gt;with markup&lt;/i&gt; &amp; an ampersand" in h


def _download(html, file):
    """The bytes of the CSV that `html` embeds as the download named `file`."""
    import base64

    found = re.search(r'download="' + re.escape(file) + r'" href="data:text/csv;base64,([^"]+)"',
                      html)
    assert found, file
    return base64.b64decode(found.group(1)).decode()


def test_reproduction_table_when_the_pipeline_writes_one(synth):
    section = synth["html"].split('id="sec-reproduction"')[1].split('id="sec-limits"')[0]
    assert "N<sub>0</sub> = 432.0 N" in section
    # every variant's row is embedded, byte for byte the run's table
    rows = _download(section, "reproduction.csv")
    assert rows == (synth["results"] / "tables" / "reproduction.csv").read_text()


def test_added_vehicle_appears_without_template_change(synth):
    h = synth["html"]
    assert 'id="sec-vehicle-evil"' in h
    # with its rider charted and mapped; the empty variants are compared on the metrics only
    assert 'id="fig-vchart-evil"' in h and 'id="fig-vchart-evil-empty"' not in h
    assert 'id="fig-vmaps-evil"' in h


def _esc(text: str) -> str:
    return htmlmod.escape(text, quote=True).replace("&quot;", "&#34;")


def test_every_validation_row_in_the_appendix_and_each_disagreement_explained(synth):
    h = synth["html"]
    with open(synth["results"] / "tables" / "validation.csv", newline="") as f:
        cases = [row["case"] for row in csv.DictReader(f)]
    assert cases
    appendix = h.split('id="app-validation"')[1].split('id="app-repro"')[0]
    embedded = _download(appendix, "validation.csv")
    assert [r["case"] for r in csv.DictReader(embedded.splitlines())] == cases
    section = h.split('id="sec-disagreements"')[1].split('id="sec-options-effect"')[0]
    for case in ["phi10 " + EVIL_NAME, "p x1.2: torque (disagree)", "II: V max (missing)"]:
        assert _esc(case) in section
    assert "tau0 line" not in section and "τ0 line (" not in section  # agreement: no note
    causes = re.findall(r'<div class="note[^"]*">\s*<p><strong>([^<]+)</strong>', section)
    # grouped by cause (reports/validation_notes.yaml): phi10, the torque direction, and the
    # missing region-table value; each listed once
    assert len(causes) == len(set(causes)) == 3
    assert any(c.startswith("φ10") for c in causes)
    assert any(c.startswith("Torque direction") for c in causes)


def test_summary_numbers_come_from_the_data(synth):
    summary = synth["html"].split('id="ch-summary"')[1].split('id="ch-model"')[0]
    assert "Motorcycle 1 26.4°" in summary  # phi10 = 24 * 1.1 in the synthetic data
    assert "Kymco Grand King 125 24.0°" in summary
    assert 'id="tab-ranking"' in summary and 'id="tab-glossary"' in summary
    # the QA figures are the validation chapter's, not the summary's
    assert "Validation: of 4 published values" not in summary
    validation = synth["html"].split('id="ch-validation"')[1]
    assert "Validation: of 4 published values (φ10, speeds) 3 are matched within 5 %" in validation
    assert "of 2 effect directions 1 agree; of 1 region and line signs 1 agree" in validation


def test_page_one_ranks_the_fleet_by_the_largest_lateral_acceleration(synth):
    """The ranking's first column is the largest lateral acceleration at R 10 m, largest
    first; the synthetic values grow with the length of the variant id."""
    table = synth["html"].split('id="tab-ranking"')[1].split("</table>")[0]
    rows = re.findall(r"<tr><th>([^<]+)</th><td class=\"n\">([0-9.]+)", table)
    values = [float(v) for _, v in rows]
    assert len(rows) >= 2 and values == sorted(values, reverse=True)


def test_no_timestamps_or_machine_paths(synth):
    h = synth["html"]
    assert not re.search(r"\b20\d\d-\d\d-\d\d\b", h)
    assert not re.search(r"\b\d\d:\d\d:\d\d\b", h)
    assert str(synth["root"]) not in h and "/tmp/" not in h


def test_rendering_twice_is_byte_identical(synth, tmp_path):
    out2 = tmp_path / "again.html"
    render(synth["results"], synth["cfg"], synth["vdir"], out2)
    assert out2.read_bytes() == synth["out"].read_bytes()


def test_invalid_states_are_masked(synth):
    import matplotlib.pyplot as plt
    from lib.report import data as rd
    from lib.report import rv_plane

    m = rd.load_map(synth["results"], "grand_king")
    garbage = np.where(m["valid"], m["steering_torque"], 1e6)  # where the state is invalid
    m = m.with_fields(steering_torque=garbage)
    R, V, bad, Z = rd.grid(m, "steering_torque")
    assert bad.sum() == (~m["valid"]).sum() > 0
    fig, ax = plt.subplots()
    rv_plane.contour_map(ax, m, "steering_torque", "τ", None, "RdBu_r", "%.1f")
    filled = [c for c in ax.collections if hasattr(c, "levels")]
    assert filled and max(np.max(c.levels) for c in filled) < 1e3
    plt.close(fig)


def test_unknown_reference_is_an_error():
    from lib.report import render as render_report

    n = render_report.Numbering(known={"fig-a": "1.1"})
    assert n.ref("fig-a") == "1.1"
    with pytest.raises(KeyError):
        n.ref("fig-missing")
    n.chapter("ch-x", "X")
    n.fig("fig-b")
    with pytest.raises(ValueError):
        n.fig("fig-b")


def test_config_assumptions_keep_their_rationale():
    from lib.report import inputs as rc

    text = ("a:\n  b: 1.5   # why b\n  c: 2\nd: x  # why d\n"
            "pos:   # battery places\n  - {x: 1, y: 2}\n  - {x: 3, z: 4}\n")
    assert rc.config_assumptions(text) == [
        {"key": "a.b", "value": "1.5", "table": None, "comment": "why b"},
        {"key": "d", "value": "x", "table": None, "comment": "why d"},
        {"key": "pos", "value": "", "comment": "battery places",
         "table": {"columns": ["x", "y", "z"], "rows": [[1, 2, None], [3, None, 4]]}}]


def test_templates_autoescape_and_strict():
    import jinja2
    from lib.report import render as render_report

    env = render_report.environment()
    assert env.autoescape is True and env.undefined is jinja2.StrictUndefined
    with pytest.raises(jinja2.UndefinedError):
        env.from_string("{{ missing }}").render()


def test_a_run_with_only_the_vehicle_comparison_renders(synth, tmp_path):
    """Every study but the comparison disabled: the chapters say so instead of failing."""
    import json

    results = tmp_path / "results"
    shutil.copytree(synth["results"], results)
    manifest = json.loads((results / "manifest.json").read_text())
    keep = [v for v in manifest if v["study"] == "comparison"]
    (results / "manifest.json").write_text(json.dumps(keep))
    # (validation.csv stays: the pipeline always writes it, and a missing one is an error)
    for name in ("perturbation", "powertrain", "posture", "camber", "options"):
        (results / "tables" / f"{name}.csv").unlink()
    for p in (results / "figures").glob("study-*.png"):
        p.unlink()
    make_figures(results, synth["cfg"])
    stats = render(results, synth["cfg"], synth["vdir"], tmp_path / "r.html")
    h = (tmp_path / "r.html").read_text(encoding="utf-8")
    assert stats["chapters"] == 10
    assert "No perturbation variants in this run" in h
    assert "No banked-road variants in this run" in h
    assert "No model-option variants in this run" in h


def test_no_number_is_printed_for_an_invalid_state(synth):
    """Table 5.1 against results/tables/metrics.csv: every metric whose state is invalid (the
    synthetic data leave every seventh without one) prints "–", every valid one a number."""
    from test_report_fixtures import make_plan

    with open(synth["results"] / "tables" / "metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    plan = make_plan(synth["results"], synth["cfg"])
    heads, cells = report_checks.dashboard_cells(synth["html"])
    checked, invalid, wrong = report_checks.dashboard_against_states(synth["html"], rows, plan)
    assert wrong == []
    assert checked == len(heads) * len({k[0] for k in cells}) and invalid > 0
    # page one's ranking: the same metrics, with rank marks
    checked, _, wrong = report_checks.dashboard_against_states(synth["html"], rows, plan,
                                                               "tab-ranking")
    assert checked > 0 and wrong == []


def test_the_invalid_value_scan_finds_a_number_planted_in_an_invalid_cell(synth):
    """The negative test of the scan: the rendered table with one '–' replaced by a number."""
    from test_report_fixtures import make_plan

    with open(synth["results"] / "tables" / "metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    plan = make_plan(synth["results"], synth["cfg"])
    table = synth["html"].split('id="tab-dashboard"')[1].split("</table>")[0]
    broken_table = table.replace('<td class="n">–', '<td class="n">1.23', 1)
    assert broken_table != table
    broken = synth["html"].replace(table, broken_table)
    wrong = report_checks.dashboard_against_states(broken, rows, plan)[2]
    assert [w[2:] for w in wrong] == [("1.23", "a number for an invalid state")]


def test_the_rendered_report_prints_nothing_unchecked(synth):
    assert report_checks.unchecked_text(synth["html"]) == []
    planted = synth["html"].replace("</body>", "<p>TODO: check this</p></body>")
    assert len(report_checks.unchecked_text(planted)) == 1


def test_the_body_names_no_repository_file(synth):
    assert report_checks.repository_names(synth["html"]) == []
    # the reproducibility appendix may name them; the body may not
    html = synth["html"]
    assert "results/tables/" in html.split('id="app-repro"')[1]
    planted = html.replace('id="app-repro"', 'id="x"><p>see results/tables/regions_a.csv</p><h2 '
                           'id="app-repro"', 1)
    found = report_checks.repository_names(planted)
    assert len(found) == 1 and "results/tables/regions_a.csv" in found[0]
