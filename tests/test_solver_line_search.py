"""phi10 is found in two batched solves and equals the bisection of one-state solves."""

import numpy as np
import pytest

import solver.states as states
from solver import load_vehicle, phi10


def bisection(validity, scan, resolution_deg, max_roll_deg):
    """The search as it was before batching: a scan, then one-state bisection steps."""
    valid = validity(scan)
    if not valid.any():
        return float("nan")
    first_good = int(np.argmax(valid))
    later_bad = np.flatnonzero(~valid[first_good:])
    if later_bad.size == 0:
        return float(max_roll_deg)
    first_bad = first_good + int(later_bad[0])
    lo, hi = scan[first_bad - 1], scan[first_bad]
    while hi - lo > resolution_deg:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if validity(np.array([mid]))[0] else (lo, mid)
    return float(lo)


@pytest.mark.parametrize("limit", [0.0, 0.3, 12.25, 12.2501, 24.4013, 24.49999, 59.9, 61.0])
@pytest.mark.parametrize("resolution", [1e-3, 1e-5, 0.2, 0.6])
@pytest.mark.parametrize("first_valid", [0.0, 3.2])
@pytest.mark.parametrize("slow_from", [0.0, 20.0, 100.0])
def test_batched_search_equals_bisection_on_a_known_validity(limit, resolution, first_valid,
                                                             slow_from):
    """Rows from `slow_from` deg on are still iterating when the scan's cap is reached."""
    def truth(rolls):
        rolls = np.asarray(rolls)
        return (rolls >= first_valid) & (rolls <= limit)

    def validity(rolls, max_iter=states.MAX_ITERATIONS):
        slow = (np.asarray(rolls) >= slow_from) & (max_iter < states.MAX_ITERATIONS)
        return truth(rolls) & ~slow, slow

    scan = np.arange(0.0, 60.0 + 1e-9, 0.5)
    want = bisection(truth, scan, resolution, 60.0)
    got = states._last_valid_roll(validity, scan, resolution, 60.0)
    assert got == want or (np.isnan(got) and np.isnan(want))


def test_the_search_takes_at_most_two_solves(monkeypatch):
    calls = []
    solve = states._solve

    def counting(*args, **kwargs):
        calls.append(np.size(kwargs["roll_deg"]))
        return solve(*args, **kwargs)

    monkeypatch.setattr(states, "_solve", counting)
    value = phi10(load_vehicle("grand_king"))
    assert len(calls) == 2          # no row the answer needs was still iterating in the scan
    assert 20 < value < 30
    assert calls[1] == 511          # every bisection candidate of the 0.5 deg bracket at once


@pytest.mark.parametrize("vid", ["grand_king", "choinori"])
def test_phi10_equals_the_bisection_of_one_state_solves(vid):
    vehicle = load_vehicle(vid)

    def validity(rolls):
        return states.solve(vehicle, roll_deg=rolls, radius_m=10.0,
                            phi10_deg=np.inf).fields["valid"]

    scan = np.arange(0.0, 60.0 + 1e-9, 0.5)
    assert phi10(vehicle) == bisection(validity, scan, 1e-3, 60.0)


def test_a_labelled_map_takes_two_solves_in_all(monkeypatch):
    """The phi10 scan rides along with the map's own states; the refinement is the second."""
    calls = []
    solve_states = states.solve_states

    def counting(*args, **kwargs):
        calls.append(np.size(kwargs["roll_deg"]))
        return solve_states(*args, **kwargs)

    monkeypatch.setattr(states, "solve_states", counting)
    vehicle = load_vehicle("gtr")
    rolls, radii = np.meshgrid(np.arange(0.0, 30.01, 5.0), [10.0, 50.0], indexing="ij")
    labelled = states.solve(vehicle, roll_deg=rolls, radius_m=radii)
    assert calls == [rolls.size + 121, 511]
    monkeypatch.undo()
    given = states.solve(vehicle, roll_deg=rolls, radius_m=radii, phi10_deg=phi10(vehicle))
    assert (labelled["region"] == given["region"]).all()
    np.testing.assert_array_equal(labelled["speed_kmh"], given["speed_kmh"])
