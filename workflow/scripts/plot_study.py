"""Snakemake wrapper: the study figures of one group (lib.report.studyfigs)."""
from _helpers import run
from lib.report.studyfigs import main

run(main, snakemake)  # noqa: F821
