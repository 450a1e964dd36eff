"""Where a study's samples fly: in this process, or on a Dask cluster.
Without a client (None, or `InProcess`) the chunks fly here on one
`RunnerPool`, on as many threads as `InProcess.threads` (each thread its own
FMU instance: ctypes releases the GIL during an FMI call, and the FMUs keep
no global state); with a client, `dask_cluster` carries the pool to every
worker. Dask is imported only then (`hexa-uq --help` and an in-process study
never load it). Either way each sample is flown alone from its own start
values, so the results are the same bits.

The rule for the command line (`in_process`): threads in this process
parallelise as well as a LocalCluster's workers on one machine, without its
start and stop (about `CLUSTER_COST_S` of wall time, and about a second of
CPU per worker to import Dask and the package). What a cluster adds is
isolation: a worker that crashes (a fault in a native FMU) is replaced and
its samples are recorded as failed, where in this process the study stops
(and resumes when re-run). A study flies on Dask when that isolation costs
less than `ISOLATION_SHARE` of its flying, when `--scheduler` names a
cluster, or when `--workers N` with N > 1 asks for one; else in this process.
The ensemble always flies here unless asked: its FMU spreads its vehicles
over the cores itself."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from contextlib import AbstractContextManager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from ..flight import Flight, RunSettings, Sample
from ..modes.registry import MODES
from .runner_pool import PLUGIN_PREFIX, RunnerPool, pool_for
from .store import encode

__all__ = [
    "PLUGIN_PREFIX",
    "InProcess",
    "Landed",
    "chunks",
    "connect",
    "fly",
    "in_process",
    "is_cluster",
    "landed",
    "landed_here",
    "workers_of",
]

T = TypeVar("T")

# Wall time a LocalCluster of two workers takes to start and stop on a 2-core
# machine (the scheduler, two worker processes that each import the package
# and Dask), and the CPU time of one closed-loop or co-simulation sample at a
# 0.1 s output interval: the figures of the break-even in `in_process`.
CLUSTER_COST_S = 3.0
SAMPLE_COST_S = 0.06
ISOLATION_SHARE = 0.05


def in_process(mode: str, samples: int, workers: int, scheduler: str | None, workers_given: bool) -> bool:
    """Whether a study of `samples` samples in `mode` flies in this process
    (on `workers` threads) rather than on a cluster (see the module's rule)."""
    if scheduler is not None:
        return False
    if workers <= 1:
        return True
    if workers_given:
        return False
    if MODES[mode].chunked:
        return True
    flying_s = samples * SAMPLE_COST_S / workers
    return ISOLATION_SHARE * flying_s < CLUSTER_COST_S


@dataclass(frozen=True)
class InProcess:
    """No cluster: fly in this process, on `threads` threads (1: one sample
    or chunk after another, in this thread)."""

    threads: int = 1


@dataclass(frozen=True)
class Landed:
    """A flown sample as it comes back from a worker: the flight, already
    encoded for the study's store (compression happens on the workers)."""

    sample: Sample
    status: str
    payload: bytes
    flight: Flight | None = None  # flown in this process: the flight itself, so it need not be read back


def landed(flight: Flight) -> Landed:
    """What a study keeps of a flight flown on a cluster (the default `finish`)."""
    return Landed(flight.sample, flight.status, encode(flight))


def landed_here(flight: Flight) -> Landed:
    """What a study keeps of a flight flown in this process: the encoded file and the flight."""
    return Landed(flight.sample, flight.status, encode(flight), flight)


def is_cluster(client: Any) -> bool:
    """Whether `client` is a Dask client (not None, not `InProcess`)."""
    return client is not None and not isinstance(client, InProcess)


def chunks(samples: Sequence[Sample], size: int) -> list[Sequence[Sample]]:
    """`samples` in consecutive chunks of `size` (the last may be shorter)."""
    if size < 1:
        raise ValueError(f"the chunk size must be at least 1, not {size}")
    return [samples[k : k + size] for k in range(0, len(samples), size)]


def connect(workers: int | None, scheduler: str | None) -> AbstractContextManager[Any]:
    """A Dask client (a context manager) of the cluster at `scheduler`, or of
    a new LocalCluster with `workers` single-threaded worker processes."""
    from .dask_cluster import connect as dask_connect

    return dask_connect(workers, scheduler)


def workers_of(client: Any) -> int:
    """Worker processes of the client's cluster; in this process, its threads (no client: 1)."""
    if client is None:
        return 1
    if isinstance(client, InProcess):
        return max(1, client.threads)
    from .dask_cluster import workers_of as cluster_workers

    return cluster_workers(client)


def fly(
    client: Any,
    fmus: Mapping[str, Path],
    settings: RunSettings,
    samples: Sequence[Sample],
    finish: Callable[[Flight], T],
    *,
    chunk: int = 1,
) -> Iterator[T]:
    """Fly `samples` in chunks of `chunk` on the cluster (in this process if
    `client` is None); yield each flight, reduced by `finish`, as it lands."""
    pool = pool_for(fmus)
    if not is_cluster(client):
        threads = client.threads if isinstance(client, InProcess) else 1
        yield from fly_here(pool, settings, chunks(samples, chunk), finish, threads)
        return
    from .dask_cluster import fly_on_cluster

    yield from fly_on_cluster(client, pool, settings, chunks(samples, chunk), finish)


def fly_here(
    pool: RunnerPool,
    settings: RunSettings,
    parts: Sequence[Sequence[Sample]],
    finish: Callable[[Flight], T],
    threads: int = 1,
) -> Iterator[T]:
    """The chunks flown in this process: one after another, or on `threads`
    threads, each chunk's flights reduced by `finish` on its thread; yielded as they land."""

    def task(part: Sequence[Sample]) -> list[T]:
        return [finish(flight) for flight in pool.fly(settings, part)]

    pool.setup()
    try:
        if threads <= 1 or len(parts) <= 1:
            for part in parts:
                yield from task(part)
            return
        with ThreadPoolExecutor(max_workers=threads, thread_name_prefix="hexa-uq-flight") as executor:
            futures = [executor.submit(task, part) for part in parts]
            try:
                for future in as_completed(futures):
                    yield from future.result()
            finally:
                for future in futures:
                    future.cancel()
    finally:
        pool.teardown()
