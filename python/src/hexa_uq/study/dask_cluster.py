"""Flying samples on Dask: a worker plugin carries the FMU archives to each
worker (no shared file system needed) and keeps the worker's `RunnerPool`;
each task flies a chunk of samples there and reduces each flight on the
worker. Imported only by a study that uses a cluster (`cluster.fly` with a
client, `cluster.connect`): importing Dask costs about a second."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import TypeVar, cast

from distributed import Client, LocalCluster, WorkerPlugin, as_completed, get_worker
from distributed.scheduler import KilledWorker

from ..flight import FAILED, Flight, RunSettings, Sample
from .runner_pool import RunnerPool
from .workers import default_workers

T = TypeVar("T")


class FmuPlugin(RunnerPool, WorkerPlugin):
    """A `RunnerPool` on each worker of a cluster (set up when registered)."""

    idempotent = True


def fly_on_worker(
    plugin_name: str, settings: RunSettings, samples: Sequence[Sample], finish: Callable[[Flight], T]
) -> list[T]:
    """The Dask task: fly a chunk of samples with the worker's runner pool and
    reduce each flight there with `finish` (a module-level function: it is pickled)."""
    plugin = cast(FmuPlugin, get_worker().plugins[plugin_name])
    return [finish(flight) for flight in plugin.fly(settings, samples)]


def fly_on_cluster(
    client: Client,
    pool: RunnerPool,
    settings: RunSettings,
    parts: Sequence[Sequence[Sample]],
    finish: Callable[[Flight], T],
) -> Iterator[T]:
    """The chunks `parts` as tasks of the cluster; each flight, reduced by `finish`, as it lands."""
    plugin = FmuPlugin(pool.archives, pool.beside)
    client.register_plugin(plugin, name=plugin.name)
    futures = {client.submit(fly_on_worker, plugin.name, settings, part, finish, pure=False): part for part in parts}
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


def workers_of(client: Client) -> int:
    """Worker processes of the cluster (at least 1)."""
    return max(1, len(client.scheduler_info()["workers"]))
