"""Calibration of the one tyre parameter the thesis does not state: the nominal load N0.

N0 sets the cornering stiffness per unit load (2.38) and so the slip-limited maximum roll. It is
fixed on one published case (Grand King phi10 = 24.4 deg, thesis section 4-2); every other
published figure is then a prediction.
"""

from __future__ import annotations

from scipy.optimize import brentq

from .states import phi10


def calibrate_nominal_load(vehicle, target_phi10_deg, low=20.0, high=5000.0, **options):
    """N0 (N, front = rear) that makes the vehicle's phi10 equal the target (Brent's method)."""
    def mismatch(n0):
        return phi10(vehicle.with_params(N0_f=n0, N0_r=n0), resolution_deg=1e-5,
                     **options) - target_phi10_deg
    return float(brentq(mismatch, low, high, xtol=0.01))
