"""Snakemake wrapper: results/tables/q_placement.csv (lib.q_placement_table)."""
from _helpers import run
from lib.q_placement_table import main

run(main, snakemake)  # noqa: F821
