"""Snakemake wrapper: the contour maps and characteristic charts of a group of variants
(report.variantfigs)."""
from report import jobs, variantfigs

jobs.run(variantfigs.main, snakemake)  # noqa: F821
