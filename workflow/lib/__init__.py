"""The planners, run when Snakemake parses the workflow (imported as `workflow.lib.<module>`),
tested without Snakemake: the study plan (plan.py, with config, design_plan, quasi_steady_plan
and validation_plan), the report plan (report_plan.py), the measurement plan
(measurement_plan.py); main_process.py is the main process's exit. The jobs' code is
workflow/scripts/lib/."""
