"""The rules a vehicle's keys must obey together, in one place and vectorised.

Each rule reads a parameter mapping whose values are floats or numpy arrays (a batch of
vehicles, solver.kernel.batch) and returns where it is broken, elementwise; its `explain` gives the
one-line message for a single vehicle, naming the keys the user wrote. The loader
(solver.vehicle) raises the first broken error rule and keeps the broken warning rules as
`Vehicle.warnings`; `solver.kernel.batch.sample_problems` marks the batch samples that break an
error rule or a bound of the schema. The positions are the thesis's: upright, x forward from the
rear contact point, heights above the ground (Lin 2009, chapter 3; solver/vehicle/upright.py).

Errors (no real vehicle can be so):
- `crown_radius_negative`: rho > r (the crown radius t = r - rho below zero);
- `crown_radius_not_below_wheel_radius`: rho <= 0, i.e. a crown radius t >= r;
- `rear_com_behind_rear_contact`: b_r < 0; `rear_com_ahead_of_front_contact`: b_r > p;
- `front_com_below_ground`: the front centre of mass (from h_q, l_z, e_f and the caster) at or
  below the ground;
- `com_outside_wheelbase`: the whole vehicle's centre of mass not strictly between the contact
  points, so that a wheel carries no load standing;
- `front_inertia_not_positive_definite`, `front_inertia_triangle_inequality` (the front tensor
  of I_xf, I_yf, I_zf, I_xzf; `accept_triangle_violation` lets a violation up to
  TRIANGLE_TOLERANCE of the largest moment pass, for published data), the same for `rear`
  (I_xr, I_yr, I_zr, I_xzr; never exempt) and `rider_inertia_triangle_inequality`;
- `rider_mass_not_below_rear`: m_b >= m_r (the rider is part of the rear assembly);
- `rider_com_behind_rear_axle`: b_b < 0; `rider_com_ahead_of_front_contact`: b_b > p;
- `frame_com_below_ground`: the rear assembly without the rider, (m_r h_r - m_b h_b) /
  (m_r - m_b), at or below the ground.
Warnings (possible, but most likely a slip):
- `crown_radius_unusual`: the crown radius r - rho of a wheel given by rho outside the usual
  range of t_f / t_r (a spec sheet's crown radius written as rho);
- `q_below_front_axle`: h_q < r_f (Q, the steering head, below the front axle).
Single keys outside their plausible or usual range are the loader's (solver.vehicle), outside
their schema bounds `bound_problems`'s.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .bodies import classify_moments
from .keys import schema_bounds, usual_range
from .upright import front_com_upright

ERROR, WARNING = "error", "warning"
# accept_triangle_violation covers the front tensor only, and a violation (largest principal
# moment minus the sum of the other two) of at most this fraction of the largest moment: the
# published front tensors violate it by 3.9 % (Grand King), 2.4 % (Venox) and 7.9 % (Choinori).
TRIANGLE_TOLERANCE = 0.10
TENSORS = {"front": ("I_xf", "I_yf", "I_zf", "I_xzf"), "rear": ("I_xr", "I_yr", "I_zr", "I_xzr"),
           "rider": ("I_xb", "I_yb", "I_zb")}
OUT_OF_SCHEMA_RANGE = "out_of_schema_range"


@dataclass(frozen=True)
class Context:
    """What the loader knows about how the keys were given: `written` = the file's mapping as
    written (rho or t per wheel), `estimated` = the keys filled by solver.vehicle.estimates."""

    written: dict = field(default_factory=dict)
    estimated: frozenset = frozenset()

    def as_written(self, keys):
        """The keys as the file names them: a wheel's rho is its t where the file gave t."""
        return tuple(f"t_{k[-1]}" if k.startswith("rho_") and f"t_{k[-1]}" in self.written
                     else k for k in keys)

    def name(self, key):
        return f"'{key}' (estimated)" if key in self.estimated else f"'{key}'"

    def names(self, keys):
        return ", ".join(self.name(k) for k in keys)


@dataclass(frozen=True)
class Rule:
    """One rule: `broken(params, memo)` -> bool array (True where broken); `explain(params,
    context)` -> the message for one vehicle (without the file name)."""

    code: str
    keys: tuple             # the numeric keys it reads (evaluated only when all are present)
    severity: str
    broken: Callable
    explain: Callable
    applies: Callable = field(default=lambda context: True)   # for the loader's context


@dataclass(frozen=True)
class Problem:
    """A broken rule of one vehicle: its code, the keys concerned, error or warning, message."""

    code: str
    keys: tuple
    severity: str
    text: str


# ---------------------------------------------------------------------------- inertia tensors
def principal_moments(ixx, iyy, izz, pxz=0.0):
    """(moments (..., 3) ascending, finite (...)) of tensors with one product of inertia pxz
    (+integral x z dm; the tensor's entry is -pxz). Non-finite tensors get moments 1, 1, 1."""
    ixx, iyy, izz, pxz = np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                               for v in (ixx, iyy, izz, pxz)))
    J = np.zeros(ixx.shape + (3, 3))
    J[..., 0, 0], J[..., 1, 1], J[..., 2, 2] = ixx, iyy, izz
    J[..., 0, 2] = J[..., 2, 0] = -pxz
    finite = np.isfinite(J).all(axis=(-1, -2))
    return np.linalg.eigvalsh(np.where(finite[..., None, None], J, np.eye(3))), finite


def _tensor_state(p, memo, body):
    if body not in memo:
        keys = TENSORS[body]
        moments, finite = principal_moments(*(p[k] for k in keys[:3]),
                                            p[keys[3]] if len(keys) > 3 else 0.0)
        allowance = (TRIANGLE_TOLERANCE if body == "front" and p.get("accept_triangle_violation")
                     else 0.0)
        not_definite, triangle = classify_moments(moments, allowance)
        memo[body] = (moments, finite & not_definite, finite & triangle)
    return memo[body]


def _moments_text(moments):
    return ", ".join(f"{m:.4g}" for m in np.asarray(moments).ravel())


def _tensor_keys_text(body, context):
    keys = TENSORS[body]
    estimated = [k for k in keys if k in context.estimated]
    note = " (estimated from masses and dimensions: give measured ones)" if estimated else ""
    return f"keys {', '.join(keys)}{note}"


def _tensor_rules(body):
    label = body
    expected = "; expected a positive-definite tensor obeying the triangle inequality"

    def explain_definite(p, context):
        moments = _tensor_state(p, {}, body)[0]
        if body == "rider":
            return (f"keys I_xb, I_yb, I_zb: the rider body is unphysical: inertia tensor is not "
                    f"positive definite (principal moments {_moments_text(moments)} kg m^2)")
        return (f"{_tensor_keys_text(body, context)}: the {label} inertia is unphysical: inertia "
                f"tensor is not positive definite (principal moments {_moments_text(moments)} "
                f"kg m^2){expected}")

    def explain_triangle(p, context):
        moments = np.asarray(_tensor_state(p, {}, body)[0]).ravel()
        a, b, c = moments
        text = f"principal moments {a:.4g}, {b:.4g}, {c:.4g} kg m^2 violate the triangle inequality"
        if body == "rider":
            return f"keys I_xb, I_yb, I_zb: the rider body is unphysical: {text}"
        if body == "front" and p.get("accept_triangle_violation"):
            text += (f" by {(c - a - b) / c:.1%} of the largest moment, more than the "
                     f"{TRIANGLE_TOLERANCE:.0%} accept_triangle_violation covers")
        return (f"{_tensor_keys_text(body, context)}: the {label} inertia is unphysical: "
                f"{text}{expected}")

    keys = TENSORS[body]
    return (Rule(f"{body}_inertia_not_positive_definite", keys, ERROR,
                 lambda p, memo: _tensor_state(p, memo, body)[1], explain_definite),
            Rule(f"{body}_inertia_triangle_inequality", keys, ERROR,
                 lambda p, memo: _tensor_state(p, memo, body)[2], explain_triangle))


# ---------------------------------------------------------------------------- crown radii
def _usual(key):
    return usual_range(key)


def _crown_rules(w):
    rho, t, r = f"rho_{w}", f"t_{w}", f"r_{w}"

    def negative(p, context):
        return (f"key '{rho}': value {p[rho]} exceeds {r} = {p[r]} (negative crown radius); "
                f"expected 0 < {rho} <= {r}")

    def not_below(p, context):
        if t in context.written:
            return (f"key '{t}': value {context.written[t]} is not below {r} = {p[r]} (a tyre's "
                    f"crown radius is less than its wheel's radius; {rho} = {r} - {t} = "
                    f"{p[rho]:.4g} m); expected 0 <= {t} < {r}")
        return f"key '{rho}': value {p[rho]} is not positive; expected 0 < {rho} <= {r}"

    def unusual(p, context):
        low, high = _usual(t)
        rho_low, rho_high = _usual(rho)
        crown = p[r] - p[rho]
        text = (f"key '{rho}': {p[rho]:g} m gives the crown radius {t} = {r} - {rho} = "
                f"{crown:.4g} m, unusual (usually {low:g} to {high:g} m; {rho} usually "
                f"{rho_low:g} to {rho_high:g} m)")
        if crown > high:
            return (f"{text}; {rho} is the torus centre-line radius: write a spec sheet's crown "
                    f"radius as {t}")
        return f"{text}: {'a knife-edge wheel' if crown == 0 else 'a thin tyre section'}"

    def unusual_broken(p, memo):
        low, high = _usual(t)
        crown = np.asarray(p[r]) - np.asarray(p[rho])
        return ~((low <= crown) & (crown <= high))

    return (Rule("crown_radius_negative", (rho, r), ERROR,
                 lambda p, memo: np.asarray(p[rho] > p[r]), negative),
            Rule("crown_radius_not_below_wheel_radius", (rho, r), ERROR,
                 lambda p, memo: np.asarray(p[rho] <= 0), not_below),
            Rule("crown_radius_unusual", (rho, r), WARNING, unusual_broken, unusual,
                 applies=lambda context: t not in context.written))


# ---------------------------------------------------------------------------- positions
FRONT_COM_KEYS = ("h_q", "l_z", "e_f", "epsilon_deg")
COM_KEYS = ("m_f", "m_r", "b_r", "p", "a_n", "epsilon_deg", "h_q", "l_z", "e_f")


def _front_com(p, memo):
    if "front_com" not in memo:
        memo["front_com"] = front_com_upright(p)
    return memo["front_com"]


def _com_x(p, memo):
    if "com_x" not in memo:
        x_f = _front_com(p, memo)[0]
        m_f, m_r = np.asarray(p["m_f"], dtype=float), np.asarray(p["m_r"], dtype=float)
        memo["com_x"] = (m_r * p["b_r"] + m_f * x_f) / (m_r + m_f)
    return memo["com_x"]


def _front_com_text(p, context):
    height = float(front_com_upright(p)[1])
    return (f"keys {context.names(('h_q', 'l_z', 'e_f'))}: the front centre of mass is at height "
            f"{height:.4g} m (h_q - l_z cos(caster) + e_f sin(caster)), not above the ground; "
            "expected l_z, the front centre of mass below Q along the steering axis, to leave it "
            "above the ground")


def _com_text(p, context):
    x = float(_com_x(p, {}))
    return (f"keys {context.names(('b_r', 'm_r', 'm_f', 'l_z', 'e_f'))}: the vehicle's centre of "
            f"mass lies {x:.4g} m ahead of the rear contact, not between the contact points (0 to "
            f"p = {p['p']}): a wheel would carry no load standing; expected the centre of mass "
            "within the wheelbase")


def _frame_height(p):
    m_r, h_r, m_b, h_b = (np.asarray(p[k], dtype=float) for k in ("m_r", "h_r", "m_b", "h_b"))
    return (m_r * h_r - m_b * h_b) / (m_r - m_b)


POSITION_RULES = (
    Rule("rear_com_behind_rear_contact", ("b_r",), ERROR,
         lambda p, memo: np.asarray(p["b_r"] < 0),
         lambda p, c: (f"key 'b_r': value {p['b_r']} puts the rear centre of mass behind the rear "
                       f"contact point; expected 0 <= b_r <= p = {p['p']} (the rear centre of "
                       "mass ahead of the rear contact, within the wheelbase)")),
    Rule("rear_com_ahead_of_front_contact", ("b_r", "p"), ERROR,
         lambda p, memo: np.asarray(p["b_r"] > p["p"]),
         lambda p, c: (f"key 'b_r': value {p['b_r']} puts the rear centre of mass ahead of the "
                       f"front contact point (wheelbase p = {p['p']}); expected 0 <= b_r <= p")),
    Rule("front_com_below_ground", FRONT_COM_KEYS, ERROR,
         lambda p, memo: ~(_front_com(p, memo)[1] > 0), _front_com_text),
    Rule("com_outside_wheelbase", COM_KEYS, ERROR,
         lambda p, memo: ~((_com_x(p, memo) > 0) & (_com_x(p, memo) < p["p"])), _com_text),
)
RIDER_RULES = (
    Rule("rider_mass_not_below_rear", ("m_b", "m_r"), ERROR,
         lambda p, memo: np.asarray(p["m_b"] >= p["m_r"]),
         lambda p, c: (f"key 'm_b': value {p['m_b']} is not below m_r = {p['m_r']}; expected "
                       "the rider to be part of the rear assembly")),
    Rule("rider_com_behind_rear_axle", ("b_b",), ERROR,
         lambda p, memo: np.asarray(p["b_b"] < 0),
         lambda p, c: (f"key 'b_b': value {p['b_b']} puts the rider's centre of mass behind the "
                       f"rear axle; expected 0 <= b_b <= p = {p['p']}")),
    Rule("rider_com_ahead_of_front_contact", ("b_b", "p"), ERROR,
         lambda p, memo: np.asarray(p["b_b"] > p["p"]),
         lambda p, c: (f"key 'b_b': value {p['b_b']} puts the rider's centre of mass ahead of "
                       f"the front contact point (wheelbase p = {p['p']}); expected "
                       "0 <= b_b <= p")),
    Rule("frame_com_below_ground", ("m_r", "h_r", "m_b", "h_b"), ERROR,
         lambda p, memo: np.asarray((p["m_b"] < p["m_r"]) & ~(_frame_height(p) > 0)),
         lambda p, c: (f"keys 'h_b', 'm_b', 'h_r': the rear assembly without the rider would have "
                       f"its centre of mass at height {_frame_height(p):.4g} m ((m_r h_r - m_b "
                       "h_b) / (m_r - m_b)), not above the ground; expected the rider's mass and "
                       "height (m_b, h_b) to be part of the rear assembly's (m_r, h_r)")),
)
WARNING_RULES = (
    Rule("q_below_front_axle", ("h_q", "r_f"), WARNING,
         lambda p, memo: np.asarray(p["h_q"] < p["r_f"]),
         lambda p, c: (f"key 'h_q': {p['h_q']:g} m is below the front axle (r_f = {p['r_f']:g} m): "
                       "unusual (usually h_q > r_f: Q, on the steering axis, is the steering head, "
                       "above the wheel)")),
)

RULES = (*_crown_rules("f"), *_crown_rules("r"), *POSITION_RULES,
         *_tensor_rules("front"), *_tensor_rules("rear"), *_tensor_rules("rider"),
         *RIDER_RULES, *WARNING_RULES)
CODES = tuple(dict.fromkeys(r.code for r in RULES))


# ---------------------------------------------------------------------------- evaluation
def _present(rule, params):
    return all(k in params for k in rule.keys)


def vehicle_problems(params, context=None):
    """The broken rules of one vehicle (scalar values), errors and warnings, in rule order."""
    context = context or Context()
    memo = {}
    out = []
    with np.errstate(all="ignore"):
        for rule in RULES:
            if not _present(rule, params) or not rule.applies(context):
                continue
            if bool(np.asarray(rule.broken(params, memo)).any()):
                out.append(Problem(rule.code, context.as_written(rule.keys), rule.severity,
                                   rule.explain(params, context)))
    return out


def bound_problems(params, varying_only=True):
    """(reason, mask) per key outside its schema bounds (or not finite), elementwise; with
    `varying_only` only the keys whose value is an array."""
    out = []
    for key, bounds in schema_bounds().items():
        if key not in params or (varying_only and np.ndim(params[key]) == 0):
            continue
        a = np.asarray(params[key], dtype=float)
        bad = ~np.isfinite(a)
        if "minimum" in bounds:
            bad |= a < bounds["minimum"]
        if "exclusiveMinimum" in bounds:
            bad |= a <= bounds["exclusiveMinimum"]
        if "maximum" in bounds:
            bad |= a > bounds["maximum"]
        if "exclusiveMaximum" in bounds:
            bad |= a >= bounds["exclusiveMaximum"]
        out.append((f"{OUT_OF_SCHEMA_RANGE} ({key})", bad))
    return out


def sample_problems(params):
    """(reason, mask) for every schema bound and every error rule a batch of vehicles can
    break, elementwise; a rule none of whose keys varies (an array) is skipped, its values
    being the base vehicle's, which was checked when it was loaded. A reason is the rule's
    code with the keys concerned, e.g. "rear_com_behind_rear_contact (b_r)"."""
    out = bound_problems(params)
    memo = {}
    with np.errstate(all="ignore"):
        for rule in RULES:
            if rule.severity != ERROR or not _present(rule, params):
                continue
            if not any(np.ndim(params[k]) for k in rule.keys):
                continue
            out.append((f"{rule.code} ({', '.join(rule.keys)})",
                        np.asarray(rule.broken(params, memo))))
    return out
