"""Snakemake wrapper: one test's overlay table and its stats (lib.measurement_overlay)."""
from _helpers import run
from lib.measurement_overlay import main

run(main, snakemake)  # noqa: F821
