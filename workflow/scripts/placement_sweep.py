"""Snakemake wrapper: one variant's battery-pack sweep (lib.placement_sweep)."""
from _helpers import run
from lib.placement_sweep import main

run(main, snakemake)  # noqa: F821
