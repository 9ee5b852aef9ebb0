"""The rendered report in a real browser (Debian's headless Chromium, never a downloaded one):
no console error, no network request, every image decoded, every chapter heading present,
print CSS in force; a full-page screenshot is saved under results/ for a human to look at."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from test_report_fixtures import CHAPTERS

pytest_plugins = ["test_report_fixtures"]  # the shared `synth` fixture

REPO = Path(__file__).resolve().parents[1]
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]

pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(not Path(CHROMIUM).exists(),
                       reason="Debian's chromium is not installed (apt-get install chromium; "
                              ".ci/run installs it)"),
]


def check_in_browser(path: Path, screenshot: Path) -> dict:
    playwright = pytest.importorskip("playwright.sync_api")
    problems, requests = [], []
    with playwright.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}")
                    if m.type in ("error", "warning") else None)
            page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
            page.on("request", lambda r: requests.append(r.url))
            page.goto(path.resolve().as_uri(), wait_until="load")
            page.evaluate("Promise.all(Array.from(document.images).map(i => i.decode()))")
            images = page.evaluate(
                "Array.from(document.images).map(i => [i.naturalWidth, i.naturalHeight])")
            decoded = page.evaluate(
                "Object.fromEntries(Array.from(document.querySelectorAll('figure[id]')).map("
                "f => [f.id, f.querySelector('img').complete ? "
                "f.querySelector('img').naturalWidth : 0]))")
            heads = page.evaluate(
                "Array.from(document.querySelectorAll('h2.chapter')).map(h => h.innerText)")
            screenshot.parent.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(screenshot), full_page=True)
            page.emulate_media(media="print")
            # print CSS in force: table rows are never split across pages (a print-only rule;
            # the chapters themselves follow on, for the page budget)
            print_break = page.evaluate(
                "getComputedStyle(document.querySelector('tr')).breakInside")
            fig_break = page.evaluate(
                "getComputedStyle(document.querySelector('figure')).breakInside")
        finally:
            browser.close()
    return {"problems": problems, "requests": requests, "images": images, "heads": heads,
            "decoded": decoded,
            "print_break": print_break, "fig_break": fig_break}


def assert_report_ok(r: dict, chapters=CHAPTERS) -> None:
    """No console error, no fetch, every image decoded, print CSS in force; with `chapters`
    (default: every chapter of the full report) the chapter headings in order."""
    assert r["problems"] == []
    foreign = [u for u in r["requests"] if not u.startswith(("file:", "data:"))]
    assert foreign == [], "the report fetched something"
    assert r["images"] and all(w > 0 and h > 0 for w, h in r["images"])
    if chapters is not None:
        assert len(r["heads"]) == len(chapters)
        for want, got in zip(chapters, r["heads"], strict=True):
            assert want in got, (want, got)
    assert r["print_break"] == "avoid" and r["fig_break"] == "avoid"


# The figures that answer each study (issue 8): present and decoded by the browser.
ANSWER_FIGURES = ("fig-dashboard", "fig-tornado", "fig-perturb-diff", "fig-bodies-diff",
                  "fig-posture-diff", "fig-bank-diff", "fig-options-diff", "fig-parity",
                  "fig-agreement")


def assert_answer_figures_decoded(r: dict) -> None:
    missing = [k for k in ANSWER_FIGURES if r["decoded"].get(k, 0) <= 0]
    assert missing == [], f"not in the report or not decoded: {missing}"


def test_synthetic_report_in_chromium(synth):
    r = check_in_browser(synth["out"], REPO / "results" / "report-screenshot-synthetic.png")
    assert_report_ok(r)
    assert len(r["images"]) == synth["stats"]["figures"]
    assert_answer_figures_decoded(r)
