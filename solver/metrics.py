"""Handling metrics a designer reads first (issue 8, chapter-5 dashboard), from the solver alone.

`vehicle_metrics(vehicle, **options)` returns structured values (one dict per metric:
quantity, corner, value, unit, valid) for any vehicle and any options `solve()` accepts
(geometry, equations, bank_deg, tyres, tol, rear_d0_typo), so a sensitivity study can call it
per sample. A metric whose state is invalid (beyond the tyres' envelope, not converged) or whose
line does not exist has value None and valid False: it is never reported as a number.

Definitions (also printed in the report's model chapter, from DEFINITIONS):
- phi10: the largest valid roll at R_c = 10 m (thesis Fig 4-8).
- torque / ratio at a reference corner: steering torque tau and steering ratio xi of the
  steady state at that corner; a corner is (radius, roll) or (radius, speed).
- tau0_speed / delta0_speed: the lowest speed at which the tau = 0 (resp. delta = 0) line
  crosses R_c = line_radius_m, found along that radius by bracketing on roll (0.5 deg scan) and
  Brent's method on the sign change.
- torque_gradient: d tau / d a_y at R_c = gradient_radius_m, a_y = V^2 / R_c in g, by central
  difference over roll gradient_roll_deg +- gradient_step_deg (N m per g).
- roll_gradient: d phi / d a_y there, the same way (deg per g).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .equilibrium import G
from .states import phi10, solve

REFERENCE_CORNERS = (
    {"key": "R30_phi15", "radius_m": 30.0, "roll_deg": 15.0},
    {"key": "R100_V80", "radius_m": 100.0, "speed_kmh": 80.0},
)
DEFINITIONS = {
    "phi10": ("φ10", "deg", "largest valid roll angle at R_c = 10 m"),
    "torque": ("τ", "N m", "steering torque of the steady state at the reference corner"),
    "ratio": ("ξ", "–", "steering ratio R_O / R_C of the steady state at the reference corner"),
    "tau0_speed": ("V(τ0)", "km/h", "lowest speed at which the τ = 0 line crosses R_c"),
    "delta0_speed": ("V(δ0)", "km/h", "lowest speed at which the δ = 0 (ξ∞) line crosses R_c"),
    "torque_gradient": ("dτ/da_y", "N m/g", "steering-torque gradient with lateral "
                        "acceleration a_y = V²/R_c at fixed R_c (central difference in roll)"),
    "roll_gradient": ("dφ/da_y", "deg/g", "roll-angle gradient with lateral acceleration at "
                      "fixed R_c (central difference in roll)"),
}
SOLVE_OPTIONS = ("bank_deg", "geometry", "equations", "tyres", "tol", "rear_d0_typo")


def _metric(quantity, value, corner="", radius_m=None, valid=True):
    ok = bool(valid) and value is not None and bool(np.isfinite(value))
    return {"quantity": quantity, "corner": corner, "radius_m": radius_m,
            "value": float(value) if ok else None, "unit": DEFINITIONS[quantity][1],
            "valid": ok}


def _state(vehicle, options, **inputs):
    st = solve(vehicle, **inputs, phi10_deg=np.inf, **options)
    return {k: st.fields[k] for k in ("speed_kmh", "speed_mps", "steering_torque",
                                      "steering_ratio", "steer_deg", "valid")}


def line_speed(vehicle, field, radius_m, max_roll_deg, step_deg=0.5, **options):
    """Lowest speed (km/h) where `field` (steering_torque or steer_deg) changes sign between
    two valid states along R_c = radius_m, roll 0..max_roll_deg; None if it does not."""
    rolls = np.arange(0.0, max_roll_deg + 1e-9, step_deg)
    if rolls.size < 2:
        return None
    st = _state(vehicle, options, roll_deg=rolls, radius_m=radius_m)
    z, ok = st[field], st["valid"]
    for i in range(rolls.size - 1):
        if ok[i] and ok[i + 1] and np.sign(z[i]) != np.sign(z[i + 1]):
            if z[i] == 0:
                return float(st["speed_kmh"][i])

            def f(roll):
                return float(_state(vehicle, options, roll_deg=roll,
                                    radius_m=radius_m)[field][0])

            root = brentq(f, rolls[i], rolls[i + 1], xtol=1e-6)
            end = _state(vehicle, options, roll_deg=root, radius_m=radius_m)
            return float(end["speed_kmh"][0]) if end["valid"][0] else None
    return None


def vehicle_metrics(vehicle, *, corners=REFERENCE_CORNERS, line_radius_m=50.0,
                    gradient_radius_m=30.0, gradient_roll_deg=15.0, gradient_step_deg=1.0,
                    **options) -> list[dict]:
    """The dashboard metrics of one vehicle under `options` (those `solve()` accepts)."""
    unknown = set(options) - set(SOLVE_OPTIONS)
    if unknown:
        raise TypeError(f"vehicle_metrics: unknown option(s) {', '.join(sorted(unknown))}")
    out = []
    p10 = phi10(vehicle, **options)
    out.append(_metric("phi10", p10, radius_m=10.0))
    for c in corners:
        inputs = {k: c[k] for k in ("radius_m", "roll_deg", "speed_kmh") if k in c}
        st = _state(vehicle, options, **inputs)
        ok = bool(st["valid"][0])
        out.append(_metric("torque", st["steering_torque"][0], c["key"], c["radius_m"], ok))
        out.append(_metric("ratio", st["steering_ratio"][0], c["key"], c["radius_m"], ok))
    top = p10 if np.isfinite(p10) else 0.0
    for quantity, field in (("tau0_speed", "steering_torque"), ("delta0_speed", "steer_deg")):
        v = line_speed(vehicle, field, line_radius_m, top, **options)
        out.append(_metric(quantity, v, radius_m=line_radius_m, valid=v is not None))
    rolls = gradient_roll_deg + np.array([-gradient_step_deg, gradient_step_deg])
    st = _state(vehicle, options, roll_deg=rolls, radius_m=gradient_radius_m)
    ok = bool(st["valid"].all())
    a_y = st["speed_mps"] ** 2 / gradient_radius_m / G
    da = float(a_y[1] - a_y[0])
    ok = ok and da > 0
    dtau = float(st["steering_torque"][1] - st["steering_torque"][0]) / da if ok else None
    dphi = 2 * gradient_step_deg / da if ok else None
    out.append(_metric("torque_gradient", dtau, radius_m=gradient_radius_m, valid=ok))
    out.append(_metric("roll_gradient", dphi, radius_m=gradient_radius_m, valid=ok))
    return out
