"""The Snakemake main process's exit.

Snakemake 9.27's scheduler limits how fast jobs start (--max-jobs-per-timespan, default
100/1s, also on a local run) by starting a `threading.Timer` of one timespan at the end of
every scheduling round with jobs waiting, whose only action is to wake the scheduler. Timers
are not daemon threads, so after the last job the interpreter waits for the last of them, up to
a second, before `snakemake` returns: about a fifth of a rerun after adding a vehicle. When the
run has succeeded, the scheduler has returned and nothing is left to wake, so the `onsuccess`
handler (workflow/rules/common.smk) cancels them.
"""

from __future__ import annotations

import threading


def cancel_pending_timers() -> int:
    """Cancel every `threading.Timer` still waiting in this process; returns how many."""
    timers = [t for t in threading.enumerate() if isinstance(t, threading.Timer)]
    for timer in timers:
        timer.cancel()
    return len(timers)
