"""Snakemake wrapper: results/manifest.json (lib.write_manifest)."""
from _helpers import run
from lib.write_manifest import main

run(main, snakemake)  # noqa: F821
