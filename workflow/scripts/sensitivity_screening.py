"""Snakemake wrapper: the Morris or the tornado table (lib.sensitivity_screening)."""
from _helpers import run
from lib.sensitivity_screening import main

run(main, snakemake)  # noqa: F821
