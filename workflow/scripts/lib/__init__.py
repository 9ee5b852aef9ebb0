"""The code of the workflow's jobs, one module per job (each run by its wrapper in
workflow/scripts/ through `_helpers.run`), and what they share.

maplib, studylib    one variant's lines and regions; the study tables' effects and loading
<job modules>       solve_variant, study_tables, the diagnostics' tables, the measurement,
                    sensitivity, placement and aero jobs: each a main(inputs, outputs, params)
*_report            the data of the report chapters on measurements, sensitivity and aero
report/             the report package: results/ to reports/report.html (report/__init__.py)

Modules import each other relatively (`from . import maplib`), never by a bare name; the
planners that run when Snakemake parses the workflow are in workflow/lib/.
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]   # the repository: matplotlibrc, reports/templates
