"""Points of the ambient plane flown through HexaAirshipEnsemble.fmu in this
process: a whole sample of (T_amb, p_amb) points in one instance (or in
chunks of it), each point's two study outputs or its error histories. What
`hexa_uq.openturns` wraps as OpenTURNS functions and `hexa-uq surrogate`
flies; the flights are `hexa-uq mc --mode ensemble`'s (the same runner), so
their metrics are the study's bit for bit."""

from __future__ import annotations

from pathlib import Path
from types import TracebackType

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..analysis.metrics import columns, sample_metrics
from ..flight import Ambient, Flight, RunSettings, Sample, Timing
from ..fmu.archive import CLOSED_LOOP, ENSEMBLE, FmuArchive, fmu_path
from ..signals import POSITION, REFERENCE
from .ensemble import AMBIENT, EnsembleRunner, default_chunk, out_of_range

INPUTS = AMBIENT  # ("T_amb" in K, "p_amb" in Pa): what the ensemble varies per vehicle
SIGNALS = (*POSITION, *REFERENCE)  # all the outputs below need
# The study's per-sample metrics (analysis.metrics.SampleMetrics, samples.csv's columns).
METRICS = ("hold_offset_m", "peak_horizontal_error_m")  # final altitude error, peak horizontal error
# The time histories: z - zbar and |(r - rbar)_xy| at every output instant.
FIELDS = ("altitude_error_m", "horizontal_error_m")
MAX_FAILURES_NAMED = 5
# Vehicles per instance call by default: on the 2-core test machine 64 cost 37 ms of CPU per
# mission, one chunk of 200 57 ms (docs/performance.md); the records of a smaller chunk stay in cache.
DEFAULT_CHUNK = 64


class EnsemblePoints:
    """Flies arrays of points `[n, 2]` (columns in `INPUTS` order) through one
    ensemble instance reused from call to call, at most `chunk` vehicles at once."""

    def __init__(self, fmu_dir: Path | None = None, chunk: int | None = None, timing: Timing | None = None) -> None:
        paths = {model: fmu_path(model, fmu_dir) for model in (ENSEMBLE, CLOSED_LOOP)}
        for path in paths.values():
            if not path.is_file():
                raise FileNotFoundError(f"{path} not found: build the FMUs with `make fmus` or pass fmu_dir")
        self._archives = {model: FmuArchive(path) for model, path in paths.items()}
        self._archive = self._archives[ENSEMBLE]
        self.settings = RunSettings("ensemble", SIGNALS, timing or Timing())
        if chunk is not None and chunk < 1:
            raise ValueError(f"the chunk must be at least 1 vehicle, not {chunk}")
        self.chunk = chunk or min(DEFAULT_CHUNK, default_chunk(self.settings))
        self._runner = EnsembleRunner(self._archives, self.settings)
        self.runs = 0  # missions flown so far

    def times(self) -> NDArray[np.float64]:
        """The output instants, s (the histories' first axis)."""
        return self.settings.timing.times()

    def flights(self, points: ArrayLike) -> list[Flight]:
        """Every point flown (in order); ValueError before flying if one is outside the FMU's
        declared ranges, RuntimeError after if one did not complete its mission."""
        array = np.asarray(points, dtype=np.float64)
        if array.ndim != 2 or array.shape[1] != len(INPUTS):
            raise ValueError(f"points must be an array [n, {len(INPUTS)}] of {', '.join(INPUTS)}, not {array.shape}")
        samples = [Sample(i, Ambient(float(t), float(p))) for i, (t, p) in enumerate(array)]
        refused = [f"point {s.index}: {why}" for s in samples if (why := out_of_range(self._archive, s.ambient))]
        if refused:
            more = f" (and {len(refused) - MAX_FAILURES_NAMED} more)" if len(refused) > MAX_FAILURES_NAMED else ""
            raise ValueError(
                f"{len(refused)} point(s) lie outside the FMU's declared ranges, so nothing was flown: "
                f"{'; '.join(refused[:MAX_FAILURES_NAMED])}{more}"
            )
        flights: list[Flight] = []
        for start in range(0, len(samples), self.chunk):
            flights += self._runner.fly_chunk(samples[start : start + self.chunk])
        self.runs += len(samples)
        failed = [f for f in flights if not f.ok or f.history is None]
        if failed:
            named = "; ".join(f"point {f.sample.index} {f.status}: {f.message}" for f in failed[:MAX_FAILURES_NAMED])
            raise RuntimeError(f"{len(failed)} of {len(flights)} points did not complete the mission: {named}")
        return flights

    def metrics(self, points: ArrayLike) -> NDArray[np.float64]:
        """`[n, 2]`: each point's `METRICS` (m), as `hexa-uq mc` computes them."""
        rows = []
        for flight in self.flights(points):
            assert flight.history is not None  # flights() refused the others
            found = sample_metrics(flight.history, SIGNALS, 0.0)
            rows.append([getattr(found, name) for name in METRICS])
        return np.array(rows, dtype=np.float64).reshape(-1, len(METRICS))

    def errors(self, points: ArrayLike) -> NDArray[np.float64]:
        """`[n, instant, 2]`: each point's `FIELDS` (m) at every output instant."""
        flights = self.flights(points)
        out = np.empty((len(flights), self.settings.timing.outputs, len(FIELDS)))
        for i, flight in enumerate(flights):
            assert flight.history is not None
            error = columns(flight.history, SIGNALS, POSITION) - columns(flight.history, SIGNALS, REFERENCE)
            out[i, :, 0] = error[:, 2]
            out[i, :, 1] = np.hypot(error[:, 0], error[:, 1])
        return out

    def close(self) -> None:
        self._runner.close()
        for archive in self._archives.values():
            archive.close()

    def __enter__(self) -> EnsemblePoints:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, value: BaseException | None, traceback: TracebackType | None
    ) -> None:
        self.close()
