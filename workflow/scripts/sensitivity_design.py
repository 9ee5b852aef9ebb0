"""Snakemake wrapper: results/sensitivity/design.npy (lib.sensitivity_design)."""
from _helpers import run
from lib.sensitivity_design import main

run(main, snakemake)  # noqa: F821
