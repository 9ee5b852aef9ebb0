"""Property-based tests of solved states (issue 12 section 3): random physical vehicles and
random inputs over the whole (phi, R_c), (phi, delta) and (V, R_c) domains, extremes included.

For every example each state is either converged with residual <= 1e-9, or marked invalid with
a reason; the solver never raises, never gives NaN in a valid row and never hangs (a deadline
per example). The profile is chosen by SOLVER_FUZZ_PROFILE: `ci` (default, a few hundred
examples) or `bench` (>= 10,000, run and counted by benchmarks/solver_fuzz.py).
"""

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, reject, settings
from hypothesis import strategies as st

from solver import SCALAR_FIELDS, InputError, phi10, solve, vehicle_from_mapping
from solver.kernel.batch import UNPHYSICAL, vehicle_batch
from solver.vehicle.upright import steering_axis_x

pytestmark = pytest.mark.slow    # long property searches (about 45 s): not in test-fast

PROFILES = {                  # state examples; a tenth as many batches (at most 300)
    "ci": dict(max_examples=200),
    "bench": dict(max_examples=10_000),
    # the first failure as found, unshrunk (shrinking a slow example can take many minutes)
    "debug": dict(max_examples=200, phases=[Phase.explicit, Phase.generate]),
}
PROFILE = os.environ.get("SOLVER_FUZZ_PROFILE", "ci")
# the deadline is a hang detector, not a speed target: the machine may be shared and loaded.
# CI replays the same examples every run; the benchmark draws new ones each time.
SETTINGS = settings(**PROFILES[PROFILE], deadline=60_000, database=None,
                    derandomize=PROFILE != "bench", suppress_health_check=[HealthCheck.too_slow,
                                                             HealthCheck.filter_too_much])
PROGRESS = int(os.environ.get("SOLVER_FUZZ_PROGRESS", "0"))   # print a count every N examples


def _count(kind):
    EXAMPLES[kind] += 1
    if PROGRESS and EXAMPLES[kind] % PROGRESS == 0:
        print(f"{kind}: {EXAMPLES[kind]} examples", flush=True)
EXAMPLES = {"states": 0, "batches": 0}      # counted for the benchmark script
TOLERANCE = 1e-9


def _between(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


@st.composite
def tensors(draw, scale_lo, scale_hi):
    """Moments and the xz product of a positive-definite tensor obeying the triangle
    inequality: principal moments (y+z, x+z, x+y) with x, y, z > 0, turned about y."""
    x, y, z = (draw(_between(0.01, 1.0)) for _ in range(3))
    scale = draw(_between(scale_lo, scale_hi))
    p1, p2, p3 = scale * (y + z), scale * (x + z), scale * (x + y)
    angle = draw(_between(-math.pi / 2, math.pi / 2))
    c, s = math.cos(angle), math.sin(angle)
    return p1 * c * c + p3 * s * s, p2, p1 * s * s + p3 * c * c, (p1 - p3) * s * c


@st.composite
def vehicles(draw):
    p = draw(_between(0.6, 2.2))
    r_f, r_r = draw(_between(0.12, 0.45)), draw(_between(0.12, 0.45))
    eps = draw(_between(0.0, 45.0))
    h_q = draw(_between(0.4, 1.4))
    front = draw(tensors(0.05, 3.0))
    rear = draw(tensors(1.0, 80.0))
    data = {
        "name": "fuzz", "m_f": draw(_between(2.0, 80.0)), "m_r": draw(_between(20.0, 600.0)),
        "I_xf": front[0], "I_yf": front[1], "I_zf": front[2], "I_xzf": front[3],
        "I_xr": rear[0], "I_yr": rear[1], "I_zr": rear[2], "I_xzr": rear[3],
        "I_wf": draw(_between(0.0, 2.0)), "I_wr": draw(_between(0.0, 3.0)),
        "p": p, "a_n": draw(_between(-0.05, 0.3)), "epsilon_deg": eps,
        "r_f": r_f, "r_r": r_r, "rho_f": r_f * draw(_between(0.3, 1.0)),
        "rho_r": r_r * draw(_between(0.3, 1.0)), "b_r": p * draw(_between(0.05, 0.95)),
        "h_r": draw(_between(0.2, 1.3)), "e_f": draw(_between(-0.15, 0.15)),
        "l_z": draw(_between(0.0, 0.7)), "h_q": h_q,
    }
    data["b_q"] = float(steering_axis_x(data, h_q))
    for wheel in ("f", "r"):
        data.update({
            f"d1_{wheel}": draw(_between(3.0, 30.0)), f"d2_{wheel}": draw(_between(0.5, 15.0)),
            f"d4_{wheel}": draw(_between(0.6, 2.0)), f"d5_{wheel}": draw(_between(0.0, 1.0)),
            f"d6_{wheel}": draw(_between(0.0, 0.3)), f"d7_{wheel}": draw(_between(0.0, 0.5)),
            f"C_{wheel}": draw(_between(1.05, 1.95)), f"N0_{wheel}": draw(_between(30.0, 3000.0)),
            f"C_phi_{wheel}": draw(_between(0.0, 0.1)), f"t0_{wheel}": draw(_between(0.0, 0.04)),
            f"M1_{wheel}": draw(_between(0.0, 0.06)),
            f"lambda_max_{wheel}": draw(_between(0.03, 0.3)),
            f"f_w_{wheel}": draw(_between(0.0, 0.04)),
        })
    data["mu_f"] = draw(_between(0.0, 0.04))
    try:         # the loader's plausibility ranges decide what a physical vehicle is
        return vehicle_from_mapping(data, source="fuzz")
    except InputError:
        reject()


EXTREME_ROLL = st.sampled_from([-89.9, -45.0, 0.0, 1e-9, 60.0, 89.0, 89.999])
ROLL = st.one_of(_between(-89.99, 89.99), EXTREME_ROLL)
RADIUS = st.one_of(st.floats(0.05, 1e5, allow_nan=False), st.sampled_from([1e-3, 0.3, 1e6]))
STEER = st.one_of(_between(-89.9, 89.9), st.sampled_from([0.0, 1e-9, -1e-6, 60.0, 89.9]))
SPEED = st.one_of(st.floats(0.05, 400.0, allow_nan=False), st.sampled_from([1e-3, 600.0]))
MODES = {
    "roll_radius": (("roll_deg", ROLL), ("radius_m", RADIUS)),
    "roll_steer": (("roll_deg", ROLL), ("steer_deg", STEER)),
    "speed_radius": (("speed_kmh", SPEED), ("radius_m", RADIUS)),
}


@st.composite
def inputs(draw):
    mode = draw(st.sampled_from(sorted(MODES)))
    size = draw(st.integers(1, 6))
    return {name: np.array(draw(st.lists(values, min_size=size, max_size=size)))
            for name, values in MODES[mode]}


OPTIONS = st.fixed_dictionaries({
    "geometry": st.sampled_from(["exact", "thesis"]),
    "equations": st.sampled_from(["printed", "appendix"]),
    "tyres": st.sampled_from(["magic_formula", "magic_formula", "rigid"]),
    "bank_deg": st.one_of(st.just(0.0), _between(-30.0, 30.0)),
})


def check_states(states):
    """The property: converged within tolerance, or invalid with a reason; no NaN if valid."""
    f = states.fields
    valid, reason = f["valid"], f["invalid_reason"]
    assert np.all((reason == "") == valid)
    assert np.all(f["residual"][f["converged"]] <= TOLERANCE)
    assert np.all(f["converged"][valid])
    for key in SCALAR_FIELDS:
        values = f[key]
        if values.dtype.kind == "f" and key != "steering_ratio":   # xi is infinite at delta 0
            assert np.all(np.isfinite(values[valid])), key
    assert np.all(~np.isnan(f["steering_ratio"][valid]))
    assert set(f["region"]) <= {"I", "II", "III", "IV", "I'", "I''"}
    assert np.all(f["region"][~valid] == "IV")


@SETTINGS
@given(vehicle=vehicles(), given_inputs=inputs(), options=OPTIONS,
       with_phi10=st.sampled_from([False, False, False, True]))
def test_every_state_is_converged_or_marked_invalid(vehicle, given_inputs, options, with_phi10):
    _count("states")
    labels = {} if with_phi10 else {"phi10_deg": 25.0}
    states = solve(vehicle, **given_inputs, **options, **labels)
    check_states(states)


@settings(SETTINGS, max_examples=min(max(PROFILES[PROFILE]["max_examples"] // 10, 15), 300))
@given(vehicle=vehicles(), scale=st.lists(_between(-0.5, 3.0), min_size=2, max_size=5),
       given_inputs=inputs())
def test_batches_with_unphysical_samples_never_raise(vehicle, scale, given_inputs):
    """Scaled masses and caster, some of them unphysical (negative or beyond the schema)."""
    _count("batches")
    factors = np.array(scale)[:, None]
    batch = vehicle_batch(vehicle, m_f=vehicle["m_f"] * factors,
                          epsilon_deg=vehicle["epsilon_deg"] * factors)
    states = solve(batch, **{k: v[None, :] for k, v in given_inputs.items()})
    check_states(states)
    unphysical = ~batch.physical.ravel()
    assert np.all(states["invalid_reason"][unphysical] == UNPHYSICAL)
    f10 = phi10(batch)
    assert np.all(np.isnan(f10.ravel()[unphysical]))
