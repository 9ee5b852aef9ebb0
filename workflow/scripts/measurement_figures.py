"""Snakemake wrapper: one measurement test's figure (lib.measurement_figures)."""
from _helpers import run
from lib.measurement_figures import main

run(main, snakemake)  # noqa: F821
