"""A process-wide allocator setting for the programs that solve big batches (the CLI, the jobs).

Called by an entry point, never on import: it changes the whole process's malloc, which is the
program's choice, not a library's.
"""

from __future__ import annotations

import os

HEAP_TRIM_BYTES = 64 << 20      # freed heap glibc may keep instead of returning it at once
HEAP_MMAP_BYTES = 16 << 20      # arrays below this come from the heap, not from fresh mmaps


def keep_freed_heap():
    """Let glibc keep freed heap memory for the next iteration's arrays.

    Every residual evaluation allocates and frees a few hundred temporary arrays of the batch's
    length. By default glibc hands the top of the heap back to the system once 128 kB are free
    (and gives arrays of 128 kB or more their own mmap), so the next evaluation page-faults the
    same memory in again: about 40 % of an evaluation of 3,660 states was spent so. Raising
    both thresholds (process-wide, glibc only, and not where the user set them through the
    MALLOC_*_ variables) lets up to HEAP_TRIM_BYTES of free memory stay at the top of the heap
    (free memory below it is kept or not as glibc's fragmentation decides, as before); the
    results do not change, only where the memory comes from.
    """
    if any(os.environ.get(k) for k in ("MALLOC_TRIM_THRESHOLD_", "MALLOC_MMAP_THRESHOLD_",
                                       "MALLOC_TOP_PAD_")):
        return
    try:
        if not os.confstr("CS_GNU_LIBC_VERSION"):
            return
        import ctypes
        mallopt = ctypes.CDLL(None).mallopt
    except (AttributeError, OSError, ValueError):      # not glibc
        return
    M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3          # <malloc.h>
    mallopt(M_MMAP_THRESHOLD, HEAP_MMAP_BYTES)
    mallopt(M_TRIM_THRESHOLD, HEAP_TRIM_BYTES)
