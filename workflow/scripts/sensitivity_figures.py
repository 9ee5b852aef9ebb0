"""Snakemake wrapper: the figures of results/figures/sensitivity/ (lib.sensitivity_figures)."""
from _helpers import run
from lib.sensitivity_figures import main

run(main, snakemake)  # noqa: F821
