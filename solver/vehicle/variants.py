"""Study variants as data operations on a vehicle (docs/MODEL.md §11, docs/CONTRACT.md).

Each returns a new Vehicle; a derived rear body is checked for physical validity.
"""

from __future__ import annotations

import math

import numpy as np

from ..base.errors import InputError
from ..base.rotations import rot_x, rot_y
from .bodies import (
    INERTIA_CODES,
    Body,
    body_problems,
    combine,
    make_body,
    negated,
    physical_problems,
    rotated_about,
)
from .upright import steering_axis_x

# C_lambda_f / C_lambda_r scale the camber stiffness with the cornering stiffness (thesis 4-3-6,
# after its [20]: camber stiffness is proportional to cornering stiffness); the *_decoupled
# variants keep the camber stiffness, to show how much of the effect the coupling carries.
PERTURBABLE = ("p", "epsilon", "a_n", "r_f", "r_r", "m_f", "m_r", "C_lambda_f", "C_lambda_r",
               "C_lambda_f_decoupled", "C_lambda_r_decoupled")
KINDS = ("base", "empty", "perturb", "bodies", "posture")


def _checked(vehicle, rear, rider, what):
    problems = physical_problems(rear)
    if problems:
        raise InputError(f"{vehicle.source}: {what} leaves an unphysical rear assembly: "
                         f"{problems[0]}")
    return vehicle.with_rear(rear, rider)


def remove_rider(vehicle, inertia_fallback="scale"):
    """The empty vehicle: the rider body taken out of the rear assembly (parallel axes).

    Some published tables do not allow it (the remainder's inertia is not positive definite).
    With ``inertia_fallback="scale"`` mass and centre of mass are still removed exactly and the
    rear inertia is the tabled one scaled by the mass ratio, a stated approximation recorded in
    the vehicle's notes; with ``"error"`` the removal fails with the reason.
    """
    rider = vehicle.rider
    if rider is None:
        raise InputError(f"{vehicle.source}: no rider block (m_b, I_xb, ...) to remove; "
                         "expected the keys m_b, I_xb, I_yb, I_zb, b_b, h_b, l_b")
    rear = combine([vehicle.rear, negated(rider)], name="rear assembly without rider")
    coded = body_problems(rear)
    problems = [text for _, text in coded]
    inertia_only = bool(coded) and all(code in INERTIA_CODES for code, _ in coded)
    if inertia_only and inertia_fallback == "scale":
        ratio = rear.mass / vehicle.rear.mass
        scaled = Body(rear.mass, rear.com, tuple(map(tuple, vehicle.rear.inertia_array * ratio)),
                      rear.name)
        note = (f"removing the rider by the parallel-axis theorem leaves an unphysical rear "
                f"inertia ({problems[0]}); used the tabled rear inertia x {ratio:.3f} (mass "
                "ratio) with the exact mass and centre of mass instead")
        return (_checked(vehicle, scaled, None, "removing the rider").with_note(note)
                .with_approximation("rear_inertia_scaled"))
    return _checked(vehicle, rear, None, "removing the rider")


def edit_bodies(vehicle, remove=(), add=(), rear_wheel_spin_inertia=None):
    """Remove and add bodies of the rear assembly (engine, batteries, hub motor...)."""
    parts = [vehicle.rear]
    parts += [negated(_body(b, vehicle.source)) for b in remove]
    parts += [_body(b, vehicle.source) for b in add]
    rear = combine(parts, name="edited rear assembly")
    edited = _checked(vehicle, rear, vehicle.rider, "the body edit")
    if rear_wheel_spin_inertia is not None:
        if not rear_wheel_spin_inertia >= 0:
            raise InputError(f"{vehicle.source}: rear_wheel_spin_inertia "
                             f"{rear_wheel_spin_inertia!r}: expected a number >= 0 (kg m^2)")
        edited = edited.with_params(I_wr=float(rear_wheel_spin_inertia))
    return edited


def _body(spec, source):
    try:
        inertia = spec.get("I")
        return make_body(spec["mass"], spec["x"], spec.get("y", 0.0), spec["z"],
                         None if inertia is None else list(inertia), name=spec.get("name", ""))
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(f"{source}: body {spec!r}: expected name, mass, x, y, z and optional "
                         f"I = [Ixx, Iyy, Izz] ({exc})") from None


def rider_posture(vehicle, pitch_deg=0.0, lean_deg=0.0, hip_x=None, hip_z=None,
                  moving_fraction=0.6):
    """The rider's upper body (a fraction of the rider) turned about the hip.

    The upper body is modelled as the same shape as the whole rider scaled by the fraction,
    centred at the rider's centre of mass; the remainder (legs, pelvis) stays put, so with
    zero angles the vehicle is unchanged exactly. pitch > 0 leans forward, lean > 0 into the
    (right) turn.
    """
    rider = vehicle.rider
    if rider is None:
        raise InputError(f"{vehicle.source}: rider posture needs a rider block (m_b ...)")
    if not 0 < moving_fraction <= 1:
        raise InputError(f"posture moving_fraction {moving_fraction!r}: expected 0 < f <= 1")
    upper = Body(rider.mass * moving_fraction, rider.com,
                 tuple(map(tuple, rider.inertia_array * moving_fraction)), "upper body")
    rider_height = -rider.com[2]
    hip_height = 0.5 * rider_height if hip_z is None else hip_z   # default: half way up
    pivot = np.array([rider.com[0] if hip_x is None else hip_x, rider.com[1], -hip_height])
    # forward pitch turns the torso about +Y by a negative angle (nose down); lean into the
    # turn rolls it about +X toward +Y
    turn = rot_x(np.radians(lean_deg)) @ rot_y(-np.radians(pitch_deg))
    moved = rotated_about(upper, pivot, turn)
    rear = combine([vehicle.rear, negated(upper), moved], name="rear assembly, rider moved")
    new_rider = combine([rider, negated(upper), moved], name="rider, moved")
    return _checked(vehicle, rear, new_rider, "the rider posture")


def perturb(vehicle, parameter, factor):
    """One design parameter times `factor`, with the kept-constant rules of docs/MODEL.md §11.3."""
    if parameter not in PERTURBABLE:
        raise InputError(f"perturbation parameter {parameter!r}: expected one of "
                         f"{', '.join(PERTURBABLE)}")
    if not (isinstance(factor, (int, float)) and math.isfinite(factor) and factor > 0):
        raise InputError(f"perturbation factor {factor!r} for {parameter}: expected a number > 0")
    v = vehicle.params
    if parameter == "p":            # caster and trail kept: the front end moves forward
        shift = v["p"] * (factor - 1)
        return vehicle.with_params(p=v["p"] * factor, b_q=v["b_q"] + shift)
    if parameter in ("epsilon", "a_n"):
        # epsilon: p and trail kept; a_n: p and caster kept. Q keeps its height and slides
        # along the moved steering axis (keeping the table's own small offset from the axis).
        key = "epsilon_deg" if parameter == "epsilon" else "a_n"
        changed = vehicle.with_params(**{key: v[key] * factor})
        if not changed.params["epsilon_deg"] < 90:
            raise InputError(f"caster x {factor} = {changed.params['epsilon_deg']} deg: "
                             "expected < 90")
        b_q = v["b_q"] + steering_axis_x(changed.params, v["h_q"]) - steering_axis_x(v, v["h_q"])
        return changed.with_params(b_q=float(b_q))
    if parameter in ("r_f", "r_r"):  # crown radius kept
        w = parameter[-1]
        crown = v[f"r_{w}"] - v[f"rho_{w}"]
        r = v[f"r_{w}"] * factor
        if r <= crown:
            raise InputError(f"{parameter} x {factor} = {r:.4g} m: expected more than the crown "
                             f"radius {crown:.4g} m")
        return vehicle.with_params(**{f"r_{w}": r, f"rho_{w}": r - crown})
    if parameter == "m_f":
        return vehicle.with_params(m_f=v["m_f"] * factor)
    if parameter == "m_r":          # mass only: centre of mass and inertias kept
        rear = vehicle.rear
        scaled = Body(rear.mass * factor, rear.com, rear.inertia, rear.name)
        return vehicle.with_params(m_r=v["m_r"] * factor).with_rear(scaled, vehicle.rider)
    wheel = parameter.removesuffix("_decoupled")[-1]
    key = f"C_lambda_scale_{wheel}"
    if parameter.endswith("_decoupled"):
        return vehicle.with_params(**{key: v[key] * factor})
    # C_phi is the camber stiffness over the unscaled cornering stiffness: scaling it by the
    # same factor keeps the ratio to the scaled cornering stiffness (docs/MODEL.md §5.3)
    return vehicle.with_params(**{key: v[key] * factor,
                                  f"C_phi_{wheel}": v[f"C_phi_{wheel}"] * factor})


def build_variant(vehicle, spec):
    """Apply one variant spec of CONTRACT.md."""
    if not isinstance(spec, dict) or spec.get("kind") not in KINDS:
        raise InputError(f"variant {spec!r}: expected a mapping with kind in {', '.join(KINDS)}")
    kind = spec["kind"]
    if kind == "base":
        return vehicle
    if kind == "empty":
        return remove_rider(vehicle, spec.get("inertia_fallback", "scale"))
    if kind == "perturb":
        return perturb(vehicle, spec.get("parameter"), spec.get("factor"))
    if kind == "bodies":
        return edit_bodies(vehicle, spec.get("remove", ()), spec.get("add", ()),
                           spec.get("rear_wheel_spin_inertia"))
    return rider_posture(vehicle, spec.get("pitch_deg", 0.0), spec.get("lean_deg", 0.0),
                         spec.get("hip_x"), spec.get("hip_z"), spec.get("moving_fraction", 0.6))
