"""A study from plan to output files: check the settings, start or resume
the directory, fly the missing samples in this process or on Dask (each
saved the moment it lands), then compute and write the statistics."""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from ..analysis.results import StudyResults, assemble
from ..flight import CONTROLLER_MEASURED, CONTROLLER_NOMINAL, Flight, RunSettings, Sample
from ..fmu.archive import FmuArchive, fmu_path
from ..modes.cosim import RECOMMENDED_STEP_S, STABLE_STEP_LIMIT_S, steps_per_output
from ..modes.ensemble import MEASURED_REFUSAL, default_chunk
from ..modes.registry import MODES
from ..output import files as output_files
from ..output.atomic import atomic_write
from .cluster import Landed, fly, is_cluster, landed, landed_here, workers_of
from .design import Design, parameter_names
from .parameters import check_parameters_for_mode
from .ranges import check_samples, descriptions_of
from .store import StudyStore


@dataclass(frozen=True)
class StudyPlan:
    settings: RunSettings
    design: Design
    fmu_dir: Path
    chunk: int | None = None  # samples per task of a chunked mode (None: `chunk_size` decides); not in the plan

    def fmu_files(self) -> dict[str, Path]:
        return {model: fmu_path(model, self.fmu_dir) for model in MODES[self.settings.mode].models}


def check_settings(settings: RunSettings) -> None:
    """Refuse settings that cannot give a meaningful study, with the reason."""
    if settings.mode not in MODES:
        raise ValueError(f"unknown mode {settings.mode!r}; choose one of {', '.join(MODES)}")
    if settings.controller_ambient not in (CONTROLLER_NOMINAL, CONTROLLER_MEASURED):
        raise ValueError(f"--controller-ambient must be {CONTROLLER_NOMINAL} or {CONTROLLER_MEASURED}")
    if settings.mode == "ensemble" and settings.controller_ambient == CONTROLLER_MEASURED:
        raise ValueError(MEASURED_REFUSAL)
    settings.timing.check()
    if settings.mode == "cosim":
        if not (math.isfinite(settings.step_s) and settings.step_s > 0.0):
            raise ValueError(f"--step must be a positive number of seconds, not {settings.step_s}")
        if settings.step_s > STABLE_STEP_LIMIT_S + 1e-12:
            raise ValueError(
                f"refusing --step {settings.step_s} s: the sampled control loop is stable only for exchange "
                f"steps below about {STABLE_STEP_LIMIT_S * 1e3:g} ms (docs/model.md section 7; at 10 ms a yaw "
                f"oscillation grows until the mission fails). Use {RECOMMENDED_STEP_S * 1e3:g} ms or less."
            )
        steps_per_output(settings.step_s, settings.timing)


# The statistics hold every history at once, about three times over (the
# flights, their stack, numpy.percentile's working copy).
HISTORY_COPIES = 3


def physical_memory_bytes() -> int:
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_memory(settings: RunSettings, samples: int, memory_bytes: int | None = None) -> None:
    """Refuse, before flying, a study whose histories cannot fit in this machine's memory."""
    per_sample = settings.timing.outputs * len(settings.signals) * 8
    needed = HISTORY_COPIES * samples * per_sample
    available = memory_bytes if memory_bytes is not None else physical_memory_bytes()
    if needed > available:
        raise ValueError(
            f"refusing {samples} samples: their time histories ({per_sample / 2**20:.1f} MiB each) would need about "
            f"{needed / 2**30:.0f} GiB for the statistics, and this machine has {available / 2**30:.0f} GiB. For the "
            f"spread of the final errors over many samples use `hexa-uq convergence --n {samples}`, which keeps two "
            "numbers per mission."
        )


@dataclass(frozen=True)
class StudyRun:
    directory: Path
    results: StudyResults
    flown: int  # samples flown by this run (the others were on disk)
    elapsed_s: float  # wall time of the flying


def plan_record(plan: StudyPlan, fmus: dict[str, FmuArchive]) -> dict[str, Any]:
    settings = asdict(plan.settings)
    return {
        "settings": settings,
        "design": plan.design.as_json(),
        "fmus": {model: fmu.fingerprint() for model, fmu in fmus.items()},
    }


def run_study(
    plan: StudyPlan,
    directory: Path,
    client_factory: Callable[[], Any],
    *,
    restart: bool = False,
    histories: bool = True,
    say: Callable[[str], None] = print,
) -> StudyRun:
    """Fly what `directory` lacks of `plan` on the client `client_factory()`
    gives (a context manager; a client of None flies in this process), then
    write the outputs. With `histories`, every successful sample's time
    history also goes to `histories.zarr` (and leaves the sample files);
    without, the sample files keep them and no Zarr store is written."""
    check_settings(plan.settings)
    check_memory(plan.settings, len(plan.design.samples))
    files = plan.fmu_files()
    for path in files.values():
        if not path.is_file():
            raise FileNotFoundError(f"{path} not found: build the FMUs with `make fmus` or pass --fmu-dir")
    fmus = {model: FmuArchive(path) for model, path in files.items()}
    check_parameters_for_mode(plan.settings.mode, parameter_names(plan.design.samples))
    check_samples(plan.design.samples, descriptions_of(fmus))
    store = StudyStore(directory, plan.settings.signals)
    notice = store.prepare(plan_record(plan, fmus), restart)
    done = store.finished()
    todo = [s for s in plan.design.samples if s.index not in done]
    say(f"{directory}: {notice}; {len(plan.design.samples) - len(todo)} samples on disk, flying {len(todo)}")
    clock = Stopwatch()
    flown_here: dict[int, Flight] = {}
    if todo:
        with client_factory() as client:
            clock.lap("cluster_start_s")
            flown_here = fly_and_save(client, plan, files, todo, store)
            clock.lap("flying_s")
        clock.lap("cluster_stop_s")
    elapsed = clock.total()
    flights = store.load_all(plan.design.samples, flown_here)
    clock.lap("loading_s")
    offsets = MODES[plan.settings.mode].offsets(fmus)
    extra = {
        "flown_by_last_run": len(todo),
        "last_run_wall_time_s": elapsed,
        "design": plan.design.source,
        "command_bounds": command_bounds(fmus),
    }
    results = assemble(plan.settings, flights, offsets, extra)
    clock.lap("statistics_s")
    # The ensemble is written once, when the last sample is in; then it alone holds the histories.
    units = units_of(fmus, plan.settings.signals)
    write_ensemble = histories and not store.loaded_from_ensemble
    output_files.write(directory, plan.settings, results, units, ensemble=write_ensemble)
    if write_ensemble:
        store.compact(flights)
    clock.lap("writing_s")
    for fmu in fmus.values():
        fmu.close()
    flown = {f.sample.index for f in flights} & {s.index for s in todo}
    worker_s = [f.elapsed_s for f in flights if f.sample.index in flown]
    timings = clock.laps | {"flight_on_worker_mean_s": sum(worker_s) / len(worker_s) if worker_s else 0.0}
    with atomic_write(directory / "timings.json") as f:
        json.dump(timings, f, indent=2)
    return StudyRun(directory, results, len(todo), elapsed)


class Stopwatch:
    """Wall time of consecutive phases."""

    def __init__(self) -> None:
        self._start = self._last = time.perf_counter()
        self.laps: dict[str, float] = {}

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.laps[name] = now - self._last
        self._last = now

    def total(self) -> float:
        return time.perf_counter() - self._start


def chunk_size(settings: RunSettings, samples: int, workers: int, requested: int | None = None) -> int:
    """Samples per task: 1 unless the mode is chunked; then `requested`, or
    the samples spread evenly over the workers within the memory bound of a chunk."""
    if not MODES[settings.mode].chunked:
        return 1
    if requested is not None:
        if requested < 1:
            raise ValueError(f"--chunk must be at least 1, not {requested}")
        return requested
    return max(1, min(default_chunk(settings), math.ceil(samples / workers)))


def fly_and_save(
    client: Any, plan: StudyPlan, files: dict[str, Path], todo: Sequence[Sample], store: StudyStore
) -> dict[int, Flight]:
    """Fly `todo`, saving each sample's file as it lands. Returns the flights
    flown in this process by index (a cluster's come back as their files only)."""
    from tqdm import tqdm

    chunk = chunk_size(plan.settings, len(todo), workers_of(client), plan.chunk)
    finish: Callable[[Flight], Landed] = landed if is_cluster(client) else landed_here
    kept: dict[int, Flight] = {}
    # tqdm shows samples done, rate and ETA on a terminal and stays quiet elsewhere.
    with tqdm(total=len(todo), unit="sample", disable=None, desc="flying") as bar:
        for done in fly(client, files, plan.settings, todo, finish, chunk=chunk):
            store.save_encoded(done.sample.index, done.payload)
            if done.flight is not None:
                kept[done.sample.index] = done.flight
            bar.update()
    return kept


def command_bounds(fmus: dict[str, FmuArchive]) -> dict[str, Any]:
    """Table 2's bounds, from the FMU that runs the controller."""
    fmu = next(f for f in fmus.values() if f.has("T_max[1]"))
    return {
        "T_max_n_m": [fmu.start_real(f"T_max[{i}]") for i in (1, 2, 3)],
        "F_min_n": [fmu.start_real(f"F_min[{i}]") for i in (1, 2, 3)],
        "F_max_n": [fmu.start_real(f"F_max[{i}]") for i in (1, 2, 3)],
    }


def units_of(fmus: dict[str, FmuArchive], signals: Sequence[str]) -> dict[str, str]:
    units = {}
    for name in signals:
        owner = next((f for f in fmus.values() if f.has(name) and f.causality(name) == "output"), None)
        units[name] = owner.unit(name) if owner is not None else "1"
    return units
