"""Snakemake wrapper: the maps and charts of a group of variants (lib.report.variantfigs)."""
from _helpers import run
from lib.report.variantfigs import main

run(main, snakemake)  # noqa: F821
