"""Snakemake wrapper: reports/report.html (lib.report.render)."""
from _helpers import run
from lib.report.render import main

run(main, snakemake)  # noqa: F821
