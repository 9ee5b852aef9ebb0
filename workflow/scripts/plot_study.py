"""Snakemake wrapper: the study figures of one group (report.studyfigs)."""
from report import jobs, studyfigs

jobs.run(studyfigs.main, snakemake)  # noqa: F821
