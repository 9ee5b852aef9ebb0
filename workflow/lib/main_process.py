"""The Snakemake main process's scheduler wake-ups and its exit.

Snakemake 9.27's scheduler limits how fast jobs start (--max-jobs-per-timespan, default
100/1s, also on a local run) by starting a `threading.Timer` of one timespan at the end of
every scheduling round that left jobs waiting; its only action is to wake the scheduler, and
the round it wakes starts another. While jobs wait for a core these chains multiply (one more
per finished job), and their rounds, which start nothing, cost the default run about 1.6
CPU-s of the 2 cores (measured: 3.5 CPU-s of the main process with 100/1s, 1.9 with the
profile's 1000/10s, the same average ceiling of 100 starts a second).

Timers are not daemon threads, so after the last job the interpreter waits for the last of
them, up to one timespan, before `snakemake` returns. When the run has ended (the `onsuccess`
and `onerror` handlers, workflow/rules/common.smk) the scheduler has returned and nothing is
left to wake, so they are cancelled.
"""

from __future__ import annotations

import threading


def cancel_pending_timers() -> int:
    """Cancel every `threading.Timer` still waiting in this process; returns how many."""
    timers = [t for t in threading.enumerate() if isinstance(t, threading.Timer)]
    for timer in timers:
        timer.cancel()
    return len(timers)
