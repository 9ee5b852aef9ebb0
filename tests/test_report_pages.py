"""The printed length of the report: Chromium's print to PDF (A4, the report's print CSS),
pages counted with pypdf. The default report's budget is checked on a default run by
tests/test_default_report.py."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from test_report_browser import CHROMIUM

pytest_plugins = ["test_report_fixtures"]  # the shared `synth` fixture

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))
MAX_PAGES = 36        # the default report's budget (issue 24); the synthetic one is shorter

pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(not Path(CHROMIUM).exists(),
                       reason="Debian's chromium is not installed (.ci/run installs it)"),
]


def printed_pages(path: Path) -> int:
    pytest.importorskip("playwright.sync_api")
    import report_bench

    return report_bench.page_count(report_bench.print_pdf(path))


def test_synthetic_report_prints_within_the_limit(synth):
    pages = printed_pages(synth["out"])
    assert 10 <= pages <= MAX_PAGES
