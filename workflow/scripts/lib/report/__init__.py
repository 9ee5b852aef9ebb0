"""The report: one path from results/ to reports/report.html.

The plan (which variant plays which part, made once from the validated config and the
manifest when Snakemake parses the workflow) is workflow/lib/report_plan.py.

data      reading results/ (maps, lines, tables) into structured values
inputs    what the report says about its inputs (vehicle tables, config assumptions, digests)
style     the one figure style and deterministic PNG writer; drawing in rv_plane (maps,
          chart, study small multiples), metric_charts and validation_charts
studyfigs the study figures built from the plan; variantfigs those of one variant
validation results/tables/validation.csv with structured columns
context   the data of every chapter (numbers stay numbers); findings the summary's sentences
render    jinja2 with the formatting filters, numbering, the self-contained HTML
"""
