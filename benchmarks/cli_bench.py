"""CLI benchmark (not a test): `python -m solver` against the base commit, in one run.

For this tree and for a copy of the base commit (BASE_REF, default the commit before the speed
work of issue 10) it times, as a user would run them (start-up included):
  - `state grand_king --roll 15 --radius 30` (best of 5),
  - this tree's start-up (`import solver.cli`) from source and from bytecode,
  - `map grand_king` on 61 x 60 and on 121 x 120 (best of 3; CSV writing included),
  - a 1000 x 1000 map (1M states): wall time and peak RSS of its largest process (the CLI
    solves a large map in up to 4 processes; skip with LARGE=0),
and prints each figure with its ratio to the base and the mode of the files written. (The bytes
are not compared: main's model defaults changed since the base; tests/test_pipeline_io.py
asserts that the vectorised, chunked writer gives the bytes of the cell rule.)
Targets (issue 10): state <= 0.35 s; 121 x 120 map >= 3x faster; 1M map <= 0.3x the base time
and < 2 GiB peak RSS.
  .venv/bin/python benchmarks/cli_bench.py
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BASE_REF = os.environ.get("BASE_REF", "3d2f3f0")
GRIDS = {"61 x 60": ("0:30:0.5", "5:300:5"), "121 x 120": ("0:30:0.25", "2.5:300:2.5"),
         "1000 x 1000": ("0:29.97:0.03", "0.3:300:0.3")}


def base_tree(folder: Path) -> Path:
    """The solver/ and config/ of BASE_REF, extracted with git archive."""
    archive = subprocess.run(["git", "-C", str(REPO), "archive", BASE_REF, "solver", "config"],
                             check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    return folder


def run(tree: Path, args: list[str]) -> tuple[float, float, float]:
    """(wall s, peak RSS MiB, CPU s) of `python -m solver ARGS` run in `tree`.

    CPU (user + sys, worker processes included) stays comparable on a shared machine."""
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "solver", *args], cwd=tree,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    err = proc.stderr.read().decode()
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{tree}: python -m solver {' '.join(args)} failed: {err}")
    return wall, usage.ru_maxrss / 1024, usage.ru_utime + usage.ru_stime


def best(tree, args, repeats):
    runs = [run(tree, args) for _ in range(repeats)]
    return min(r[0] for r in runs), max(r[1] for r in runs), min(r[2] for r in runs)


def start_up(tmp: Path) -> tuple[float, float]:
    """Wall time of `import solver.cli` (best of 5): the project's modules compiled from source
    at every start, as with PYTHONDONTWRITEBYTECODE=1 (the project's environment) and no
    __pycache__ in the tree (that variable stops Python writing bytecode, not reading it), and
    read from bytecode written beforehand into a scratch PYTHONPYCACHEPREFIX."""
    code = ["-c", "import time; t = time.perf_counter(); import solver.cli; "
            "print(time.perf_counter() - t)"]

    def timed(env):
        return min(float(subprocess.run([sys.executable, *code], cwd=REPO, env=env,
                                        check=True, capture_output=True, text=True).stdout)
                   for _ in range(5))

    source = timed({**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    cached = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    cached["PYTHONPYCACHEPREFIX"] = str(tmp / "pycache")
    timed(cached)                                    # writes the bytecode
    return source, timed(cached)


def main() -> None:
    large = os.environ.get("LARGE", "1") != "0"
    with tempfile.TemporaryDirectory(prefix="cli-bench.") as tmp:
        tmp = Path(tmp)
        (tmp / "base").mkdir()
        trees = {"base": base_tree(tmp / "base"), "this": REPO}
        print(f"CLI benchmark: {os.cpu_count()} cores, base {BASE_REF}, "
              f"{time.strftime('%Y-%m-%dT%H:%MZ', time.gmtime())}")
        print(f"{'figure':34s} {'base':>10s} {'this':>10s} {'ratio':>7s}")

        def show(label, unit, values):
            ratio = values["this"] / values["base"]
            print(f"{label:34s} {values['base']:9.3f}{unit} {values['this']:9.3f}{unit} "
                  f"{ratio:6.2f}x")

        # the same model options for both trees (the base's default geometry was 'thesis')
        options = ["--geometry", "thesis", "--equations", "printed"]
        state = ["state", "grand_king", "--roll", "15", "--radius", "30", *options]
        show("state (wall, best of 5)", "s", {k: best(t, state, 5)[0] for k, t in trees.items()})
        print(f"load average: {' '.join(Path('/proc/loadavg').read_text().split()[:3])}")
        source, cached = start_up(tmp)
        print(f"start-up of this tree, `import solver.cli` (numpy included): {source:.3f} s "
              f"with its modules compiled from source (PYTHONDONTWRITEBYTECODE=1, as here), "
              f"{cached:.3f} s from bytecode")
        for label, (roll, radius) in GRIDS.items():
            if label.startswith("1000") and not large:
                continue
            repeats = 1 if label.startswith("1000") else 3
            figures, outputs = {}, {}
            for name, tree in trees.items():
                out = tmp / f"{name}-{label.replace(' ', '')}.csv"
                figures[name] = best(tree, ["map", "grand_king", "--roll", roll, "--radius",
                                            radius, *options, "--out", str(out)], repeats)
                outputs[name] = out
            show(f"map {label} (wall{', best of 3' if repeats > 1 else ''})", "s",
                 {k: v[0] for k, v in figures.items()})
            show(f"map {label} (CPU)", "s", {k: v[2] for k, v in figures.items()})
            show(f"map {label} (peak RSS, one process)", "M",
                 {k: v[1] for k, v in figures.items()})
            modes = {k: oct(v.stat().st_mode & 0o777) for k, v in outputs.items()}
            print(f"{'':34s} file mode: base {modes['base']}, this {modes['this']}")
            for out in outputs.values():
                out.unlink()


if __name__ == "__main__":
    main()
