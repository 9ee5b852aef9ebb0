"""Snakemake wrapper: contour maps and characteristic chart of one variant (report.variantfigs)."""
from report import jobs, variantfigs

jobs.run(variantfigs.main, snakemake)  # noqa: F821
