"""Tyre model: Magic Formula lateral force with camber (2.30)-(2.38) and the tyre moments.

Loads are positive here (F_z = -N); slip ``alpha`` = -lambda, positive toward the turn centre.
"""

from __future__ import annotations

import numpy as np

TYRE_KEYS = ("d1", "d2", "d4", "d5", "d6", "d7", "C", "N0", "C_phi", "t0", "M1", "lambda_max")


def tyre_constants(v, wheel):
    """The Magic-Formula and moment coefficients of one wheel ('f' or 'r')."""
    tyre = {k: v[f"{k}_{wheel}"] for k in TYRE_KEYS}
    tyre["scale"] = v[f"C_lambda_scale_{wheel}"]
    tyre["f_w"] = v[f"f_w_{wheel}"]
    tyre["radius"] = v[f"r_{wheel}"]
    return tyre


def cornering_stiffness(Fz, tyre):
    """C_lambda0 = d1 N0 + d2 (N - N0) (2.38), times the study's stiffness factor."""
    return tyre["scale"] * (tyre["d1"] * tyre["N0"] + tyre["d2"] * (Fz - tyre["N0"]))


def peak_force(Fz, gamma, tyre):
    """D0 = d4 F_z / (1 + d7 gamma^2) (2.32)."""
    return tyre["d4"] * Fz / (1 + tyre["d7"] * gamma**2)


def magic_formula(alpha, gamma, Fz, Fx, tyre, D0_in_slip=None):
    """Lateral force F_y and the Magic-Formula argument B (alpha_eq + S_H), (2.30)-(2.37).

    Returns (F_y, x, D) where x is the argument of arctan; C arctan|x| > pi/2 means the
    slip is past the force peak (the tyre saturates). ``D0_in_slip`` replaces this tyre's D0
    in (2.31): only to reproduce the appendix program's rear inversion, which uses the front
    tyre's D0 (`Dyr/D0f`, a typo kept out of every default).
    """
    C = tyre["C"]
    C_l0 = cornering_stiffness(Fz, tyre)
    gamma2 = gamma**2
    camber_factor = 1 + tyre["d5"] * gamma2
    C_l = C_l0 / camber_factor                                            # (2.37)
    C_phi = tyre["C_phi"] * C_l0 / tyre["scale"] / camber_factor
    D0 = tyre["d4"] * Fz / (1 + tyre["d7"] * gamma2)                      # peak_force (2.32)
    with np.errstate(invalid="ignore"):
        D = np.sqrt(D0**2 - Fx**2)                                        # (2.33)
    S_V = tyre["d6"] * Fz * gamma * D / D0                                # (2.36)
    camber_shift = C_phi * gamma / C_l
    S_H = camber_shift - S_V / C_l                                        # (2.35)
    B = C_l / (C * D)                                                     # (2.34)
    D0_slip = D0 if D0_in_slip is None else D0_in_slip
    alpha_eq = (D0_slip / D) * (alpha + camber_shift) - camber_shift      # (2.31)
    x = B * (alpha_eq + S_H)
    return D * np.sin(C * np.arctan(x)) + S_V, x, D                       # (2.30)


def pneumatic_trail(slip, tyre):
    """t_p = t0 (1 - |lambda| / lambda_max) (2.28)."""
    return tyre["t0"] * (1 - np.abs(slip) / tyre["lambda_max"])


def tyre_parameters(vehicle, wheel):
    """The Magic-Formula and moment coefficients of one wheel ('f' or 'r'), as floats."""
    return {k: float(v) for k, v in tyre_constants(vehicle.params, wheel).items()}
