"""Flying samples on Dask. A worker plugin carries the FMU archives to each
worker (no shared file system needed), extracts them once there, and keeps a
pool of runners per run settings that fly one task after another: a sample,
or for a chunked mode (the ensemble) a chunk of samples. Without a client
the same plugin flies the chunks in this process."""

from __future__ import annotations

import hashlib
import logging
import queue
import shutil
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar, cast

from distributed import Client, LocalCluster, WorkerPlugin, as_completed, get_worker
from distributed.scheduler import KilledWorker

from ..flight import FAILED, Flight, RunSettings, Sample
from ..fmu.archive import FmuArchive
from ..modes.mode import SampleRunner
from ..modes.registry import MODES, fly_chunk
from .store import encode
from .workers import default_workers

PLUGIN_PREFIX = "hexa-uq-fmus-"
T = TypeVar("T")


class FmuPlugin(WorkerPlugin):
    """The FMU archives (bytes, by model identifier) on a worker, and the
    runners that fly on them. A worker thread borrows a runner for one sample."""

    idempotent = True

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
        """FMU archives extracted and runners built on this worker (reuse shows as small numbers)."""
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


@dataclass(frozen=True)
class Landed:
    """A flown sample as it comes back from a worker: the flight, already
    encoded for the study's store (compression happens on the workers)."""

    sample: Sample
    status: str
    payload: bytes


def landed(flight: Flight) -> Landed:
    """What a study keeps of a flight (the default `finish`)."""
    return Landed(flight.sample, flight.status, encode(flight))


def fly_on_worker(
    plugin_name: str, settings: RunSettings, samples: Sequence[Sample], finish: Callable[[Flight], T]
) -> list[T]:
    """The Dask task: fly a chunk of samples with the worker's runner pool and
    reduce each flight there with `finish` (a module-level function: it is pickled)."""
    plugin = cast(FmuPlugin, get_worker().plugins[plugin_name])
    return [finish(flight) for flight in plugin.fly(settings, samples)]


def chunks(samples: Sequence[Sample], size: int) -> list[Sequence[Sample]]:
    """`samples` in consecutive chunks of `size` (the last may be shorter)."""
    if size < 1:
        raise ValueError(f"the chunk size must be at least 1, not {size}")
    return [samples[k : k + size] for k in range(0, len(samples), size)]


@contextmanager
def connect(workers: int | None, scheduler: str | None) -> Iterator[Client]:
    """A client of the cluster at `scheduler`, or of a new LocalCluster with
    `workers` single-threaded worker processes."""
    if scheduler is not None:
        with Client(scheduler) as client:
            yield client
        return
    with (
        LocalCluster(
            n_workers=workers or default_workers(),
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            # The scheduler's HTTP server starts even without a dashboard; a
            # free port keeps two studies (or another Dask user) from clashing on 8787.
            dashboard_address="127.0.0.1:0",
            silence_logs=logging.ERROR,
        ) as cluster,
        Client(cluster) as client,
    ):
        yield client


def plugin_for(fmus: Mapping[str, Path]) -> FmuPlugin:
    directories = {path.parent for path in fmus.values()}
    beside = {p.name: p.read_bytes() for d in directories for p in [d / "connections.json"] if p.exists()}
    return FmuPlugin({model: path.read_bytes() for model, path in fmus.items()}, beside)


def fly(
    client: Client | None,
    fmus: Mapping[str, Path],
    settings: RunSettings,
    samples: Sequence[Sample],
    finish: Callable[[Flight], T],
    *,
    chunk: int = 1,
) -> Iterator[T]:
    """Fly `samples` in chunks of `chunk` on the cluster (in this process if
    `client` is None); yield each flight, reduced by `finish`, as it lands."""
    plugin = plugin_for(fmus)
    if client is None:
        yield from fly_here(plugin, settings, chunks(samples, chunk), finish)
        return
    client.register_plugin(plugin, name=plugin.name)
    futures = {
        client.submit(fly_on_worker, plugin.name, settings, part, finish, pure=False): part
        for part in chunks(samples, chunk)
    }
    for future in as_completed(futures):
        try:
            done: list[T] = future.result()
        except KilledWorker as e:
            lost = [Flight(s, FAILED, f"every worker that flew this sample died ({e})") for s in futures[future]]
            for flight in lost:
                flight.flown_at_s = time.time()
            done = [finish(flight) for flight in lost]
        future.release()
        yield from done


def fly_here(
    plugin: FmuPlugin, settings: RunSettings, parts: Sequence[Sequence[Sample]], finish: Callable[[Flight], T]
) -> Iterator[T]:
    """The chunks flown one after another in this process (the ensemble FMU
    spreads each over the cores itself)."""
    plugin.setup()
    try:
        for part in parts:
            yield from (finish(flight) for flight in plugin.fly(settings, part))
    finally:
        plugin.teardown()
