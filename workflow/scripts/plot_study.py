"""Snakemake wrapper: one study figure (report.studyfigs)."""
from report import jobs, studyfigs

jobs.run(studyfigs.main, snakemake)  # noqa: F821
