"""Snakemake wrapper: the Sobol' indices, convergence and summary (lib.sensitivity_estimate)."""
from _helpers import run
from lib.sensitivity_estimate import main

run(main, snakemake)  # noqa: F821
