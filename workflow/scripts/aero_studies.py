"""Snakemake wrapper: one issue 14 study's table and summary (lib.aero_studies)."""
from _helpers import run
from lib.aero_studies import main

run(main, snakemake)  # noqa: F821
