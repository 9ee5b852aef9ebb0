"""Snakemake wrapper: results/tables/limits.csv (lib.limits_table)."""
from _helpers import run
from lib.limits_table import main

run(main, snakemake)  # noqa: F821
