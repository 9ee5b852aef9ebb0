"""Snakemake wrapper: one variant's map, lines and region table (lib.solve_variant)."""
from _helpers import run
from lib.solve_variant import main

run(main, snakemake)  # noqa: F821
