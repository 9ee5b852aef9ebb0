"""Make tests/reference/solver_states.csv (and solver_vehicles.json, the parameters used):
states of the solver before the speed work.

How it was made (the committed file): from a checkout of commit 3d2f3f0 (main before the
solver speed-up), with this repository's venv:

    git worktree add --detach /tmp/base 3d2f3f0
    cd /tmp/base && PYTHONPATH=. .venv/bin/python $REPO/tests/reference/make_solver_reference.py \
        $REPO/tests/reference/solver_states.csv $REPO/tests/reference/solver_vehicles.json

It solves all five vehicles of config/vehicles/ in the three input modes, over a small grid
that includes invalid states (tight radii, large rolls), with four option sets, and writes one
CSV row per state (floats as repr, exact). The vehicles' full parameter sets (tyre defaults
filled in) go to the JSON file, so that a later change of a default (N0) does not change what is
compared. tests/test_solver_reference.py solves the same cases with the current code and
compares.
"""

import csv
import json
import sys

import numpy as np

from solver import load_vehicle, phi10, solve

VEHICLES = ("motorcycle1", "grand_king", "venox", "gtr", "choinori")
OPTIONS = {
    "thesis": dict(geometry="thesis"),
    "exact": dict(geometry="exact"),
    "appendix": dict(geometry="thesis", equations="appendix"),
    "exact_bank10": dict(geometry="exact", bank_deg=10.0),
}
CASES = {
    "roll_radius": dict(roll_deg=np.array([0.0, 8.0, 21.0, 33.0])[:, None],
                        radius_m=np.array([4.0, 10.0, 45.0, 250.0])[None, :]),
    "roll_steer": dict(roll_deg=np.array([5.0, 15.0, 27.0])[:, None],
                       steer_deg=np.array([0.4, -1.5])[None, :]),
    "speed_radius": dict(speed_kmh=np.array([15.0, 60.0, 110.0])[:, None],
                         radius_m=np.array([12.0, 80.0])[None, :]),
}
FIELDS = ("roll_deg", "radius_m", "speed_kmh", "steer_deg", "kinematic_steer_deg",
          "front_camber_deg", "pitch_deg", "slip_front_deg", "slip_rear_deg", "steering_ratio",
          "steering_torque", "tau_gravity", "tau_centripetal", "tau_normal", "tau_lateral",
          "tau_longitudinal", "tau_tyre_moment", "tau_gyroscopic", "N_f", "N_r", "F_f", "F_r",
          "S_r", "residual", "converged", "valid", "invalid_reason", "region")


def rows():
    for vid in VEHICLES:
        vehicle = load_vehicle(vid)
        for label, options in OPTIONS.items():
            f10 = phi10(vehicle, **options)
            yield {"vehicle": vid, "options": label, "case": "phi10", "index": 0,
                   "phi10_deg": repr(f10)}
            for case, inputs in CASES.items():
                states = solve(vehicle, **inputs, **options)
                for i in range(states.fields["valid"].size):
                    row = {"vehicle": vid, "options": label, "case": case, "index": i}
                    for key in FIELDS:
                        value = states.fields[key][i]
                        value = value.item() if hasattr(value, "item") else value
                        row[key] = value if isinstance(value, str) else repr(value)
                    yield row


def main(path, vehicles_path):
    params = {vid: load_vehicle(vid).params for vid in VEHICLES}
    with open(vehicles_path, "w", encoding="utf-8") as handle:
        json.dump(params, handle, indent=1, sort_keys=True)
        handle.write("\n")
    header = ("vehicle", "options", "case", "index", "phi10_deg", *FIELDS)
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=header, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows())


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
