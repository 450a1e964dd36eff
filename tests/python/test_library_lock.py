"""FMPy's slave constructors change the process's working directory while
they load a library: `load_serialised` runs one at a time and always puts
the directory back (the study constructs runners on several threads)."""

from __future__ import annotations

import os
import threading
import time
from pathlib import Path

import pytest

from hexa_uq.fmu.fmi2 import Fmu
from hexa_uq.fmu.library_lock import load_serialised


def test_the_directory_comes_back_when_the_load_fails_after_changing_it(tmp_path: Path) -> None:
    before = Path.cwd()

    def failing_load() -> None:
        os.chdir(tmp_path)  # as FMPy does before cdll.LoadLibrary, which then raises
        raise OSError("cannot load")

    with pytest.raises(OSError, match="cannot load"):
        load_serialised(failing_load)
    assert Path.cwd() == before


def test_two_threads_never_load_at_once() -> None:
    inside = 0
    most = 0
    guard = threading.Lock()

    def load() -> None:
        nonlocal inside, most
        with guard:
            inside += 1
            most = max(most, inside)
        time.sleep(0.02)  # a load long enough for the other thread to arrive
        with guard:
            inside -= 1

    threads = [threading.Thread(target=load_serialised, args=(load,)) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert most == 1


def test_instances_made_on_threads_leave_the_working_directory_where_it_was() -> None:
    before = Path.cwd()
    made: list[Fmu] = []

    def make() -> None:
        for _ in range(5):
            made.append(Fmu("HexaAirship", "lock-test").instantiate())

    threads = [threading.Thread(target=make) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert Path.cwd() == before and len(made) == 15
    for fmu in made:
        fmu.slave.freeInstance()
