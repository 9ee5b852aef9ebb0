"""Mutation benchmark (issue 15): does the suite catch each small wrong change to the solver?

Applies each mutation below, one at a time, to a temporary copy of the repository (the files
git tracks), runs the fast test subset that should catch it (never the phi10 = 24.4 pin,
which is deselected), and prints a table: mutation | caught by | result.

    .venv/bin/python benchmarks/mutations.py            # all mutations
    .venv/bin/python benchmarks/mutations.py -k cli     # those whose name contains "cli"

Exit status 1 when a mutation survives or no longer applies (the source moved on).
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PIN = "tests/test_solver_options.py::test_default_nominal_load_is_the_grand_king_calibration"
TRUTH = "tests/test_solver_truth.py"


@dataclass(frozen=True)
class Mutation:
    name: str
    path: str
    old: str
    new: str
    tests: tuple            # pytest arguments: files, node ids or -k expressions
    origin: str             # "listed" (issue 15's uncaught list), "pin" (caught only by the pin)


MUTATIONS = (
    # the uncaught mutations issue 15 lists
    Mutation("xi: the two slips swapped", "solver/states.py",
             "np.sin(Delta + lam_f - lam_r) / (np.cos(Delta + lam_f) * np.tan(Delta))",
             "np.sin(Delta + lam_r - lam_f) / (np.cos(Delta + lam_r) * np.tan(Delta))",
             (TRUTH, "-k", "steering_ratio or region"), "listed"),
    Mutation("regions III <-> I'' swapped", "solver/states.py",
             """labels[inside & (delta <= 0) & (tau > 0)] = "III"
    labels[inside & (delta <= 0) & (tau <= 0)] = "I''\"""",
             """labels[inside & (delta <= 0) & (tau > 0)] = "I''"
    labels[inside & (delta <= 0) & (tau <= 0)] = "III\"""",
             (TRUTH, "-k", "region"), "listed"),
    Mutation("regions I <-> II swapped", "solver/states.py",
             """labels[positive & (xi >= 1) & (tau < 0)] = "I"
    labels[positive & (xi >= 1) & (tau >= 0)] = "II\"""",
             """labels[positive & (xi >= 1) & (tau < 0)] = "II"
    labels[positive & (xi >= 1) & (tau >= 0)] = "I\"""",
             (TRUTH, "-k", "region"), "listed"),
    Mutation("phi10 cut ignored", "solver/states.py",
             "inside = valid & (roll_deg <= phi10_deg + 1e-9)", "inside = valid",
             (TRUTH, "-k", "region"), "listed"),
    Mutation("appendix front camber back to beta", "solver/kernel/newton.py",
             'camber_f = phi if options.equations == "appendix" else geom.beta',
             "camber_f = geom.beta", (TRUTH, "-k", "appendix"), "listed"),
    Mutation("wheel lift checked on the front wheel only", "solver/states.py",
             '("wheel_lift", ~((st["N_f"] < 0) & (st["N_r"] < 0))),',
             '("wheel_lift", ~(st["N_f"] < 0)),', (TRUTH, "-k", "invalid_reason"), "listed"),
    Mutation("tyre-saturation flag disabled", "solver/states.py",
             "return flags[0] | flags[1]", "return flags[0] & False",
             (TRUTH, "-k", "saturation"), "listed"),
    Mutation("cli state ignores --bank", "solver/cli.py",
             "speed_kmh=args.speed, bank_deg=args.bank,", "speed_kmh=args.speed, bank_deg=0.0,",
             (TRUTH, "-k", "cli_state"), "listed"),
    Mutation("cli map ignores --geometry", "solver/cli.py",
             'options = {"bank_deg": args.bank, "geometry": args.geometry,',
             'options = {"bank_deg": args.bank, "geometry": "exact",',
             (TRUTH, "-k", "cli_map"), "listed"),
    Mutation("gravity +1 %", "solver/kernel/equilibrium.py", "G = 9.81", "G = 9.81 * 1.01",
             (TRUTH, "-k", "point_mass"), "listed"),
    Mutation("appendix tyre-moment sign not flipped", "solver/kernel/equilibrium.py",
             '"tyre_moment": -tyre_moment if flip_tyre_moment else tyre_moment,',
             '"tyre_moment": tyre_moment,',
             ("tests/test_solver_options.py", "-k", "tyre_moment"), "listed"),
    Mutation("parallel-axis term halved", "solver/vehicle/bodies.py",
             "return mass * (d @ d * np.eye(3) - np.outer(d, d))",
             "return 0.5 * mass * (d @ d * np.eye(3) - np.outer(d, d))",
             (TRUTH, "-k", "parallel_axis"), "listed"),
    Mutation("speed beyond grip: slip limits not checked", "solver/states.py",
             '("slip_rear", np.abs(st["lam_r"]) > c["tyre_r"]["lambda_max"]),',
             '("slip_rear", np.abs(st["lam_r"]) > 10 * c["tyre_r"]["lambda_max"]),',
             (TRUTH, "-k", "invalid_reason or beyond_grip or slip_limit"), "listed"),
    Mutation("cli state ignores --equations", "solver/cli.py",
             "speed_kmh=args.speed, bank_deg=args.bank, geometry=args.geometry,\n"
             "                   equations=args.equations)",
             "speed_kmh=args.speed, bank_deg=args.bank, geometry=args.geometry,\n"
             "                   equations=\"printed\")", (TRUTH, "-k", "cli_state"), "listed"),
    # six tyre mutations that issue 15 found caught only by the phi10 = 24.4 pin
    Mutation("tyre: d5 dropped from the cornering stiffness", "solver/kernel/tyre.py",
             'C_l = C_l0 / (1 + tyre["d5"] * gamma**2)', "C_l = C_l0",
             (TRUTH, "-k", "tyre_forces or appendix_feeds"), "pin"),
    Mutation("tyre: d7 dropped from the peak", "solver/kernel/tyre.py",
             'return tyre["d4"] * Fz / (1 + tyre["d7"] * gamma**2)', 'return tyre["d4"] * Fz',
             (TRUTH, "-k", "tyre_forces or appendix_feeds"), "pin"),
    Mutation("tyre: camber force S_V dropped (d6)", "solver/kernel/tyre.py",
             'S_V = tyre["d6"] * Fz * gamma * D / D0', "S_V = 0.0 * Fz * gamma",
             (TRUTH, "-k", "tyre_forces or appendix_feeds"), "pin"),
    Mutation("tyre: camber shift dropped from alpha_eq", "solver/kernel/tyre.py",
             "alpha_eq = (D0_slip / D) * (alpha + camber_shift) - camber_shift",
             "alpha_eq = (D0_slip / D) * alpha",
             (TRUTH, "-k", "tyre_forces or appendix_feeds"), "pin"),
    Mutation("tyre: D0 / D inverted in alpha_eq", "solver/kernel/tyre.py",
             "alpha_eq = (D0_slip / D) * (alpha + camber_shift) - camber_shift",
             "alpha_eq = (D / D0_slip) * (alpha + camber_shift) - camber_shift",
             (TRUTH, "-k", "tyre_forces or appendix_feeds"), "pin"),
    Mutation("tyre: load sensitivity d2 dropped", "solver/kernel/tyre.py",
             'tyre["d2"] * (Fz - tyre["N0"])', '0.0 * (Fz - tyre["N0"])',
             (TRUTH, "-k", "tyre_forces or appendix_feeds"), "pin"),
)


def copy_repo(dest: Path):
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                           check=True).stdout.decode().split("\0")
    for name in filter(None, files):
        src = ROOT / name
        if src.is_file():
            target = dest / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, target)


def run(mutation: Mutation, tree: Path, timeout: float):
    path = tree / mutation.path
    original = path.read_text(encoding="utf-8")
    if original.count(mutation.old) != 1:
        return "-", "NOT APPLIED (source changed)", 0.0
    path.write_text(original.replace(mutation.old, mutation.new), encoding="utf-8")
    start = time.perf_counter()
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "pytest", "-x", "-q", "-rf", "-p", "no:cacheprovider",
             "--deselect", PIN, *mutation.tests], cwd=tree, capture_output=True, text=True,
            timeout=timeout)
        out = proc.stdout
        failed = re.findall(r"^FAILED (\S+)", out, flags=re.M)
        if proc.returncode == 0:
            return "-", "SURVIVED", time.perf_counter() - start
        if failed:
            return failed[0].split(" - ")[0], "caught", time.perf_counter() - start
        tail = (out.strip().splitlines() or ["?"])[-1]
        return f"(pytest rc {proc.returncode}: {tail[:60]})", "caught", time.perf_counter() - start
    except subprocess.TimeoutExpired:
        return "-", f"TIMEOUT ({timeout:g} s)", time.perf_counter() - start
    finally:
        path.write_text(original, encoding="utf-8")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-k", default="", help="only mutations whose name contains this")
    parser.add_argument("--timeout", type=float, default=900.0, help="seconds per mutation")
    args = parser.parse_args(argv)
    chosen = [m for m in MUTATIONS if args.k.lower() in m.name.lower()]
    rows = []
    with tempfile.TemporaryDirectory(prefix="mutations-") as tmp:
        tree = Path(tmp)
        copy_repo(tree)
        baseline = subprocess.run([sys.executable, "-c", "import solver; print(solver.__file__)"],
                                  cwd=tree, capture_output=True, text=True).stdout.strip()
        if not baseline.startswith(str(tree)):
            sys.exit(f"the copy does not import its own solver/ ({baseline})")
        for m in chosen:
            caught_by, result, seconds = run(m, tree, args.timeout)
            rows.append((m.name, m.origin, caught_by, result, seconds))
            print(f"{result:>9}  {m.name}  ({seconds:.0f} s)", file=sys.stderr, flush=True)
    header = ("mutation", "origin", "caught by", "result", "s")
    table = [header] + [(n, o, c, r, f"{t:.0f}") for n, o, c, r, t in rows]
    widths = [max(len(row[i]) for row in table) for i in range(len(header))]
    for i, row in enumerate(table):
        print("| " + " | ".join(v.ljust(w) for v, w in zip(row, widths, strict=True)) + " |")
        if i == 0:
            print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
    caught = sum(r[3] == "caught" for r in rows)
    print(f"\n{caught} of {len(rows)} mutations caught (the phi10 = 24.4 pin deselected)")
    return 0 if caught == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
