"""Snakemake wrapper: results/metrics/<variant>.json (report.metrics_table)."""
from report import jobs, metrics_table

jobs.run(metrics_table.main_variant, snakemake)  # noqa: F821
