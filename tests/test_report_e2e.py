"""The report rules on a real (tiny) pipeline run: figures, reports/report.html, a vehicle
added without any template change, `snakemake --report`, and a byte-identical rerun."""

from __future__ import annotations

import shutil

import pytest
from conftest import snakemake

pytestmark = pytest.mark.slow
REPORT = ["reports/report.html"]


def test_report_rule_renders_every_chapter(tiny_report):
    html = (tiny_report / "reports/report.html").read_text(encoding="utf-8")
    for head in ("Summary", "Model and assumptions", "Characteristics of", "Design parameters",
                 "Vehicle comparison", "EV and hybrids", "Rider posture", "Road camber",
                 "Where the torque comes from", "Validation", "Contour maps of every vehicle",
                 "Every validation row", "Reproducibility"):
        assert f"</span> {head}" in html, head
    assert "--configfile config/test/tiny.yaml" in html  # the command that made it
    assert str(tiny_report) not in html
    figs = sorted((tiny_report / "results/figures").rglob("*.png"))
    assert figs and html.count('src="data:image/png;base64,') >= len(figs)


def test_rerun_from_clean_is_byte_identical(tiny_report, tmp_path):
    first = (tiny_report / "reports/report.html").read_bytes()
    figs = {p.relative_to(tiny_report): p.read_bytes()
            for p in (tiny_report / "results/figures").rglob("*.png")}
    again = tmp_path / "again"
    shutil.copytree(tiny_report, again, symlinks=False)
    shutil.rmtree(again / "results/figures")
    (again / "reports/report.html").unlink()
    proc = snakemake(again, targets=REPORT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (again / "reports/report.html").read_bytes() == first
    for rel, data in figs.items():
        assert (again / rel).read_bytes() == data, rel


def test_added_vehicle_appears_in_the_report(tiny_report, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(tiny_report, run, symlinks=False)
    src = (run / "config/test/vehicles/gtr.yaml").resolve()
    text = src.read_text(encoding="utf-8")
    new = run / "config/test/vehicles/gtr_copy.yaml"
    new.unlink(missing_ok=True)
    new.write_text(text.replace("name: Yamaha GTR FI 125", 'name: "<b>x</b> & \\"y\\""'),
                   encoding="utf-8")
    proc = snakemake(run, targets=REPORT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    html = (run / "reports/report.html").read_text(encoding="utf-8")
    assert 'id="sec-vehicle-gtr-copy"' in html
    assert "&lt;b&gt;x&lt;/b&gt; &amp; &#34;y&#34;" in html and "<b>x</b>" not in html


def test_snakemake_report_works(tiny_report, tmp_path):
    # in a copy: `--report` writes a Snakemake log into its folder, and tiny_report is shared
    run = tmp_path / "run"
    shutil.copytree(tiny_report, run, symlinks=False)
    out = tmp_path / "snakemake-report.zip"
    proc = snakemake(run, "--report", str(out), targets=REPORT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert out.stat().st_size > 0


def test_workflow_report_in_chromium(tiny_report):
    """The report the real report rules render, in headless Chromium: so CI checks a
    pipeline-made report in a browser even where `make report` has not been run."""
    from pathlib import Path

    from test_report_browser import CHROMIUM, assert_report_ok, check_in_browser
    if not Path(CHROMIUM).exists():
        pytest.skip("Debian's chromium is not installed (.ci/run installs it)")
    shot = Path(__file__).resolve().parents[1] / "results" / "report-screenshot-tiny.png"
    assert_report_ok(check_in_browser(tiny_report / "reports/report.html", shot))
