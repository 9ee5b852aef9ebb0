"""Modes of the steady turn against speed at one roll angle (issue 26 part 3, docs/MODEL.md
§14.6): the solver's steady turns at that roll and each speed, linearised numerically
(solver/studies/stability/turn_linear.py), followed along speed and named as in straight
running (solver/studies/stability/modes.py), with one more name: `speed`. With `tyres="rigid"`
the turn is the no-slip one of the vehicle's knife edge (knife_edge: the Whipple bicycle of
straight running with rigid tyres), its modes the finite roots of the pencil, named weave,
capsize, castering and speed.

With the torques held (free rolling) the speed is a state. In the conservative limit (no slip,
no rolling resistance) the steady turns at a fixed steer torque form a one-parameter family and
this mode's eigenvalue is exactly zero, its eigenvector the family's tangent; with tyres that
slip the turn dissipates energy, the drive that makes up for it is held, and the eigenvalue is
a small real one. Either way the branch is named `speed`, found at the reference speed as the
real root whose eigenvector (each variable over its natural size) has the largest speed share,
and reported; it is no weave, wobble or capsize.
"""

from __future__ import annotations

import numpy as np

from ...base.errors import InputError
from ...states import phi10, solve
from .modes import (
    MODE_ORDER,
    MODES_COLUMNS,
    REFERENCE_SPEED_MPS,
    TYRES,
    follow,
    frequency_and_damping,
    name_branches,
)
from .turn_dynamics import STATE, TurnModel
from .turn_linear import HOLDS, eigenpairs, held_inputs, turn_state, variable_scales

TURN_STEP_MPS = 0.25        # the tracking grid: eigenvalues move little over 0.9 km/h
RADIUS_TOL = 1e-10          # relative speed error of the radius search
RADIUS_ITERATIONS = 40
TURN_MODE_ORDER = (*MODE_ORDER[:-1], "speed", "other")


def steady_turns(vehicle, roll_deg, speeds_mps, phi10_deg, tyres="magic_formula"):
    """The solver's steady turns (flat States) at one roll and each speed: the radius is found
    by the fixed point R <- R (V / V(R))^2 (V^2 is nearly proportional to R at a fixed roll).
    `tyres` is the solver's option ("rigid": no slip, for TurnModel.of(..., tyres="rigid"))."""
    V = np.asarray(speeds_mps, float)
    tan = np.tan(np.radians(roll_deg))
    radius = V**2 / (9.81 * tan)
    for _ in range(RADIUS_ITERATIONS):
        st = solve(vehicle, roll_deg=np.full(V.size, float(roll_deg)), radius_m=radius,
                   phi10_deg=phi10_deg, tyres=tyres)
        got = st.fields["speed_mps"]
        ok = np.isfinite(got) & (got > 0)
        error = np.where(ok, np.abs(got / V - 1.0), 0.0)
        if error.max() < RADIUS_TOL:
            break
        radius = np.where(ok, radius * (V / np.where(ok, got, 1.0)) ** 2, radius)
    return st


def _grid(speeds, top):
    """The asked speeds and steps of at most TURN_STEP_MPS up to `top`."""
    speeds = np.unique(np.append(speeds, top))
    pieces = [speeds[:1]]
    for low, high in zip(speeds[:-1], speeds[1:], strict=True):
        pieces.append(np.linspace(low, high, int(np.ceil((high - low) / TURN_STEP_MPS)) + 1)[1:])
    return np.concatenate(pieces)


def knife_edge(vehicle):
    """The vehicle as the Whipple bicycle of straight running with rigid tyres (§14.2): knife-edge
    wheels (rho = r) and none of the tyre moments, trails or rolling resistance it leaves out,
    so the no-slip turn tends to that model as the roll vanishes."""
    p = vehicle.params
    return vehicle.with_params(rho_f=p["r_f"], rho_r=p["r_r"], **dict.fromkeys(KNIFE_EDGE_ZERO,
                                                                              0.0))


KNIFE_EDGE_ZERO = ("t0_f", "t0_r", "M1_f", "M1_r", "f_w_f", "f_w_r", "mu_f")


def turn_branches(vehicle, roll_deg, speeds_mps, hold="torque", steer_damping_Nms=0.0,
                  tyres="elastic"):
    """(grid speeds, valid, invalid reasons, eigenvalues (n, k) by branch, names (k,)) at
    one roll > 0; eigenvalues of invalid states are NaN. `tyres="rigid"`: the no-slip turn of
    the vehicle's knife_edge() (the solver's rigid tyres, TurnModel.of(..., tyres="rigid"), the
    pencil's finite roots, k = 5 or 4), named as straight running with rigid tyres."""
    if hold not in HOLDS:
        raise InputError(f"hold {hold!r}: expected one of {', '.join(HOLDS)}")
    if tyres not in TYRES:
        raise InputError(f"tyres {tyres!r}: expected one of {', '.join(TYRES)}")
    if not roll_deg > 0:
        raise InputError(f"roll {roll_deg:g} deg: expected a roll > 0 (a right turn; 0 is "
                         "straight running)")
    rigid = tyres == "rigid"
    if rigid:
        vehicle = knife_edge(vehicle)
    solver_tyres = "rigid" if rigid else "magic_formula"
    f10 = phi10(vehicle, tyres=solver_tyres)
    asked = np.atleast_1d(np.asarray(speeds_mps, float))
    grid = _grid(asked, max(REFERENCE_SPEED_MPS, asked.max()))
    st = steady_turns(vehicle, roll_deg, grid, f10, tyres=solver_tyres)
    reason = np.array(st.fields["invalid_reason"], dtype=object)
    if roll_deg > f10 + 1e-9:
        reason[reason == ""] = f"beyond_phi10({f10:.4g}deg)"
    valid = reason == ""
    k = (9 if hold == "torque" else 8) - (4 if rigid else 0)
    values = np.full((grid.size, k), np.nan, complex)
    names = np.array(["other"] * k, dtype=object)
    if not valid.any():
        return grid, valid, reason, values, names
    model = TurnModel.of(vehicle, steer_damping_Nms, tyres=tyres)
    x = turn_state(st)[valid]
    state_names = tuple(n for n in STATE if hold == "torque" or n != "u")
    lam, vec = follow(zip(*eigenpairs(model, x, held_inputs(model, x), hold), strict=True))
    values[valid] = lam
    ref_vec = vec[-1]
    keep = np.arange(k)
    if hold == "torque":
        scale = variable_scales(x[-1:], model)[0][[STATE.index(n) for n in state_names]]
        scaled = np.abs(ref_vec) / scale[:, None]
        share = scaled[state_names.index("u")] / scaled.sum(axis=0)
        real = np.abs(lam[-1].imag) <= 1e-9 * np.maximum(1.0, np.abs(lam[-1]))
        speed = int(np.argmax(np.where(real, share, -1.0)))
        names[speed] = "speed"
        keep = keep[keep != speed]
    names[keep] = name_branches(lam[-1][keep], ref_vec[:, keep], (0, 1), rigid=rigid)
    return grid, valid, reason, values, names


def turn_rows(vehicle, roll_deg, speeds_kmh, hold="torque", steer_damping_Nms=0.0,
              tyres="elastic"):
    """[(speed km/h, name, eigenvalue or None, invalid reason)] at the asked speeds, ordered
    as in straight running; an invalid state gives one row named `invalid`, no number."""
    speeds_kmh = np.unique(np.asarray(speeds_kmh, float))
    grid, valid, reason, values, names = turn_branches(vehicle, roll_deg, speeds_kmh / 3.6,
                                                       hold, steer_damping_Nms, tyres)
    rows = []
    for kmh in speeds_kmh:
        i = int(np.argmin(np.abs(grid - kmh / 3.6)))
        if not valid[i]:
            rows.append((kmh, "invalid", None, reason[i]))
            continue
        ordered = sorted(zip(names, values[i], strict=True),
                         key=lambda nv: (TURN_MODE_ORDER.index(nv[0]), -abs(nv[1].imag),
                                         nv[1].real, -nv[1].imag))
        rows.extend((kmh, name, value, "") for name, value in ordered)
    return rows


def turn_modes_csv(vehicle, speeds_kmh, roll_deg, hold="torque", steer_damping_Nms=0.0,
                   tyres="elastic"):
    """(CSV text of MODES_COLUMNS rows at one roll, warning or None): an invalid state is one
    row named `invalid` with empty numbers, and the warning says how many and why."""
    rows = turn_rows(vehicle, roll_deg, speeds_kmh, hold, steer_damping_Nms, tyres)
    lines = [",".join(MODES_COLUMNS)]
    bad = {}
    for kmh, name, value, why in rows:
        if value is None:
            bad.setdefault(why, []).append(kmh)
            lines.append(f"{kmh:.6g},{roll_deg:.6g},invalid,,,,")
            continue
        freq, zeta = frequency_and_damping(value)
        lines.append(f"{kmh:.6g},{roll_deg:.6g},{name},{value.real:.9g},{value.imag:.9g},"
                     f"{freq:.9g},{zeta:.9g}")
    warning = None
    if bad:
        parts = "; ".join(f"{why} at {len(v)} speed(s) from {min(v):g} to {max(v):g} km/h"
                          for why, v in bad.items())
        warning = (f"modes: roll {roll_deg:g} deg: no valid steady turn ({parts}); those rows "
                   "are marked invalid")
    return "\n".join(lines) + "\n", warning
