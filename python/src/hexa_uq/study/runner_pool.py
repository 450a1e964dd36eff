"""The FMU archives of a study and the runners that fly on them, wherever
the flying happens: in this process, or on a Dask worker (`dask_cluster`
wraps this pool in a worker plugin). Knows nothing of Dask, so a study that
flies in this process never imports it."""

from __future__ import annotations

import hashlib
import queue
import shutil
import tempfile
import threading
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..flight import FAILED, Flight, RunSettings, Sample
from ..fmu.archive import FmuArchive
from ..modes.mode import SampleRunner
from ..modes.registry import MODES, fly_chunk

PLUGIN_PREFIX = "hexa-uq-fmus-"


class RunnerPool:
    """The FMU archives (bytes, by model identifier), extracted once by
    `setup`, and the runners that fly on them. A thread borrows a runner for
    one task: a sample, or a chunk of samples of a chunked mode."""

    def __init__(self, archives: Mapping[str, bytes], beside: Mapping[str, bytes]) -> None:
        self.archives = dict(archives)
        # Files that live beside the FMUs (the pair's connections.json).
        self.beside = dict(beside)
        digest = hashlib.sha256()
        for name, content in sorted(self.archives.items()) + sorted(self.beside.items()):
            digest.update(name.encode() + content)
        self.name = PLUGIN_PREFIX + digest.hexdigest()[:16]

    def setup(self, worker: Any = None) -> None:
        self._directory = tempfile.mkdtemp(prefix="hexa-uq-worker-")
        for name, content in self.beside.items():
            (Path(self._directory) / name).write_bytes(content)
        self._fmus: dict[str, FmuArchive] = {}
        for model, content in self.archives.items():
            path = Path(self._directory) / f"{model}.fmu"
            path.write_bytes(content)
            self._fmus[model] = FmuArchive(path)
        self._idle: dict[RunSettings, queue.SimpleQueue[SampleRunner]] = {}
        self._lock = threading.Lock()
        self._all: list[SampleRunner] = []

    def _borrow(self, settings: RunSettings) -> SampleRunner:
        with self._lock:
            idle = self._idle.setdefault(settings, queue.SimpleQueue())
        try:
            return idle.get_nowait()
        except queue.Empty:
            runner = MODES[settings.mode].runner(self._fmus, settings)
            with self._lock:
                self._all.append(runner)
            return runner

    def counts(self) -> dict[str, int]:
        """FMU archives extracted and runners built here (reuse shows as small numbers)."""
        return {"archives": len(self._fmus), "runners": len(self._all)}

    def fly(self, settings: RunSettings, samples: Sequence[Sample]) -> list[Flight]:
        """Fly a chunk of samples (one, unless the mode is chunked) on a borrowed runner."""
        runner = self._borrow(settings)
        started = time.perf_counter()
        try:
            flights = fly_chunk(runner, samples)
        except Exception as e:  # a bug here must not end the study: record it
            flights = [Flight(sample, FAILED, f"{type(e).__name__}: {e}") for sample in samples]
        finally:
            self._idle[settings].put(runner)
        share = (time.perf_counter() - started) / max(1, len(samples))
        landed_at = time.time()
        for flight in flights:
            flight.elapsed_s, flight.flown_at_s = share, landed_at
        return flights

    def teardown(self, worker: Any = None) -> None:
        for runner in self._all:
            runner.close()
        for fmu in self._fmus.values():
            fmu.close()
        shutil.rmtree(self._directory, ignore_errors=True)


def pool_for(fmus: Mapping[str, Path]) -> RunnerPool:
    """The pool of the FMU files `fmus` (by model identifier) and what lies beside them."""
    directories = {path.parent for path in fmus.values()}
    beside = {p.name: p.read_bytes() for d in directories for p in [d / "connections.json"] if p.exists()}
    return RunnerPool({model: path.read_bytes() for model, path in fmus.items()}, beside)
