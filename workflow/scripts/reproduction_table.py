"""Snakemake wrapper: results/tables/reproduction.csv and .meta.json (lib.reproduction_table)."""
from _helpers import run
from lib.reproduction_table import main

run(main, snakemake)  # noqa: F821
