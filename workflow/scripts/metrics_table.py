"""Snakemake wrapper: results/tables/metrics.csv (report.metrics_table)."""
from report import jobs, metrics_table

jobs.run(metrics_table.main, snakemake)  # noqa: F821
