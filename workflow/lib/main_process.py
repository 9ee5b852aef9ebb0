"""The Snakemake main process's exit.

Snakemake 9.27's scheduler limits how fast jobs start (--max-jobs-per-timespan, default
100/1s, also on a local run) by starting a `threading.Timer` of one timespan at the end of
every scheduling round that left jobs waiting; its only action is to wake the scheduler.
Timers are not daemon threads, so after the last job the interpreter waits for the last of
them, up to a second, before `snakemake` returns: a fifth of the rerun after adding a vehicle.
When the run has ended (the `onsuccess` and `onerror` handlers, workflow/rules/common.smk;
`onerror` also runs after Ctrl-C) the scheduler has returned and nothing is left to wake, so
its timers are cancelled.

Left as it is: the round a timer wakes starts another timer, so while jobs wait for a core the
wake-ups multiply (one chain more per finished job) and their rounds, which start nothing, cost
the default run about 1.6 CPU-s (3.5 CPU-s of the main process; 1.9 with a 1000/10s limit).
A longer timespan in the default profile would also reach the Snakemake that a cluster
executor spawns for each job, which loads the same profile but runs no hooks, and would then
wait that long before every cluster job exits.
"""

from __future__ import annotations

import threading

# the scheduler method that starts the timers (in its lambda's __qualname__; sic)
SCHEDULER_WAKE_UP = "JobScheduler._schedule_reevalutation.<locals>."


def cancel_pending_timers() -> int:
    """Cancel the scheduler's wake-up timers still waiting in this process (no other timer);
    returns how many."""
    timers = [t for t in threading.enumerate() if isinstance(t, threading.Timer)
              and SCHEDULER_WAKE_UP in getattr(t.function, "__qualname__", "")]
    for timer in timers:
        timer.cancel()
    return len(timers)
