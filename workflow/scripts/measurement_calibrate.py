"""Snakemake wrapper: one vehicle's calibrated file and fit (lib.measurement_calibrate)."""
from _helpers import run
from lib.measurement_calibrate import main

run(main, snakemake)  # noqa: F821
