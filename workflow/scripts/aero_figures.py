"""Snakemake wrapper: one issue 14 study's figure (lib.aero_figures)."""
from _helpers import run
from lib.aero_figures import main

run(main, snakemake)  # noqa: F821
