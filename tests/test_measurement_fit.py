"""Calibration against synthetic measurements of a stated vehicle plus stated noise."""

import numpy as np
import pytest
import yaml

from solver import load_vehicle
from solver.studies.fitting import calibrate, calibrated_yaml, fit_least_squares
from solver.studies.measure.files import OUTPUTS, Measurement, parse_measurement
from solver.studies.measure.overlay import overlay_table, residual_stats
from solver.studies.measure.synthetic import DEFAULT_NOISE, csv_text, synthetic_points

TRUE = {"N0": 250.0, "C_phi_f": 0.05}     # the project's defaults are 164.2 N and 0.043
FIT = {"N0": (20.0, 2000.0), "C_phi_f": (0.0, 0.2)}


@pytest.fixture(scope="module")
def grand_king():
    return load_vehicle("grand_king")


def circle_tests(vehicle, n, seed):
    """n points on two constant-radius circles, 0.05 to 0.4 g, outputs with DEFAULT_NOISE."""
    radius = np.tile([20.0, 50.0], n // 2 + 1)[:n]
    speed = 3.6 * np.sqrt(np.linspace(0.05, 0.4, n) * 9.81 * radius)
    columns = synthetic_points(vehicle, speed, radius, seed=seed)
    assert len(columns["radius_m"]) == n, "every synthetic point is inside the envelope"
    return parse_measurement(csv_text(columns), "synthetic.csv", "grand_king", "synthetic")


@pytest.fixture(scope="module")
def truth(grand_king):
    return grand_king.with_params(N0_f=TRUE["N0"], N0_r=TRUE["N0"], C_phi_f=TRUE["C_phi_f"])


@pytest.fixture(scope="module")
def fits(grand_king, truth):
    return {n: calibrate(grand_king, [circle_tests(truth, n, seed=0)], FIT) for n in (20, 80)}


@pytest.mark.slow
def test_interval_coverage_over_noise_draws(grand_king, truth):
    # a 95 % interval may miss in one draw: over 12 draws at 40 points at least 10 must hold
    hits = np.zeros(2)
    for seed in range(100, 112):
        fit = calibrate(grand_king, [circle_tests(truth, 40, seed=seed)], FIT)
        hits += [r["ci95_low"] < TRUE[r["parameter"]] < r["ci95_high"] for r in fit.records()]
    assert np.all(hits >= 10), hits


def test_recovers_true_values_within_their_95_percent_intervals(fits):
    for n, fit in fits.items():
        for record in fit.records():
            true = TRUE[record["parameter"]]
            assert record["ci95_low"] < true < record["ci95_high"], (n, record)
            assert record["initial"] != pytest.approx(true, rel=0.1), "starts away from truth"
        assert fit.success


def test_intervals_shrink_as_points_grow(fits):
    width = {n: fit.ci_high - fit.ci_low for n, fit in fits.items()}
    assert np.all(width[80] < 0.7 * width[20])      # ~ 1/sqrt(4) = 0.5 expected


def test_n0_and_camber_stiffness_are_strongly_correlated_in_circle_tests(fits):
    # a finding, not a defect: in the linear tyre range the camber thrust and the slip both
    # scale with lateral acceleration, so the data fix mainly a combination; the fit says so
    fit = fits[80]
    assert abs(fit.correlation[0, 1]) > 0.95
    assert any("N0 and C_phi_f" in w for w in fit.warnings)


@pytest.mark.golden
def test_perfectly_correlated_parameters_get_the_identifiability_warning():
    x = np.linspace(0.0, 1.0, 30)
    y = 3.0 * x + np.random.default_rng(1).normal(0, 0.01, x.size)
    fit = fit_least_squares(lambda p: (p[0] + p[1]) * x - y, [1.0, 1.0], [-10, -10], [10, 10],
                            ("a", "b"))
    assert any("not identifiable" in w for w in fit.warnings)
    assert fit.value.sum() == pytest.approx(3.0, abs=0.01)


def test_a_parameter_without_effect_is_singular(grand_king, truth):
    m = circle_tests(truth, 10, seed=3)
    # the rider block only serves the derived variants (empty, posture): the base vehicle's
    # states do not depend on the rider's own inertia
    fit = calibrate(grand_king, [m], {"C_phi_f": (0, 0.2), "I_xb": (1.0, 30.0)})
    assert any("singular" in w for w in fit.warnings)


def test_well_conditioned_fit_has_no_warning(grand_king, truth):
    fit = calibrate(grand_king, [circle_tests(truth, 20, seed=5)], {"C_phi_f": (0.0, 0.2)})
    assert fit.warnings == []
    lo, hi = fit.ci_low[0], fit.ci_high[0]
    assert lo < fit.value[0] < hi


def test_calibrated_file_loads_and_improves_the_overlay(grand_king, truth, fits, tmp_path):
    m = circle_tests(truth, 40, seed=0)
    raw = yaml.safe_load(open(grand_king.source, encoding="utf-8"))
    path = tmp_path / "grand_king.yaml"
    path.write_text(calibrated_yaml(raw, fits[80], ["synthetic"]), encoding="utf-8")
    calibrated = load_vehicle(str(path))
    assert calibrated.params["N0_f"] == calibrated.params["N0_r"] == pytest.approx(
        fits[80].value[0], rel=1e-5)
    before = residual_stats(overlay_table(grand_king, m), m.outputs)
    after = residual_stats(overlay_table(calibrated, m), m.outputs)
    chi = [sum((r["rms"] / DEFAULT_NOISE[r["output"]]) ** 2 for r in s) for s in (before, after)]
    assert chi[1] < 0.5 * chi[0]


def test_overlay_residual_is_measured_minus_predicted(grand_king, truth):
    m = circle_tests(truth, 10, seed=2)
    table = overlay_table(truth, m)
    for out in OUTPUTS:
        np.testing.assert_allclose(table[f"residual_{out}"],
                                   table[f"measured_{out}"] - table[f"predicted_{out}"])
        # the truth's residuals are the stated noise: RMS near the noise, bias small
    stats = {r["output"]: r for r in residual_stats(table, m.outputs)}
    for out, sd in DEFAULT_NOISE.items():
        assert 0.3 * sd < stats[out]["rms"] < 2.5 * sd
        assert stats[out]["n_valid"] == 10


def test_invalid_points_are_flagged_and_left_out_of_the_statistics(grand_king):
    m = Measurement("x.csv", "grand_king", "x", ("speed_kmh", "radius_m"),
                    {"speed_kmh": np.array([30.0, 120.0]), "radius_m": np.array([30.0, 10.0]),
                     "roll_deg": np.array([13.0, 50.0])}, ("roll_deg",))
    table = overlay_table(grand_king, m)
    assert list(table["valid"]) == [True, False]
    assert table["invalid_reason"][1] != ""
    stats = residual_stats(table, m.outputs)[0]
    assert stats["n_valid"] == 1 and stats["n_invalid"] == 1
    assert stats["rms"] == pytest.approx(abs(table["residual_roll_deg"][0]))
