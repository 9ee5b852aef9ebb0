"""Linearised stability (issue 26, docs/MODEL.md §14). Straight running: the Whipple model of
rigid knife-edge wheels (linear_whipple), the same machine on tyres whose side forces lag over
a relaxation length (linear_tyres), and the modes against speed (modes). The steady turn: the
nonlinear equations of motion (turn_dynamics), their numerical linearisation about the
solver's steady turn (turn_linear) and the modes against speed at one roll (turn_modes)."""

from __future__ import annotations

import numpy as np

from .linear_tyres import STATES, Tyres, tyre_state_matrix
from .linear_whipple import TwoBodies, rigid_state_matrix, two_bodies, whipple_matrices
from .modes import (
    MODES_COLUMNS,
    TYRES,
    critical_speeds,
    frequency_and_damping,
    mode_branches,
    modes_at,
    state_matrices,
    steer_damping,
    vehicle_tyres,
)
from .turn_dynamics import TurnModel
from .turn_linear import HOLDS, held_inputs, straight_state, turn_state
from .turn_linear import eigenvalues as turn_eigenvalues
from .turn_linear import state_matrices as turn_state_matrices
from .turn_modes import knife_edge, steady_turns, turn_branches, turn_modes_csv, turn_rows

__all__ = ["HOLDS", "MODES_COLUMNS", "STATES", "TYRES", "TurnModel", "TwoBodies", "Tyres",
           "critical_speeds", "frequency_and_damping", "held_inputs", "knife_edge",
           "mode_branches",
           "modes_at", "modes_csv", "rigid_state_matrix", "state_matrices", "steady_turns",
           "steer_damping", "straight_state", "turn_branches", "turn_modes_csv", "turn_rows",
           "turn_eigenvalues", "turn_state", "turn_state_matrices", "tyre_state_matrix",
           "two_bodies", "vehicle_tyres", "whipple_matrices"]


def modes_csv(vehicle, speeds_kmh, tyres="elastic", steer_damping_Nms=None) -> str:
    """CSV text, one row per eigenvalue and speed (MODES_COLUMNS), straight running."""
    speeds_kmh = np.unique(np.asarray(speeds_kmh, dtype=float))
    table = modes_at(vehicle, speeds_kmh / 3.6, tyres, steer_damping_Nms)
    lines = [",".join(MODES_COLUMNS)]
    for kmh in speeds_kmh:
        rows = table[float(kmh / 3.6)]
        for name, value in rows:
            freq, zeta = frequency_and_damping(value)
            lines.append(f"{kmh:.6g},0,{name},{value.real:.9g},{value.imag:.9g},"
                         f"{freq:.9g},{zeta:.9g}")
    return "\n".join(lines) + "\n"
