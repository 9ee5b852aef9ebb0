"""Size and printed length of a rendered report: Chromium's print to PDF (A4), pages counted
with pypdf. Prints one line per report.

    .venv/bin/python benchmarks/report_bench.py [reports/report.html ...]
"""

from __future__ import annotations

import io
import shutil
import sys
from pathlib import Path

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]


def print_pdf(path: Path) -> bytes:
    """The report printed by headless Chromium as A4 (its print CSS in force)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        try:
            page = browser.new_page()
            page.goto(Path(path).resolve().as_uri(), wait_until="load")
            page.evaluate("Promise.all(Array.from(document.images).map(i => i.decode()))")
            return page.pdf(format="A4", prefer_css_page_size=True)
        finally:
            browser.close()


def page_count(pdf: bytes) -> int:
    from pypdf import PdfReader

    return len(PdfReader(io.BytesIO(pdf)).pages)


def main(paths: list[str]) -> int:
    for p in paths or ["reports/report.html"]:
        pdf = print_pdf(Path(p))
        print(f"{p}: {Path(p).stat().st_size / 1e6:.2f} MB, {page_count(pdf)} A4 pages")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
