"""Snakemake wrapper: results/tables/calibration.csv (lib.calibration_table)."""
from _helpers import run
from lib.calibration_table import main

run(main, snakemake)  # noqa: F821
