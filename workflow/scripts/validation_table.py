"""Snakemake wrapper: results/tables/validation.csv (lib.report.validation)."""
from _helpers import run
from lib.report.validation import main

run(main, snakemake)  # noqa: F821
