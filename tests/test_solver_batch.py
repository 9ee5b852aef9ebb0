"""A batch of vehicles in one solve equals the vehicles solved one by one (issue 9 section 1)."""

import numpy as np
import pytest

from solver import SCALAR_FIELDS, load_vehicle, phi10, solve
from solver.kernel.batch import UNPHYSICAL, vehicle_batch
from solver.vehicle.bodies import (
    classify_moments,
    make_body,
    physical_problems,
    tensor_from_products,
)
from solver.vehicle.rules import principal_moments

VARIED = ("m_f", "m_r", "p", "epsilon_deg", "a_n", "r_f", "r_r", "rho_r", "b_r", "h_r", "I_xr",
          "I_zr", "I_xzr", "I_xf", "I_wf", "e_f", "l_z", "h_q", "N0_f", "N0_r", "d1_r",
          "C_lambda_scale_f", "mu_f", "t0_f", "M1_r")
SAMPLES = 50


@pytest.fixture(scope="module")
def samples():
    base = load_vehicle("grand_king")
    rng = np.random.default_rng(20261213)
    values = {k: base[k] * rng.uniform(0.85, 1.15, SAMPLES) for k in VARIED}
    values["m_f"][7] = -3.0                       # unphysical: negative mass
    values["rho_r"][11] = values["r_r"][11] + 0.01  # unphysical: negative crown radius
    return base, values


def _one(base, values, i):
    return base.with_params(**{k: float(v[i]) for k, v in values.items()})


@pytest.mark.parametrize("geometry", ["exact", "thesis"])
def test_batched_solve_equals_per_vehicle_solves(samples, geometry):
    base, values = samples
    batch = vehicle_batch(base, **{k: v[:, None] for k, v in values.items()})
    rolls = np.array([3.0, 12.0, 21.0, 27.0])
    states = solve(batch, roll_deg=rolls, radius_m=25.0, geometry=geometry)
    assert states.shape == (SAMPLES, rolls.size)
    f10 = phi10(batch, geometry=geometry)
    assert f10.shape == (SAMPLES, 1)
    physical = batch.physical.ravel()
    assert not physical[7] and not physical[11] and physical.sum() >= 30
    for i in range(SAMPLES):
        if not physical[i]:
            assert (states["invalid_reason"][i] == UNPHYSICAL).all()
            assert not states["valid"][i].any() and np.isnan(f10[i, 0])
            continue
        one = solve(_one(base, values, i), roll_deg=rolls, radius_m=25.0, geometry=geometry)
        for key in SCALAR_FIELDS:
            got, want = states[key][i], one[key]
            if got.dtype.kind in "fc":
                np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12,
                                           err_msg=f"sample {i} {key}")
            else:
                assert list(got) == list(want), (i, key)
        assert f10[i, 0] == phi10(_one(base, values, i), geometry=geometry)


def test_unphysical_samples_are_marked_not_raised():
    base = load_vehicle("gtr")
    batch = vehicle_batch(base, I_zr=np.array([base["I_zr"], 200.0, -1.0, np.nan]),
                          epsilon_deg=np.array([base["epsilon_deg"], 20.0, 20.0, 95.0]))
    assert list(batch.physical) == [True, False, False, False]
    assert batch.reasons[1] == "rear_inertia_triangle_inequality (I_xr, I_yr, I_zr, I_xzr)"
    assert batch.reasons[3] == "out_of_schema_range (I_zr)"     # NaN (the caster 95 too)
    states = solve(batch, roll_deg=10.0, radius_m=40.0)
    assert states["valid"][0] and not states["valid"][1:].any()
    assert list(states["invalid_reason"][1:]) == [UNPHYSICAL] * 3


def test_a_batch_key_must_be_a_numeric_parameter():
    with pytest.raises(ValueError, match="name"):
        vehicle_batch(load_vehicle("gtr"), name=np.array([1.0]))


def test_vectorised_tensor_check_agrees_with_the_body_check():
    rng = np.random.default_rng(3)
    moments = rng.uniform(0.1, 30.0, (400, 3))
    products = rng.uniform(-8.0, 8.0, 400)
    eigen, finite = principal_moments(moments[:, 0], moments[:, 1], moments[:, 2], products)
    not_definite, triangle = classify_moments(eigen)
    flags = finite & ~(not_definite | triangle)
    for (ixx, iyy, izz), pxz, flag in zip(moments, products, flags, strict=True):
        body = make_body(1.0, 0, 0, 1.0, tensor_from_products(ixx, iyy, izz, pxz=pxz))
        assert flag == (not physical_problems(body))


@pytest.mark.parametrize(("tensor", "key", "value"), [
    ("front", "I_yf", 1.8718 / 0.95),     # 5 % violation: inside the 10 % exemption
    ("front", "I_yf", 1.8718 / 0.85),     # 15 %: beyond it
    ("rear", "I_zr", 70.0),               # rear: never exempt
    ("rear", "I_zr", 12.0),               # physical
])
def test_batch_and_vehicle_file_agree_on_the_triangle_exemption(tmp_path, tensor, key, value):
    """Grand King carries accept_triangle_violation: the file loader and the batch check must
    accept and refuse the same tensors (front only, up to the stated tolerance)."""
    from solver.base.errors import InputError

    text = open("config/vehicles/grand_king.yaml", encoding="utf-8").read()
    lines = [f"{key}: {value!r}" if line.startswith(f"{key}:") else line
             for line in text.splitlines()]
    path = tmp_path / "gk.yaml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    try:
        load_vehicle(path)
        file_ok = True
    except InputError as error:
        assert tensor in str(error)
        file_ok = False
    batch = vehicle_batch(load_vehicle("grand_king"), **{key: np.array([value])})
    assert bool(batch.physical[0]) == file_ok
    assert file_ok == (value in (1.8718 / 0.95, 12.0))
