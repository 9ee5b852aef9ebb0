"""Calibration figures (issue 13): recovery of N0 and C_phi_f, interval width against the
number of points, and the run time of a 50-point, 5-parameter calibration. Prints them.

    .venv/bin/python benchmarks/calibration_bench.py

Truth: Grand King with N0_f = N0_r = 250 N and C_phi_f = 0.05 (the file's values are the
project defaults); synthetic points on circles of 20 and 50 m at 0.05-0.4 g, noise (1 sigma)
roll 0.3 deg, steer 0.05 deg, torque 0.5 N m (solver.studies.measure.synthetic.DEFAULT_NOISE).
"""

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver import load_vehicle  # noqa: E402
from solver.studies.fitting import DEFAULT_PARAMETERS, calibrate  # noqa: E402
from solver.studies.measure.files import Measurement  # noqa: E402
from solver.studies.measure.synthetic import DEFAULT_NOISE, synthetic_points  # noqa: E402

TRUE = {"N0": 250.0, "C_phi_f": 0.05}
FIT = {"N0": (20.0, 2000.0), "C_phi_f": (0.0, 0.2)}


def circles(vehicle, n, seed):
    radius = np.tile([20.0, 50.0], n // 2 + 1)[:n]
    speed = 3.6 * np.sqrt(np.linspace(0.05, 0.4, n) * 9.81 * radius)
    cols = synthetic_points(vehicle, speed, radius, seed=seed)
    return Measurement("<synthetic>", "grand_king", "synthetic", ("speed_kmh", "radius_m"),
                       cols, ("roll_deg", "steer_deg", "steering_torque_Nm"))


def main():
    gk = load_vehicle("grand_king")
    truth = gk.with_params(N0_f=TRUE["N0"], N0_r=TRUE["N0"], C_phi_f=TRUE["C_phi_f"])
    print(f"noise (1 sigma): {DEFAULT_NOISE}; start: N0 = {gk['N0_f']}, C_phi_f = "
          f"{gk['C_phi_f']}")
    print("points | parameter | true | fitted | 95 % interval | inside | corr | seconds")
    for n in (10, 20, 40, 80, 160):
        m = circles(truth, n, seed=0)
        t0 = time.perf_counter()
        fit = calibrate(gk, [m], FIT)
        dt = time.perf_counter() - t0
        for r in fit.records():
            true = TRUE[r["parameter"]]
            print(f"{m.n_points:6d} | {r['parameter']:9s} | {true:g} | {r['value']:.4g} | "
                  f"[{r['ci95_low']:.4g}, {r['ci95_high']:.4g}] | "
                  f"{r['ci95_low'] < true < r['ci95_high']} | {fit.correlation[0, 1]:+.3f} | "
                  f"{dt:.2f}")
    for n in (10, 40):
        hits, draws = np.zeros(2), 30
        for seed in range(draws):
            fit = calibrate(gk, [circles(truth, n, seed)], FIT)
            hits += [r["ci95_low"] < TRUE[r["parameter"]] < r["ci95_high"]
                     for r in fit.records()]
        print(f"coverage of the 95 % intervals over {draws} noise draws, {n} points: "
              f"N0 {hits[0] / draws:.2f}, C_phi_f {hits[1] / draws:.2f}")
    m = circles(truth, 50, seed=1)
    import solver.studies.fitting as fitting
    solves = []
    real = fitting.predict
    fitting.predict = lambda *a, **k: (solves.append(1), real(*a, **k))[1]
    times = []
    for _ in range(3):
        solves.clear()
        t0 = time.perf_counter()
        fit = calibrate(gk, [m], DEFAULT_PARAMETERS)
        times.append(time.perf_counter() - t0)
    print(f"50 points x 3 outputs, 5 parameters ({', '.join(DEFAULT_PARAMETERS)}): "
          f"{min(times):.2f} s best of 3 (all: {', '.join(f'{t:.2f}' for t in times)}), "
          f"{len(solves)} vectorised solves of 50 points each; warnings: {fit.warnings}")


if __name__ == "__main__":
    main()
