"""A study's directory: its plan, and one file per flown sample, each written
atomically (temporary file + rename) the moment the sample completes, so an
interrupted study loses nothing and a re-run flies only what is missing.

    DIR/study.json        the plan: settings, design, FMU fingerprints
    DIR/runs/00000042.npz sample 42: ambient, status, message, time history
    DIR/histories.zarr    the ensemble, written once every sample is in (if asked for)

Once the ensemble holds the histories, `compact` drops them from the sample
files (which then only say "in the ensemble"), so a finished study keeps one
copy of its data.
"""

from __future__ import annotations

import io
import json
import shutil
from collections.abc import Mapping, Sequence
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..flight import Ambient, Flight, Sample
from ..output.atomic import atomic_write

PLAN_FILE = "study.json"
ENSEMBLE = "histories.zarr"


@cache
def _codec() -> Any:
    """Blosc (zstd, byte shuffle): lossless and fast; the shuffle lines up the
    bytes of neighbouring values. numcodecs is imported on first use (not by `hexa-uq --help`)."""
    from numcodecs import Blosc

    return Blosc(cname="zstd", clevel=3, shuffle=Blosc.SHUFFLE)


RUNS_DIR = "runs"


def same_sample(a: Sample, b: Sample) -> bool:
    """Equal index, ambient and parameters (a NaN from a samples file equals itself)."""
    values = [[x.ambient.temperature_k, x.ambient.pressure_pa, *(v for _, v in x.parameters)] for x in (a, b)]
    names = [[n for n, _ in x.parameters] for x in (a, b)]
    return a.index == b.index and names[0] == names[1] and bool(np.array_equal(values[0], values[1], equal_nan=True))


class PlanMismatch(Exception):
    """The directory holds a study flown with other settings."""


class StudyStore:
    def __init__(self, directory: Path, signals: tuple[str, ...]) -> None:
        self.directory = directory
        self.runs = directory / RUNS_DIR
        self.ensemble = directory / ENSEMBLE
        self.signals = signals  # the columns of every history
        self.loaded_from_ensemble = False  # set by load_all: the ensemble is complete and authoritative

    def prepare(self, plan: dict[str, Any], restart: bool) -> str:
        """Start the study or check that the directory holds the same one.
        Returns what happened, for the user."""
        plan = json.loads(json.dumps(plan))  # as it reads back
        path = self.directory / PLAN_FILE
        if path.exists() and not restart:
            existing = json.loads(path.read_text())
            if existing == plan:
                return "resuming"
            if {k: v for k, v in existing.items() if k != "fmus"} != {k: v for k, v in plan.items() if k != "fmus"}:
                changed = sorted(k for k in plan.keys() | existing.keys() if plan.get(k) != existing.get(k))
                raise PlanMismatch(
                    f"{self.directory} holds a study with other {', '.join(changed)}; "
                    "re-run it with its own options, choose another --out, or pass --restart"
                )
            notice = "the FMUs changed since these samples were flown: flying them all again"
        else:
            notice = "restarting" if path.exists() else "starting"
        shutil.rmtree(self.runs, ignore_errors=True)
        shutil.rmtree(self.ensemble, ignore_errors=True)
        with atomic_write(path) as f:
            json.dump(plan, f, indent=2)
        self.runs.mkdir(parents=True, exist_ok=True)
        return notice

    def _file(self, index: int) -> Path:
        return self.runs / f"{index:08d}.npz"

    def finished(self) -> set[int]:
        """Indices of the samples on disk (leftover temporary files are not samples)."""
        if not self.runs.is_dir():
            return set()
        return {int(p.stem) for p in self.runs.glob("*.npz") if p.stem.isdigit()}

    def save(self, flight: Flight) -> None:
        self.save_encoded(flight.sample.index, encode(flight))

    def save_encoded(self, index: int, payload: bytes) -> None:
        """Write a flight encoded by `encode` (on a worker) as sample `index`."""
        with atomic_write(self._file(index), "wb") as f:
            f.write(payload)

    def load_all(self, samples: Sequence[Sample], flown: Mapping[int, Flight] | None = None) -> list[Flight]:
        """Every planned sample, histories from the ensemble where compacted:
        from `flown` (flights this process just flew and saved, by index), else from disk."""
        flights = []
        flown = flown or {}
        for sample in samples:
            flight = flown.get(sample.index) or decode(self._file(sample.index).read_bytes())
            if not same_sample(flight.sample, sample):
                raise ValueError(f"{self._file(sample.index)} holds {flight.sample}, not the planned {sample}")
            flights.append(flight)
        compacted = [f for f in flights if f.ok and f.history is None]
        self.loaded_from_ensemble = bool(compacted)
        if compacted:
            rows = self._ensemble_rows([f.sample.index for f in compacted])
            for flight in compacted:
                flight.history = rows[flight.sample.index]
        return flights

    def compact(self, flights: Sequence[Flight]) -> None:
        """Drop the histories the ensemble now holds from the sample files."""
        for flight in flights:
            if flight.ok:
                self.save(
                    Flight(flight.sample, flight.status, flight.message, None, flight.elapsed_s, flight.flown_at_s)
                )

    def _ensemble_rows(self, indices: Sequence[int]) -> dict[int, NDArray[np.float64]]:
        import xarray as xr

        with xr.open_zarr(self.ensemble, consolidated=False) as dataset:
            position = {int(i): k for k, i in enumerate(dataset["sample"].values)}
            missing = [i for i in indices if i not in position]
            if missing:
                raise ValueError(f"{self.ensemble} lacks samples {missing} that {self.runs} says it holds")
            table = np.stack([dataset[name].values for name in self.signals], axis=-1)
        return {i: np.ascontiguousarray(table[position[i]]) for i in indices}


def encode(flight: Flight) -> bytes:
    """A flight as the bytes of an .npz file, its history compressed losslessly
    (signal-major, so each time series is contiguous for the byte shuffle)."""
    history = flight.history if flight.history is not None else np.empty((0, 0))
    buffer = io.BytesIO()
    np.savez(
        buffer,
        index=flight.sample.index,
        ambient=np.array([flight.sample.ambient.temperature_k, flight.sample.ambient.pressure_pa]),
        parameter_names=np.array([n for n, _ in flight.sample.parameters], dtype=np.str_),
        parameter_values=np.array([v for _, v in flight.sample.parameters], dtype=np.float64),
        status=flight.status,
        message=flight.message,
        shape=np.array(history.shape),
        history=np.frombuffer(_codec().encode(np.ascontiguousarray(history.T)), dtype=np.uint8),
        elapsed_s=flight.elapsed_s,
        flown_at_s=flight.flown_at_s,
    )
    return buffer.getvalue()


def decode(payload: bytes) -> Flight:
    with np.load(io.BytesIO(payload), allow_pickle=False) as data:
        parameters: tuple[tuple[str, float], ...] = ()
        if "parameter_names" in data:  # files written before uncertain parameters hold none
            parameters = tuple(
                (str(n), float(v)) for n, v in zip(data["parameter_names"], data["parameter_values"], strict=True)
            )
        sample = Sample(int(data["index"]), Ambient(*(float(x) for x in data["ambient"])), parameters)
        shape = tuple(int(n) for n in data["shape"])
        history = None
        if shape[0] > 0:
            flat = np.frombuffer(_codec().decode(data["history"].tobytes()), dtype=np.float64)
            history = np.ascontiguousarray(flat.reshape(shape[::-1]).T)
        timing = float(data["elapsed_s"]), float(data["flown_at_s"])
        return Flight(sample, str(data["status"]), str(data["message"]), history, *timing)
