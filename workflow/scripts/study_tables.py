"""Snakemake wrapper: one study's table and its caption (lib.study_tables)."""
from _helpers import run
from lib.study_tables import main

run(main, snakemake)  # noqa: F821
