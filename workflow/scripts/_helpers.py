"""What every Snakemake wrapper of this folder shares: `run(main, snakemake)`.

Each wrapper is four lines (a docstring, `from _helpers import run`, `from lib.<module> import
main`, `run(main, snakemake)`); the code is the package lib/ beside it. Snakemake runs a
`script:` with its folder importable, so `_helpers` and `lib` are found by name; `solver` and
`workflow.lib` come from the workflow's root, which every job gets first on its PYTHONPATH
(workflow/lib/plan.py, jobs_import_solver_from).
"""

from __future__ import annotations

from pathlib import Path


def run(main, sm) -> None:
    """Call main(inputs, outputs, params) of a job's module and write the line it returns (the
    job's one-line summary) to the job's log."""
    from solver.base.heap import keep_freed_heap

    keep_freed_heap()
    summary = main(sm.input, sm.output, sm.params)
    if sm.log:
        Path(sm.log[0]).parent.mkdir(parents=True, exist_ok=True)
        Path(sm.log[0]).write_text(f"{summary or 'done'}\n", encoding="utf-8")
