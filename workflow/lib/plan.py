"""The study plan: config + vehicle files -> the variants to solve and the studies' rows."""

from __future__ import annotations

import os
from pathlib import Path


def jobs_import_solver_from(root: Path) -> None:
    """Put `root` first on the PYTHONPATH the jobs inherit, so they import its solver/.

    That is the copy the rules track as input; a cluster job re-parses the workflow, so it
    sets the same path again.
    """
    rest = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    os.environ["PYTHONPATH"] = os.pathsep.join([str(root), *rest])
