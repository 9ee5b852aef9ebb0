"""Run one report job from its Snakemake wrapper: `run(main, snakemake)` calls
main(inputs, outputs, params) with the working directory's solver importable (the copy the
rules track as input) and writes the job's one-line summary to its log."""

from __future__ import annotations

import os
import sys
from pathlib import Path


def run(main, sm) -> None:
    cwd = os.getcwd()
    if cwd not in sys.path:
        sys.path.insert(0, cwd)
    from solver.base.heap import keep_freed_heap
    keep_freed_heap()
    summary = main(sm.input, sm.output, sm.params)
    if sm.log:
        Path(sm.log[0]).parent.mkdir(parents=True, exist_ok=True)
        Path(sm.log[0]).write_text(f"{summary or 'done'}\n", encoding="utf-8")
