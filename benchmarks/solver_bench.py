"""Solver benchmark (not a test): the Grand King 61 x 60 map, vectorised vs one by one.

Prints states per second of the vectorised solve (one process, one thread requested) and of
the same states solved one at a time with scipy.optimize.root at the same tolerance, and
their ratio. Targets (issue 2): >= 100 000 states/s on one core, >= 50x the per-state loop.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.optimize import root  # noqa: E402

from solver import load_vehicle, solve  # noqa: E402
from solver.solve import TOLERANCE, Options, _Problem  # noqa: E402
from solver.states import phi10  # noqa: E402


def vectorised(vehicle, roll, radius, f10, repeats=5):
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        states = solve(vehicle, roll_deg=roll, radius_m=radius, phi10_deg=f10)
        best = min(best, time.perf_counter() - start)
    return best, states


def one_by_one(vehicle, roll, radius, reference, count):
    """scipy.optimize.root (hybr) on the same three residuals, state by state."""
    options = Options()
    eps = np.radians(vehicle["epsilon_deg"])
    from solver.geometry import steer_from_kinematic
    start = time.perf_counter()
    worst = 0.0
    for phi_deg, R in zip(roll.ravel()[:count], radius.ravel()[:count], strict=True):
        fixed = {"phi": np.array([np.radians(phi_deg)]), "radius": np.array([R])}
        problem = _Problem(vehicle, options, "roll_radius", fixed)
        idx = np.array([0])
        x0 = [float(steer_from_kinematic(fixed["phi"], np.arctan(vehicle["p"] / R), eps)[0]),
              0.0, 0.0]
        sol = root(lambda x, p=problem, i=idx: p.evaluate(np.asarray(x)[None, :], i)[0][0], x0,
                   method="hybr", tol=TOLERANCE * 1e-3)
        worst = max(worst, float(np.max(np.abs(problem.evaluate(sol.x[None, :], idx)[0]))))
    elapsed = time.perf_counter() - start
    return elapsed, worst


def main():
    vehicle = load_vehicle("grand_king")
    roll, radius = np.meshgrid(np.arange(0.0, 30.01, 0.5), np.arange(5.0, 300.1, 5.0),
                               indexing="ij")
    f10 = phi10(vehicle)
    t_vec, states = vectorised(vehicle, roll, radius, f10)
    n = roll.size
    converged = states.fields["converged"]
    print(f"grid: {roll.shape[0]} x {roll.shape[1]} = {n} states, tolerance {TOLERANCE:g}")
    print(f"vectorised: {t_vec * 1e3:.1f} ms  ->  {n / t_vec:,.0f} states/s "
          f"({converged.sum()} converged, max residual "
          f"{np.nanmax(states.fields['residual'][converged]):.2e})")
    count = 400
    t_loop, worst = one_by_one(vehicle, roll, radius, states, count)
    rate_loop = count / t_loop
    print(f"scipy.optimize.root one by one ({count} states): {rate_loop:,.0f} states/s "
          f"(max residual {worst:.2e})")
    print(f"speed-up: {n / t_vec / rate_loop:.0f}x")


if __name__ == "__main__":
    main()
