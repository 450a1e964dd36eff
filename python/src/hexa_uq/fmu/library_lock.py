"""One FMPy library load at a time in this process.

FMPy's `FMU2Slave`/`FMU3Slave` constructors change the process's working
directory to the FMU's binaries folder while they load its shared library,
then change it back (and do not when the load fails). The working directory
belongs to the process, not the thread: two runners constructed at once on
the study's threads (`study.cluster.InProcess`) can each save the other's
temporary folder as "the" directory to return to, and a removed temporary
folder then leaves the process without a working directory. So every slave
is constructed under one lock, and the directory is put back in any case.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

T = TypeVar("T")

# Process-wide by nature: it guards the process's working directory.
_LOAD = threading.Lock()


def load_serialised(construct: Callable[[], T]) -> T:
    """`construct()` (an FMPy slave constructor) with no other such call at the
    same time, the working directory the same afterwards whatever happens."""
    with _LOAD:
        directory = Path.cwd()
        try:
            return construct()
        finally:
            os.chdir(directory)
