"""Fuzz benchmark (not a test): the property-based tests of tests/test_solver_fuzz.py in their
`bench` profile (10,000 random physical vehicles and inputs, 300 random batches with
unphysical samples), printing how many examples ran, how long they took and any failure.

    .venv/bin/python benchmarks/solver_fuzz.py [--profile ci|bench]
"""

import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main():
    profile = sys.argv[sys.argv.index("--profile") + 1] if "--profile" in sys.argv else "bench"
    os.environ["SOLVER_FUZZ_PROFILE"] = profile
    os.environ.setdefault("SOLVER_FUZZ_PROGRESS", "500")
    sys.path[:0] = [str(ROOT), str(ROOT / "tests")]
    import test_solver_fuzz as fuzz

    failed = False
    for test in (fuzz.test_every_state_is_converged_or_marked_invalid,
                 fuzz.test_batches_with_unphysical_samples_never_raise):
        start = time.perf_counter()
        try:
            test()
            outcome = "passed"
        except Exception as exc:        # the falsifying example is in the report
            outcome = f"FAILED: {type(exc).__name__}: {exc}"
            failed = True
        print(f"{test.__name__}: {outcome} in {time.perf_counter() - start:.0f} s")
    print(f"profile {profile}: {fuzz.EXAMPLES['states']:,} state examples and "
          f"{fuzz.EXAMPLES['batches']:,} batch examples run (every state converged within "
          f"{fuzz.TOLERANCE:g} or marked invalid with a reason)" if not failed else
          f"profile {profile}: {fuzz.EXAMPLES} examples run, with failures above")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
