"""Scale: with 30 vehicle files the pipeline runs, the report keeps one dashboard comparing all
30, puts the per-vehicle charts and maps in appendices, stays under 15 MB and passes the browser
test. Affordable: a coarse grid, only the vehicle comparison (no empty variants)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from conftest import make_workdir, snakemake

pytestmark = pytest.mark.slow
N_VEHICLES = 30
MAX_BYTES = 15_000_000


@pytest.fixture(scope="module")
def many(tmp_path_factory):
    run = make_workdir(tmp_path_factory.mktemp("many") / "run")
    vdir = run / "config/test/many"
    vdir.mkdir(parents=True)
    base = yaml.safe_load((run / "config/vehicles/grand_king.yaml").read_text())
    for i in range(N_VEHICLES):
        v = dict(base, name=f"Machine {i + 1:02d}", p=round(1.2 + 0.01 * i, 4))
        (vdir / f"m{i + 1:02d}.yaml").write_text(yaml.safe_dump(v, sort_keys=False))
    cfg = {"vehicles_dir": "config/test/many",
           "maps": {"roll_deg": "0:25:5", "radius_m": "10:150:35"},
           "comparison": {"enabled": True, "empty": False}}
    (run / "config/test/many.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(run, config="config/test/many.yaml", targets=["reports/report.html"],
                     timeout=1800)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    (run / "snakemake-output.txt").write_text(proc.stdout + proc.stderr, encoding="utf-8")
    return run


def test_the_30_vehicle_report_prints_nothing_unchecked_and_every_figure_is_legible(many):
    """The checks of the default report (tests/test_default_report.py) on 30 vehicles: the
    dashboard's 30 rows and the appendix's 56 figures are where crowding would show."""
    import csv

    import report_checks
    from test_report_fixtures import make_plan

    html = (many / "reports/report.html").read_text(encoding="utf-8")
    output = (many / "snakemake-output.txt").read_text(encoding="utf-8")
    assert report_checks.legibility_warnings(output) == []
    assert report_checks.unchecked_text(html) == []
    assert report_checks.repository_names(html) == []
    with open(many / "results/tables/metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    plan = make_plan(many / "results", many / "config/test/many.yaml")
    checked, _, wrong = report_checks.dashboard_against_states(html, rows, plan)
    assert checked >= N_VEHICLES and wrong == []


def test_one_dashboard_compares_all_30_and_the_maps_move_to_an_appendix(many):
    html = (many / "reports/report.html").read_text(encoding="utf-8")
    assert len(html.encode()) < MAX_BYTES
    table = html.split('id="tab-dashboard"')[1].split("</table>")[0]
    names = re.findall(r"<tr><th>(Machine \d\d)", table)
    assert names == [f"Machine {i + 1:02d}" for i in range(N_VEHICLES)]
    assert html.count('id="fig-dashboard"') == 1
    chapter = html.split('id="ch-vehicles"')[1].split('id="ch-ev"')[0]
    assert 'id="fig-vchart-' not in chapter and 'id="fig-vmaps-' not in chapter
    # every vehicle's chart and maps once: the two of the characteristics chapter there, the
    # others in the appendix
    characteristics = html.split('id="ch-characteristics"')[1].split('id="ch-design"')[0]
    shown = characteristics.count('id="fig-chart-m')
    assert shown == 2 and characteristics.count('id="fig-maps-m') == 2
    appendix = html.split('id="app-vehicles"')[1]
    assert appendix.count('id="fig-vchart-m') == N_VEHICLES - shown
    assert appendix.count('id="fig-vmaps-m') == N_VEHICLES - shown


def test_the_30_vehicle_report_in_chromium(many):
    from test_report_browser import (
        CHROMIUM,
        assert_report_ok,
        check_in_browser,
    )
    if not Path(CHROMIUM).exists():
        pytest.skip("Debian's chromium is not installed (.ci/run installs it)")
    r = check_in_browser(many / "reports/report.html", many / "screenshot.png")
    assert_report_ok(r, chapters=None)
    assert r["decoded"].get("fig-dashboard", 0) > 0
    assert all(w > 0 for k, w in r["decoded"].items() if k.startswith("fig-vmaps-"))
