"""How many worker processes a study starts on this machine by default."""

from __future__ import annotations

import os


def default_workers() -> int:
    """All cores this process may run on (its CPU affinity, not the machine's count)."""
    return len(os.sched_getaffinity(0))
