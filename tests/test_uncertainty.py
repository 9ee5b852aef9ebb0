"""Interval propagation (issue 22 part 3): checked on a metric with a closed-form interval, then
on the solver's own metrics."""

import numpy as np
import pytest

from solver import load_vehicle
from solver.kernel.batch import as_batch
from solver.studies import uncertainty as un
from solver.studies.design_metrics import design_metrics, metric_table


@pytest.fixture(scope="module")
def gk():
    return load_vehicle("grand_king")


def _linear_in_n0(vehicle):
    """A metric linear in the nominal load: 2 N0 + 1 (N)."""
    n0 = np.ravel(as_batch(vehicle).constants["tyre_f"]["N0"])
    return {"linear": 2.0 * n0 + 1.0}


def test_a_metric_linear_in_one_uniform_input_has_the_closed_form_interval(gk):
    """N0 ~ U(a, b): the metric 2 N0 + 1 has the 5-95 % range 2 (a + q (b - a)) + 1 for q =
    0.05, 0.95. The sample quantile of n draws scatters by (b - a) sqrt(q (1 - q) / n) in N0;
    four such errors is the tolerance (the draws are seeded, so the test is repeatable)."""
    a, b, n = 100.0, 140.0, 4096
    out = un.propagate(_linear_in_n0, gk, [un.nominal_load_source(a, b)], n=n, seed=3)
    tol = 4 * 2 * (b - a) * np.sqrt(0.05 * 0.95 / n)
    assert out["linear"]["low"] == pytest.approx(2 * (a + 0.05 * (b - a)) + 1, abs=tol)
    assert out["linear"]["high"] == pytest.approx(2 * (a + 0.95 * (b - a)) + 1, abs=tol)
    assert out["linear"]["value"] == 2 * gk["N0_f"] + 1
    assert out["linear"]["contributor"] == "N0"


def test_the_widest_source_alone_is_the_largest_contributor(gk):
    """A second source that the metric does not read contributes nothing."""
    sources = [un.tyre_source(gk, 0.10), un.nominal_load_source(110.0, 130.0)]
    out = un.propagate(_linear_in_n0, gk, sources, n=64, seed=0)
    assert out["linear"]["widths"]["tyre"] == 0.0
    assert out["linear"]["contributor"] == "N0"


def test_a_tied_source_draws_one_value_for_all_its_keys():
    source = un.nominal_load_source(100.0, 140.0)
    drawn = un.draw([source], 50, seed=1)
    np.testing.assert_array_equal(drawn["N0_f"], drawn["N0_r"])
    assert drawn["N0_f"].min() >= 100.0 and drawn["N0_f"].max() <= 140.0
    again = un.draw([source], 50, seed=1)
    np.testing.assert_array_equal(drawn["N0_f"], again["N0_f"])


def test_solver_metrics_get_intervals_around_their_value(gk):
    table = metric_table(speeds_kmh=(50.0,), accels_g=(0.2,), limit_radii_m=(10.0,))

    def metrics(vehicle):
        return design_metrics(vehicle, table=table)[0]

    sources = [un.tyre_source(gk, 0.10), un.nominal_load_source(116.0, 125.0)]
    out = un.propagate(metrics, gk, sources, n=32, seed=0)
    for name in ("phi10_deg", "max_lateral_accel_g_R10", "torque_Nm_V50_ay0.2"):
        r = out[name]
        assert r["low"] < r["high"], name
        assert r["low"] <= r["value"] <= r["high"], (name, r)
        assert r["contributor"] in ("tyre", "N0")


def test_a_paired_difference_uses_the_same_draws(gk):
    """A vehicle against itself: the paired difference is exactly zero for every draw, so it
    never 'differs'; unpaired it would not be."""
    sources = [un.tyre_source(gk, 0.10)]
    table = metric_table(speeds_kmh=(50.0,), accels_g=(0.2,), limit_radii_m=())

    def metrics(vehicle):
        return design_metrics(vehicle, table=table)[0]

    diff = un.paired_difference(metrics, gk, gk, sources, sources, n=16, seed=2)
    assert diff["torque_Nm_V50_ay0.2"] == (0.0, 0.0)
    assert not un.differs(diff["torque_Nm_V50_ay0.2"])
    assert un.differs((0.1, 0.4)) and un.differs((-0.4, -0.1)) and not un.differs((-0.1, 0.3))
