"""The report checks of tests/report_checks.py on planted defects (issue 24: each check has a
negative test). The checks on real reports: tests/test_default_report.py (the default config)
and tests/test_report_many.py (30 vehicles); on the synthetic report: tests/test_report.py."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import report_checks  # noqa: E402
from lib.report import legibility  # noqa: E402


def test_a_figure_flagged_at_save_time_is_found_in_the_runs_output(tmp_path, capsys):
    fig, ax = plt.subplots(figsize=(6.0, 3.0))
    ax.text(0.5, 0.5, "region I", fontsize=9, transform=ax.transAxes)
    ax.text(0.52, 0.5, "region II", fontsize=9, transform=ax.transAxes)
    legibility.save(tmp_path / "broken.png", fig, "fig-parity")
    clean, ax = plt.subplots(figsize=(6.0, 3.0))
    ax.plot([0, 1], [0, 1])
    legibility.save(tmp_path / "clean.png", clean, "fig-parity")
    output = "Select jobs to execute...\n" + capsys.readouterr().err + "Finished job 3.\n"
    found = report_checks.legibility_warnings(output)
    assert len(found) == 1 and found[0].startswith("broken.png:")
    assert "texts 'region I' and 'region II' overlap" in found[0]
    assert report_checks.legibility_warnings("Finished job 3.\n") == []


def test_unchecked_words_and_repository_paths_are_found():
    page = ('<html><style>/* docs/MODEL.md TODO */</style><body><p>fine</p>'
            '<p>FIXME later</p><p>as in solver/kernel/tyre.py</p>'
            '<a href="data:text/csv;base64,TODO">x</a>'
            '<h2 id="app-repro">R</h2><p>results/tables/validation.csv</p></body></html>')
    # the style sheet and the embedded file are not printed text
    found = report_checks.unchecked_text(page)
    assert len(found) == 1 and "FIXME later" in found[0]
    found = report_checks.repository_names(page)
    assert len(found) == 1 and "solver/kernel/tyre.py" in found[0]
