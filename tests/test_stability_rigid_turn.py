"""`python -m solver modes ... --roll R --tyres rigid`: the no-slip steady turn in the CLI
(issue 26; docs/MODEL.md §14.6). The turn is the vehicle's knife edge (rho = r, no tyre moments,
trails or rolling resistance: the Whipple bicycle of straight running with rigid tyres), its
modes the finite roots of the rigid-tyre pencil (turn_linear.eigenvalues), followed along speed
and named weave, capsize, castering and, with the torques held, speed (the exact zero of free
rolling).

Measured (30-120 km/h): at 0.5 deg of roll the named modes of Grand King are within 2.0e-4 1/s
of straight running's (3.2e-3 at 2 deg: the gap falls as the roll squared) and the speed's root
within 1e-10; without the knife edge (the file's toroidal tyres and rolling resistance) the
castering would be 2.7 1/s away at 60 km/h and the speed's root 1.3e-3. For the benchmark file
the CLI's eigenvalues equal turn_eigenvalues to the printed digits and the sympy reference
(tests/reference/whipple_sympy.py) to 1.6e-6 1/s (15 deg at 6 m/s, 30 deg at 8 m/s)."""

import csv
import io
from pathlib import Path

import numpy as np
import pytest

from solver import load_vehicle
from solver.cli import main
from solver.studies import stability

BENCHMARK = str(Path(__file__).parent / "data" / "whipple_benchmark.yaml")
# tests/reference/whipple_sympy.py (Whipple().steady_turn, .eigenvalues, steer torque held), by
# name; each set also has the exact zero of the speed (|s| < 3e-11 there)
SYMPY = {
    (15.0, 6.0): {"weave": complex(-1.704534641079181, 6.144564563555922),
                  "capsize": 0.12709136058134882, "castering": -15.571461890252952},
    (30.0, 8.0): {"weave": complex(-2.7215038324141223, 9.180827758615237),
                  "capsize": 0.17547352706276545, "castering": -19.096805095391854},
}
EIG_TOL = 2e-5            # 1/s, as tests/test_stability_knife_edge.py (measured 1.6e-6)
PRINTED_TOL = 1e-6        # 1/s: the CSV's 9 significant digits of roots up to 20 1/s


def _run(capsys, argv):
    assert main(argv) == 0
    captured = capsys.readouterr()
    return list(csv.DictReader(io.StringIO(captured.out))), captured.err


def _named(rows):
    """{(speed km/h, mode): [eigenvalues]}, the complex ones with Im >= 0 only."""
    out = {}
    for r in rows:
        s = complex(float(r["real"]), float(r["imag"]))
        if s.imag >= 0:
            out.setdefault((float(r["speed_kmh"]), r["mode"]), []).append(s)
    return out


def test_a_small_roll_tends_to_straight_running(capsys):
    speeds = ["--speed", "30:120:30"]
    straight = _named(_run(capsys, ["modes", "grand_king", *speeds, "--tyres", "rigid"])[0])
    assert {m for _, m in straight} == {"weave", "capsize", "castering"}
    gaps = []
    for roll in ("2", "0.5"):
        rows, err = _run(capsys, ["modes", "grand_king", *speeds, "--roll", roll, "--tyres",
                                  "rigid"])
        assert len(rows) == 4 * 5 and {r["roll_deg"] for r in rows} == {roll}
        turn = _named(rows)
        # free rolling: the exact zero of the family of turns, one per speed
        speed = [turn.pop((kmh, "speed")) for kmh in (30.0, 60.0, 90.0, 120.0)]
        assert max(abs(s[0]) for s in speed) < 1e-8
        assert turn.keys() == straight.keys()
        gaps.append(max(abs(a - b) for key in turn
                        for a, b in zip(sorted(turn[key], key=abs), sorted(straight[key], key=abs),
                                        strict=True)))
    assert gaps[1] < 1e-3 and gaps[1] < gaps[0] / 8, gaps     # measured 3.2e-3, 2.0e-4


@pytest.mark.parametrize("roll, speed", sorted(SYMPY))
def test_the_benchmark_turn_is_the_references(capsys, roll, speed):
    rows, _ = _run(capsys, ["modes", BENCHMARK, "--speed", f"{speed * 3.6:g}", "--roll",
                            f"{roll:g}", "--tyres", "rigid"])
    assert [r["mode"] for r in rows] == ["weave", "weave", "capsize", "castering", "speed"]
    got = np.array([complex(float(r["real"]), float(r["imag"])) for r in rows])
    # the same turn and pencil directly (tests/test_stability_knife_edge.py's path)
    vehicle = load_vehicle(BENCHMARK)
    st = stability.steady_turns(vehicle, roll, np.array([speed]), 90.0, tyres="rigid")
    model = stability.TurnModel.of(vehicle, tyres="rigid")
    x = stability.turn_state(st)
    direct = stability.turn_eigenvalues(model, x, stability.held_inputs(model, x))[0]
    assert max(np.abs(direct - g).min() for g in got) < PRINTED_TOL, (got, direct)
    assert max(np.abs(got - d).min() for d in direct) < PRINTED_TOL, (got, direct)
    want = SYMPY[roll, speed]
    named = _named(rows)
    assert abs(named[speed * 3.6, "weave"][0] - want["weave"]) < EIG_TOL
    for mode in ("capsize", "castering"):
        assert abs(named[speed * 3.6, mode][0] - want[mode]) < EIG_TOL, mode
    assert abs(named[speed * 3.6, "speed"][0]) < 1e-7


def test_held_speed_and_invalid_turns(capsys):
    rows, err = _run(capsys, ["modes", "grand_king", "--speed", "3:63:30", "--roll", "20",
                              "--tyres", "rigid", "--hold", "speed"])
    # 3 km/h at 20 deg is a 0.2 m radius: the solver finds no turn
    assert [(r["speed_kmh"], r["mode"]) for r in rows[:1]] == [("3", "invalid")]
    assert rows[0]["real"] == "" and rows[0]["damping_ratio"] == ""
    assert [r["mode"] for r in rows[1:]] == ["weave", "weave", "capsize", "castering"] * 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "roll 20 deg: no valid steady turn (no_solution" in lines[0]
    for r in rows[1:]:
        s = complex(float(r["real"]), float(r["imag"]))
        assert float(r["damping_ratio"]) == pytest.approx(-s.real / abs(s))


@pytest.mark.parametrize("argv, message", [
    (["--roll", "5", "--tyres", "rigid", "--speed", "0:20:10"],
     "--roll 5 with --speed 0: expected speeds > 0 km/h in a steady turn"),
    (["--roll=-5", "--tyres", "rigid"], "expected a roll >= 0"),
])
def test_bad_rigid_turn_input_is_one_line(capsys, argv, message):
    assert main(["modes", "grand_king", *argv]) == 2
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
    assert captured.out == ""


def test_a_vehicle_with_air_is_one_line(capsys, tmp_path):
    text = Path("config/vehicles/grand_king.yaml").read_text(encoding="utf-8")
    path = tmp_path / "gk_air.yaml"
    path.write_text(text + "\nCxA: 0.4\nb_a: 0.6\nh_a: 0.9\n", encoding="utf-8")
    assert main(["modes", str(path), "--roll", "5", "--tyres", "rigid"]) == 2
    err = [line for line in capsys.readouterr().err.splitlines()
           if not line.startswith("warning:")]
    assert len(err) == 1 and "steady-turn modes of a vehicle with air" in err[0], err
