"""Snakemake wrapper: reports/report.html (report.render)."""
from report import jobs, render

jobs.run(render.main, snakemake)  # noqa: F821
