"""Snakemake wrapper: results/tables/metrics.csv (lib.report.metrics_table)."""
from _helpers import run
from lib.report.metrics_table import main

run(main, snakemake)  # noqa: F821
