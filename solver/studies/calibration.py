"""Calibration of the one tyre parameter the thesis does not state: the nominal load N0.

N0 sets the cornering stiffness per unit load (2.38) and so the slip-limited maximum roll. It is
fixed on one published case; every other published figure is then a prediction.

The rule (`default_nominal_load`): N0, front = rear, such that Grand King's phi10 under the
default model options (`solver.kernel.newton.Options`: exact geometry, printed equations) equals
24.4 deg, the value chapter 4 prints throughout (Table 4-6, the 4-3 text and the reference rows
of Tables 4-7 to 4-15); chapter 5 prints 23.5 deg once (section 5-1, on Figure 5-3), see
CALIBRATION_TARGETS. The stored default `TYRE_DEFAULTS["N0_f"]` is this value rounded to
N0_ROUNDING_N; the test suite recomputes the rule and checks it.
`python -m solver.studies.calibration` prints the rule's result.
"""

from __future__ import annotations

from ..states import phi10

CALIBRATION_VEHICLE = "grand_king"
# Every value the thesis prints for the calibration case; the first is the one calibrated on.
CALIBRATION_TARGETS = (
    {"case": "calibrated", "source": "Table 4-6, 4-3 text and Tables 4-7 to 4-15",
     "phi10_deg": 24.4},
    {"case": "alternative", "source": "5-1 text on Figure 5-3", "phi10_deg": 23.5},
)
CALIBRATION_PHI10_DEG = CALIBRATION_TARGETS[0]["phi10_deg"]
N0_ROUNDING_N = 0.1     # the stored default is the rule's value rounded to this step
BRENT_XTOL_N = 0.01     # absolute tolerance of the root in N0


def calibrate_nominal_load(vehicle, target_phi10_deg, low=20.0, high=5000.0, **options):
    """N0 (N, front = rear) that makes the vehicle's phi10 equal the target (Brent's method)."""
    from scipy.optimize import brentq  # here: the workflow's plan reads this module's tables

    def mismatch(n0):
        return phi10(vehicle.with_params(N0_f=n0, N0_r=n0), resolution_deg=1e-5,
                     **options) - target_phi10_deg
    return float(brentq(mismatch, low, high, xtol=BRENT_XTOL_N))


def default_nominal_load(target_phi10_deg=CALIBRATION_PHI10_DEG, **options):
    """The rule behind the default N0: Grand King's phi10 = target under the given options
    (the solver's defaults when none are given)."""
    from ..vehicle import load_vehicle
    return calibrate_nominal_load(load_vehicle(CALIBRATION_VEHICLE), target_phi10_deg,
                                  **options)


def rounded(n0):
    """N0 as stored: rounded to N0_ROUNDING_N."""
    return round(round(n0 / N0_ROUNDING_N) * N0_ROUNDING_N, 6)


# phi10 the thesis prints for the machines and variants it publishes one for: (value deg, where)
# per printing; a second printing that differs is the "printed twice" of issue 15.
THESIS_PHI10 = (
    ("motorcycle1", "motorcycle1", {"kind": "base"}, ((26.0, "5-1 text"),)),
    ("grand_king", "grand_king", {"kind": "base"},
     ((24.4, "Table 4-6, 4-3 text and Tables 4-7 to 4-15"), (23.5, "5-1 text on Figure 5-3"))),
    ("gtr", "gtr", {"kind": "base"}, ((19.4, "Tables 5-4 and 5-5"), (19.5, "5-1 text"))),
    ("venox", "venox", {"kind": "base"}, ()),
    ("choinori", "choinori", {"kind": "base"}, ()),
    ("grand_king-p-x0.8", "grand_king", {"kind": "perturb", "parameter": "p", "factor": 0.8},
     ((29.2, "Table 4-7"), (29.0, "4-3 text"))),
    ("grand_king-p-x1.2", "grand_king", {"kind": "perturb", "parameter": "p", "factor": 1.2},
     ((21.0, "Table 4-7 and 4-3 text"),)),
    ("grand_king-C_lambda_r-x1.2", "grand_king",
     {"kind": "perturb", "parameter": "C_lambda_r", "factor": 1.2}, ((27.2, "Table 4-15"),)),
    ("grand_king-C_lambda_r-x0.8", "grand_king",
     {"kind": "perturb", "parameter": "C_lambda_r", "factor": 0.8}, ((21.2, "Table 4-15"),)),
)
# the vehicles calibration.csv reads (the calibration case and every machine of THESIS_PHI10,
# printed value or not): adding any other vehicle to a run leaves it as it is
CALIBRATION_VEHICLE_IDS = tuple(sorted({CALIBRATION_VEHICLE, *(v[1] for v in THESIS_PHI10)}))
CALIBRATION_COLUMNS = ("target_case", "target_source", "target_phi10_deg", "N0_N", "variant",
                       "phi10_deg", "phi10_shift_deg", "thesis_phi10_deg", "thesis_source",
                       "thesis_phi10_alt_deg", "thesis_alt_source")


def calibration_rows(vehicles, **options):
    """Rows of results/tables/calibration.csv: N0 under each printed calibration target and the
    phi10 of every published variant whose vehicle is in `vehicles` (id -> Vehicle) under it.
    phi10_shift_deg is the change from the calibrated case (the first target)."""
    from ..vehicle.variants import build_variant
    if CALIBRATION_VEHICLE not in vehicles:
        return []
    rows, calibrated = [], {}
    for target in CALIBRATION_TARGETS:
        n0 = calibrate_nominal_load(vehicles[CALIBRATION_VEHICLE], target["phi10_deg"],
                                    **options)
        for variant, vid, spec, printings in THESIS_PHI10:
            if vid not in vehicles:
                continue
            built = build_variant(vehicles[vid].with_params(N0_f=n0, N0_r=n0), spec)
            value = phi10(built, **options)
            calibrated.setdefault(variant, value)
            first = printings[0] if printings else (None, None)
            alt = printings[1] if len(printings) > 1 else (None, None)
            rows.append({"target_case": target["case"], "target_source": target["source"],
                         "target_phi10_deg": target["phi10_deg"], "N0_N": n0,
                         "variant": variant, "phi10_deg": value,
                         "phi10_shift_deg": value - calibrated[variant],
                         "thesis_phi10_deg": first[0], "thesis_source": first[1],
                         "thesis_phi10_alt_deg": alt[0], "thesis_alt_source": alt[1]})
    return rows


def main():
    n0 = default_nominal_load()
    print(f"N0 = {n0:.3f} N (Grand King phi10 = {CALIBRATION_PHI10_DEG} deg, default options); "
          f"stored default: {rounded(n0):g} N")


if __name__ == "__main__":
    main()
