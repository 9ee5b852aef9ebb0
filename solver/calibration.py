"""Calibration of the one tyre parameter the thesis does not state: the nominal load N0.

N0 sets the cornering stiffness per unit load (2.38) and so the slip-limited maximum roll. It is
fixed on one published case; every other published figure is then a prediction.

The rule (`default_nominal_load`): N0, front = rear, such that Grand King's phi10 under the
default model options (`solver.solve.Options`: exact geometry, printed equations) equals
24.4 deg, the value chapter 4 prints twice (sections 4-2 and 4-3, Table 4-13's reference row);
chapter 5 prints 23.5 deg once (section 5-1, on Figure 5-3), see CALIBRATION_TARGETS. The
stored default `TYRE_DEFAULTS["N0_f"]` is this value rounded to N0_ROUNDING_N; the test suite
recomputes the rule and checks it. `python -m solver.calibration` prints the rule's result.
"""

from __future__ import annotations

from scipy.optimize import brentq

from .states import phi10

CALIBRATION_VEHICLE = "grand_king"
# Every value the thesis prints for the calibration case; the first is the one calibrated on.
CALIBRATION_TARGETS = (
    {"case": "calibrated", "source": "thesis 4-2 and Table 4-13 (printed twice)",
     "phi10_deg": 24.4},
    {"case": "alternative", "source": "thesis 5-1, text on Figure 5-3 (printed once)",
     "phi10_deg": 23.5},
)
CALIBRATION_PHI10_DEG = CALIBRATION_TARGETS[0]["phi10_deg"]
N0_ROUNDING_N = 0.1     # the stored default is the rule's value rounded to this step
BRENT_XTOL_N = 0.01     # absolute tolerance of the root in N0


def calibrate_nominal_load(vehicle, target_phi10_deg, low=20.0, high=5000.0, **options):
    """N0 (N, front = rear) that makes the vehicle's phi10 equal the target (Brent's method)."""
    def mismatch(n0):
        return phi10(vehicle.with_params(N0_f=n0, N0_r=n0), resolution_deg=1e-5,
                     **options) - target_phi10_deg
    return float(brentq(mismatch, low, high, xtol=BRENT_XTOL_N))


def default_nominal_load(target_phi10_deg=CALIBRATION_PHI10_DEG, **options):
    """The rule behind the default N0: Grand King's phi10 = target under the given options
    (the solver's defaults when none are given)."""
    from .vehicle import load_vehicle
    return calibrate_nominal_load(load_vehicle(CALIBRATION_VEHICLE), target_phi10_deg,
                                  **options)


def rounded(n0):
    """N0 as stored: rounded to N0_ROUNDING_N."""
    return round(round(n0 / N0_ROUNDING_N) * N0_ROUNDING_N, 6)


def main():
    n0 = default_nominal_load()
    print(f"N0 = {n0:.3f} N (Grand King phi10 = {CALIBRATION_PHI10_DEG} deg, default options); "
          f"stored default: {rounded(n0):g} N")


if __name__ == "__main__":
    main()
