"""`python -m solver modes`: straight-running eigenvalues against speed as CSV on stdout."""

import csv
import io
from pathlib import Path

import pytest

from solver.cli import main

BENCHMARK = str(Path(__file__).parent / "data" / "whipple_benchmark.yaml")
COLUMNS = ["speed_kmh", "roll_deg", "mode", "real", "imag", "frequency_hz", "damping_ratio"]


def _rows(capsys, argv):
    assert main(argv) == 0
    return list(csv.DictReader(io.StringIO(capsys.readouterr().out)))


def test_one_row_per_eigenvalue_and_speed(capsys):
    rows = _rows(capsys, ["modes", "grand_king", "--speed", "20:140:60"])
    assert list(rows[0]) == COLUMNS
    assert [float(r["speed_kmh"]) for r in rows] == [20.0] * 8 + [80.0] * 8 + [140.0] * 8
    assert {r["roll_deg"] for r in rows} == {"0"}
    assert {r["mode"] for r in rows} >= {"weave", "wobble", "capsize"}
    for r in rows:
        s = complex(float(r["real"]), float(r["imag"]))
        assert float(r["frequency_hz"]) == pytest.approx(abs(s.imag) / 6.283185307179586)
        assert float(r["damping_ratio"]) == pytest.approx(-s.real / abs(s))


def test_rigid_tyres_give_the_benchmark(capsys):
    rows = _rows(capsys, ["modes", BENCHMARK, "--speed", "18", "--tyres", "rigid"])
    weave = [complex(float(r["real"]), float(r["imag"])) for r in rows if r["mode"] == "weave"]
    # Meijaard et al. (2007), Table 2 at v = 5 m/s = 18 km/h
    assert max(w.imag for w in weave) == pytest.approx(4.46486771378823, abs=1e-6)
    assert len(rows) == 4


@pytest.mark.parametrize("argv, message", [
    (["--speed", "0:20:10"], "--speed 0: expected speeds > 0 km/h with --tyres elastic"),
    (["--tyres", "soft"], "invalid choice: 'soft'"),
])
def test_bad_input_is_one_line(capsys, argv, message):
    assert main(["modes", "grand_king", *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
