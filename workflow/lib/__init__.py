"""The workflow's importable logic: the study planner (plan.py), tested without Snakemake."""
