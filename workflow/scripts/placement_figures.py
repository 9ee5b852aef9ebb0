"""Snakemake wrapper: the placement figures and placement.csv (lib.placement_figures)."""
from _helpers import run
from lib.placement_figures import main

run(main, snakemake)  # noqa: F821
