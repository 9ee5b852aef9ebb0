"""Issue 8: switching `maps.geometry` or `maps.equations` in config works end to end. The
default (exact, printed) is rendered by tests/test_report_e2e.py; each combination here, one per
switch that the default does not set, runs the tiny pipeline to its report, which then carries
the per-vehicle figures and states the run's options. The other studies are switched off in
these runs: the switch acts on the per-vehicle solves, figures and report, and each study's own
variants are checked at the plan level (tests/test_pipeline_config.py)."""

from __future__ import annotations

import shutil

import pytest
import yaml
from conftest import snakemake

pytestmark = pytest.mark.slow


# (thesis, printed) is left out: (thesis, appendix) switches the geometry through the same
# rules, and the tiny run's model-options study solves and reports Grand King under
# (thesis, printed) itself.
@pytest.mark.parametrize(("geometry", "equations"), [("exact", "appendix"), ("thesis", "appendix")])
def test_every_option_combination_renders(tiny_run, tmp_path, geometry, equations):
    run = tmp_path / "run"
    shutil.copytree(tiny_run, run, symlinks=False)
    config = run / "config/test/tiny.yaml"
    data = yaml.safe_load(config.read_text(encoding="utf-8"))
    data["maps"].update(geometry=geometry, equations=equations)
    for name, block in data.items():
        if isinstance(block, dict) and "enabled" in block and name != "comparison":
            block["enabled"] = False
    config.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    proc = snakemake(run, targets=["reports/report.html"])
    assert proc.returncode == 0, proc.stdout + proc.stderr
    html = (run / "reports/report.html").read_text(encoding="utf-8")
    assert (f"default is geometry <code>{geometry}</code> with equations\n"
            f"<code>{equations}</code>") in html
    for head in ("Summary", "Characteristics of", "Vehicle comparison",
                 "Contour maps of every vehicle"):
        assert f"</span> {head}" in html, head
    # the per-vehicle figure sets follow the switch (issue 8: with a hard-coded default the
    # report had none): every vehicle's characteristic chart is embedded
    manifest = (run / "results/manifest.json").read_text(encoding="utf-8")
    assert f'"geometry": "{geometry}"' in manifest
    for variant in ("grand_king", "gtr"):
        chart = run / f"results/figures/{variant}_chart.png"
        assert chart.stat().st_mtime > config.stat().st_mtime, f"{chart} was not redrawn"
    figures = sorted((run / "results/figures").rglob("*.png"))
    assert figures and html.count('src="data:image/png;base64,') >= len(figures)
