"""Snakemake wrapper: one chunk of the Sobol' design's outputs (lib.sensitivity_chunk)."""
from _helpers import run
from lib.sensitivity_chunk import main

run(main, snakemake)  # noqa: F821
