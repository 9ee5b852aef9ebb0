"""The Saltelli design of the Sobol' study, made once: rows [A; B; AB] in physical units.

Every chunk job reads its rows from this file instead of drawing the design itself: the design
needs scipy.stats.qmc, and importing scipy.stats costs about 0.8 s of CPU a process. The rows
are saved as .npy, the float64 bits exactly (no decimal round trip).
"""

import io

import numpy as np

from solver.io import write_bytes
from solver.studies import sensitivity as sa


def design_rows(design):
    """The stacked design rows of the study (deterministic in bounds, size and seed)."""
    return sa.design_rows(*sa.sobol_design(design["bounds"], design["sample_size"],
                                           design["seed"]))


def main(inputs, outputs, params):
    buf = io.BytesIO()
    np.save(buf, design_rows(params["design"]), allow_pickle=False)
    write_bytes(outputs["rows"], buf.getvalue())
