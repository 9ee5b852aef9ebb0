"""Snakemake wrapper: results/tables/validation.csv (report.validation)."""
from report import jobs, validation

jobs.run(validation.main, snakemake)  # noqa: F821
