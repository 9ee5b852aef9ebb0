"""The default report, built once per test run (issue 24): the default config through the whole
pipeline in a copy of the workflow (about 4 minutes on two cores), then its page budget, its
text (nothing unchecked, no repository file named in the body, no number for an invalid state),
its figures (none flagged by the save-time legibility check on the run's own data) and its look
in Chromium. A clean clone has no reports/report.html, so without this nothing checked the
report a user gets."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
import report_checks
from conftest import make_workdir, snakemake
from test_report_browser import (
    CHAPTERS,
    CHROMIUM,
    assert_answer_figures_decoded,
    assert_report_ok,
    check_in_browser,
)

pytestmark = pytest.mark.slow
MAX_PAGES = 36        # the default report on A4 (issue 24), the stability chapter included


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    run = make_workdir(tmp_path_factory.mktemp("default") / "run")
    proc = snakemake(run, config=None, targets=[], timeout=3600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    html = (run / "reports/report.html").read_text(encoding="utf-8")
    return {"run": run, "html": html, "output": proc.stdout + proc.stderr}


def test_the_default_run_made_the_report_of_the_default_config(default_run):
    assert "made by <code>snakemake --cores 2</code>" in default_run["html"]


def test_no_figure_of_the_default_report_is_illegible_on_a4(default_run):
    """Every figure is checked when it is saved (minimum printed size, cut-off and overlapping
    texts; lib/report/legibility.py); the run's output holds a warning for each one flagged."""
    assert report_checks.legibility_warnings(default_run["output"]) == []


def test_the_default_report_prints_nothing_unchecked(default_run):
    assert report_checks.unchecked_text(default_run["html"]) == []


def test_the_default_reports_body_names_no_repository_file(default_run):
    assert report_checks.repository_names(default_run["html"]) == []


def test_the_default_fleet_tables_print_no_number_for_an_invalid_state(default_run):
    from test_report_fixtures import make_plan

    run = default_run["run"]
    with open(run / "results/tables/metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    plan = make_plan(run / "results", run / "config/config.yaml")
    for table in ("tab-dashboard", "tab-ranking"):
        checked, _, wrong = report_checks.dashboard_against_states(default_run["html"], rows,
                                                                   plan, table)
        assert checked > 0 and wrong == [], table


def _need_chromium():
    if not Path(CHROMIUM).exists():
        pytest.skip("Debian's chromium is not installed (.ci/run installs it)")


@pytest.mark.browser
def test_the_default_report_prints_within_the_page_budget(default_run):
    _need_chromium()
    pytest.importorskip("playwright.sync_api")
    from lib.report import pdf

    pages = pdf.page_count(pdf.print_pdf(default_run["run"] / "reports/report.html"))
    assert pages <= MAX_PAGES


@pytest.mark.browser
def test_the_default_report_in_chromium(default_run):
    _need_chromium()
    run = default_run["run"]
    r = check_in_browser(run / "reports/report.html", run / "report-screenshot.png")
    # the default config also runs the sensitivity and placement studies (issue 9), the air and
    # acceleration studies (issue 14), the advisor (issue 23) and the stability study (issue
    # 26): their chapters follow the validation chapter
    at = CHAPTERS.index("Validation") + 1
    assert_report_ok(r, CHAPTERS[:at] + ["Which parameters matter", "Beyond the thesis",
                                         "What to change", "Stability"] + CHAPTERS[at:])
    assert_answer_figures_decoded(r)
