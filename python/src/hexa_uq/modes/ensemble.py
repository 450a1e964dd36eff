"""Ensemble mode: `HexaAirshipEnsemble.fmu` (FMI 3.0 co-simulation) flies a
chunk of samples as N vehicles of one instance, N set in Configuration Mode,
each vehicle's (T, p) an element of the arrays `T_amb`, `p_amb`. Each sample
comes back as the closed-loop mode's record: the same signals at the same
instants (the FMU gives each vehicle the bits of HexaAirship.fmu at its
ambient), so the store, the statistics and the report need no change.

The vehicles share one controller, whose design ambient is the shared
`T_nom`, `p_nom`: a controller told each sample's own ambient
(`--controller-ambient measured`) cannot be flown this way. The mission's
reference rbar(t) is the same for every vehicle and is not an output of the
ensemble: it is recorded once, from HexaAirship.fmu (a reference flight at
the nominal ambient), and copied into every sample's record."""

from __future__ import annotations

import ctypes
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..flight import (
    ALTITUDE_LOST,
    CONTROLLER_MEASURED,
    DIVERGED,
    FAILED,
    OK,
    REJECTED,
    THRUST_SATURATED,
    Ambient,
    Flight,
    RunSettings,
    Sample,
    Timing,
)
from ..fmu.archive import CLOSED_LOOP, ENSEMBLE, FmuArchive
from ..fmu.fmi3 import Fmu3
from ..fmu.status import FMI_DISCARD, FMI_WARNING
from ..fmu.variables import references, row_width, value_references, variables_by_name
from ..signals import REFERENCE
from .closed_loop import ClosedLoopRunner
from .verdicts import altitude_lost_message

SIZE = "N"  # the structural parameter: vehicles in the instance
AMBIENT = ("T_amb", "p_amb")  # K, Pa: one element per vehicle
STATUS = "diverged"  # Boolean[N]: true once the vehicle stopped
NOMINAL_AMBIENT = Ambient(293.15, 101325.0)  # where the reference flight flies (its r_ref does not depend on it)
MEASURED_REFUSAL = (
    "--mode ensemble cannot fly --controller-ambient measured: the vehicles of HexaAirshipEnsemble.fmu share "
    "one controller and so one assumed ambient (T_nom, p_nom). Use --mode closed-loop for that study."
)
_ELEMENT = re.compile(r"^(?P<name>[^\[\]]+)(\[(?P<index>\d+)\])?$")


def element_of(signal: str) -> tuple[str, int]:
    """'r[2]' -> ('r', 1); 'phi' -> ('phi', 0): the array and the 0-based element in a vehicle's row."""
    match = _ELEMENT.match(signal)
    if match is None:
        raise ValueError(f"cannot read {signal!r} as an array element")
    index = match["index"]
    return match["name"], int(index) - 1 if index is not None else 0


def per_vehicle_width(variable: Any, size_vr: int) -> int:
    """Elements of one vehicle in an array variable whose first dimension is N."""
    width = row_width(variable, size_vr)
    if width is None:
        raise ValueError(f"{variable.name} is not an array over the vehicles (first dimension N)")
    return width


@dataclass(frozen=True)
class OutputLayout:
    """Where each recorded signal is in the values one fmi3GetFloat64 call
    returns for the `arrays` (each [N, width], row-major, back to back)."""

    arrays: tuple[str, ...]  # the output arrays read, in call order
    widths: tuple[int, ...]  # elements per vehicle of each
    from_fmu: tuple[tuple[int, str, int], ...]  # (column in the record, array, element)
    from_reference: tuple[int, ...]  # columns of the record that are the shared reference

    @staticmethod
    def of(archive: FmuArchive, signals: Sequence[str], reference: Sequence[str]) -> OutputLayout:
        variables = variables_by_name(archive.description)
        size_vr = archive.value_references[SIZE]
        arrays: list[str] = []
        from_fmu, from_reference = [], []
        for column, signal in enumerate(signals):
            name, element = element_of(signal)
            if name in variables and variables[name].causality == "output":
                if name not in arrays:
                    arrays.append(name)
                from_fmu.append((column, name, element))
            elif signal in reference:
                from_reference.append(column)
            else:
                raise ValueError(f"{archive.model} has no output {signal!r}")
        widths = tuple(per_vehicle_width(variables[a], size_vr) for a in arrays)
        return OutputLayout(tuple(arrays), widths, tuple(from_fmu), tuple(from_reference))

    def values(self, vehicles: int) -> int:
        """nValues of the fmi3GetFloat64 call for `vehicles` vehicles."""
        return vehicles * sum(self.widths)

    def gather(self, vehicles: int) -> NDArray[np.intp]:
        """`index[i, j]`: where vehicle i's j-th FMU signal is in the call's values."""
        offsets = np.cumsum([0, *(vehicles * w for w in self.widths)])
        start = {a: (int(offsets[k]), self.widths[k]) for k, a in enumerate(self.arrays)}
        index = np.empty((vehicles, len(self.from_fmu)), dtype=np.intp)
        for j, (_, array, element) in enumerate(self.from_fmu):
            offset, width = start[array]
            index[:, j] = offset + np.arange(vehicles) * width + element
        return index


def shared_parameters(sample: Sample) -> str | None:
    """Why a sample with uncertain parameters beyond the ambient cannot fly here, or None
    (the study refuses it before flying: `study.parameters.check_parameters_for_mode`)."""
    if not sample.parameters:
        return None
    names = ", ".join(name for name, _ in sample.parameters)
    return f"{ENSEMBLE}.fmu varies only {' and '.join(AMBIENT)} per vehicle, not {names}: not flown"


def out_of_range(archive: FmuArchive, ambient: Ambient) -> str | None:
    """Why the FMU would refuse this sample's ambient (by its declared ranges), or None."""
    for name, value in zip(AMBIENT, (ambient.temperature_k, ambient.pressure_pa), strict=True):
        low, high = archive.declared_range(name)
        if not low <= value <= high:  # NaN fails too
            return f"{name} = {value!r} is outside the declared range [{low:g}, {high:g}] of {archive.model}"
    return None


@dataclass(frozen=True)
class ChunkOutcome:
    """What an ensemble run gives: the records and, per vehicle, where it stopped."""

    histories: NDArray[np.float64]  # [vehicle, instant, signal]
    diverged_at_s: list[float | None]  # the end of the step in which the vehicle diverged
    messages: list[str]  # the FMU's warnings during the run
    altitude_lost_at_s: list[float | None] | None = None  # the end of the step that set thrust_saturated[i]


def flights_of(samples: Sequence[Sample], outcome: ChunkOutcome) -> list[Flight]:
    """One record per vehicle: a vehicle that diverged is a failed sample
    (status `diverged`, the time and the FMU's words), the others complete."""
    flights = []
    lost_at = outcome.altitude_lost_at_s or [None] * len(samples)
    for vehicle, sample in enumerate(samples):
        stopped, lost = outcome.diverged_at_s[vehicle], lost_at[vehicle]
        said = [m for m in outcome.messages if re.search(rf"\bvehicle {vehicle}\b", m, re.IGNORECASE)]
        where = f"vehicle {vehicle} of {len(samples)} in its ensemble chunk"
        if stopped is not None:
            detail = f": {'; '.join(said)}" if said else ""
            flights.append(Flight(sample, DIVERGED, f"{where} diverged by t = {stopped:.2f} s{detail}"))
        elif lost is not None:
            message = altitude_lost_message(said, f" ({where}, by t = {lost:.2f} s)")
            flights.append(Flight(sample, ALTITUDE_LOST, message))
        else:
            flights.append(Flight(sample, OK, history=np.ascontiguousarray(outcome.histories[vehicle])))
    return flights


class EnsembleRunner:
    """Flies chunks of samples, one FMI 3.0 instance reused from chunk to chunk
    (fmi3Reset, then N again in Configuration Mode)."""

    def __init__(self, fmus: Mapping[str, FmuArchive], settings: RunSettings) -> None:
        if settings.controller_ambient == CONTROLLER_MEASURED:
            raise ValueError(MEASURED_REFUSAL)
        self.settings = settings
        self._archive = fmus[ENSEMBLE]
        self._closed_loop = fmus[CLOSED_LOOP]
        self._reference_names = tuple(s for s in settings.signals if s in REFERENCE)
        self._layout = OutputLayout.of(self._archive, settings.signals, REFERENCE)
        self._reference: NDArray[np.float64] | None = None
        self._fmu: Fmu3 | None = None

    def reference(self) -> NDArray[np.float64]:
        """rbar(t) at every output instant, from one HexaAirship.fmu flight (once per runner)."""
        if self._reference is None:
            if not self._reference_names:
                self._reference = np.empty((self.settings.timing.outputs, 0))
            else:
                settings = RunSettings(CLOSED_LOOP, self._reference_names, self.settings.timing)
                runner = ClosedLoopRunner({CLOSED_LOOP: self._closed_loop}, settings)
                try:
                    flight = runner.fly(Sample(-1, NOMINAL_AMBIENT))
                finally:
                    runner.close()
                if flight.history is None:
                    raise RuntimeError(f"the reference flight of HexaAirship.fmu failed: {flight.message}")
                self._reference = flight.history
        return self._reference

    def fly(self, sample: Sample) -> Flight:
        return self.fly_chunk([sample])[0]

    def fly_chunk(self, samples: Sequence[Sample]) -> list[Flight]:
        """Every sample of `samples`, in order; those whose ambient is out of
        the FMU's declared ranges are rejected alone, the others fly together."""
        refused = {s.index: shared_parameters(s) or out_of_range(self._archive, s.ambient) for s in samples}
        admitted = [s for s in samples if refused[s.index] is None]
        flown: dict[int, Flight] = {}
        if admitted:
            try:
                outcome = self._run(admitted)
            except EnsembleFailure as failure:
                flown = {s.index: Flight(s, failure.status, str(failure)) for s in admitted}
            else:
                flown = {f.sample.index: f for f in flights_of(admitted, outcome)}
        return [flown[s.index] if s.index in flown else Flight(s, REJECTED, refused[s.index] or "") for s in samples]

    def _instance(self) -> Fmu3:
        if self._fmu is not None and self._fmu.reset():
            self._fmu.messages.clear()
            return self._fmu
        if self._fmu is not None:
            self._fmu.free()
        self._fmu = Fmu3(self._archive, "hexa-uq-ensemble")
        return self._fmu

    def _run(self, samples: Sequence[Sample]) -> ChunkOutcome:
        reference = self.reference()
        fmu = self._instance()
        n = len(samples)
        try:
            fmu.configure_uint64(SIZE, n)
            temperatures = [s.ambient.temperature_k for s in samples]
            pressures = [s.ambient.pressure_pa for s in samples]
            fmu.slave.setFloat64(references(fmu.vr, AMBIENT), temperatures + pressures)
            fmu.slave.enterInitializationMode(startTime=0.0)
            fmu.slave.exitInitializationMode()
        except Exception as e:
            raise EnsembleFailure(REJECTED, "setting up the ensemble", fmu.problems(), e) from e
        records, diverged_at, lost_at = record(fmu, self._layout, self.settings.timing, n)
        try:
            fmu.slave.terminate()
        except Exception as e:
            raise EnsembleFailure(FAILED, "fmi3Terminate", fmu.problems(), e) from e
        layout = self._layout
        histories = np.empty((n, self.settings.timing.outputs, len(self.settings.signals)))
        fmu_columns, reference_columns = [c for c, _, _ in layout.from_fmu], list(layout.from_reference)
        for vehicle, where in enumerate(layout.gather(n)):
            # One vehicle at a time: no third copy of the chunk's records.
            histories[vehicle][:, fmu_columns] = records[:, where]
            histories[vehicle][:, reference_columns] = reference
        return ChunkOutcome(histories, diverged_at, fmu.warnings(), lost_at)

    def close(self) -> None:
        if self._fmu is not None:
            self._fmu.free()
            self._fmu = None


def record(
    fmu: Fmu3, layout: OutputLayout, timing: Timing, n: int
) -> tuple[NDArray[np.float64], list[float | None], list[float | None]]:
    """Step an initialized instance of `n` vehicles through the mission,
    reading the output arrays after every step (`records[k]`: the values at
    instant k). A step that returns Warning may have stopped vehicles or
    found one that cannot hold its altitude: the `diverged` and
    `thrust_saturated` flags are read then, and each newly flagged vehicle
    noted with the time at the end of that step."""
    count = layout.values(n)
    records = np.empty((timing.outputs, count), dtype=np.float64)
    base, row_bytes = records.ctypes.data, records.strides[0]
    vrs = value_references(fmu.vr, layout.arrays)
    status_vr = value_references(fmu.vr, [STATUS])
    stopped = (ctypes.c_bool * n)()
    diverged_at: list[float | None] = [None] * n
    lost_vr = value_references(fmu.vr, [THRUST_SATURATED]) if THRUST_SATURATED in fmu.vr else None
    lost = (ctypes.c_bool * n)()
    lost_at: list[float | None] = [None] * n

    def note_stopped(at_s: float) -> None:
        if fmu.get_boolean(fmu.instance, status_vr, 1, ctypes.addressof(stopped), n) > FMI_WARNING:
            raise EnsembleFailure(FAILED, "fmi3GetBoolean(diverged)", fmu.problems())
        for i in range(n):
            if stopped[i] and diverged_at[i] is None:
                diverged_at[i] = at_s
        if lost_vr is None:
            return
        if fmu.get_boolean(fmu.instance, lost_vr, 1, ctypes.addressof(lost), n) > FMI_WARNING:
            raise EnsembleFailure(FAILED, f"fmi3GetBoolean({THRUST_SATURATED})", fmu.problems())
        for i in range(n):
            if lost[i] and lost_at[i] is None:
                lost_at[i] = at_s

    get, step, instance, dt = fmu.get_float64, fmu.step, fmu.instance, timing.output_interval_s
    if (status := get(instance, vrs, len(vrs), base, count)) > FMI_WARNING:
        raise EnsembleFailure(FAILED, f"fmi3GetFloat64 returned {status}", fmu.problems())
    for k in range(1, timing.outputs):
        status = step((k - 1) * dt, dt)
        if status > FMI_WARNING:
            kind = DIVERGED if status == FMI_DISCARD else FAILED
            raise EnsembleFailure(kind, f"fmi3DoStep at t = {(k - 1) * dt:.2f} s returned {status}", fmu.problems())
        if status == FMI_WARNING:
            note_stopped(k * dt)
        if (status := get(instance, vrs, len(vrs), base + k * row_bytes, count)) > FMI_WARNING:
            raise EnsembleFailure(FAILED, f"fmi3GetFloat64 returned {status}", fmu.problems())
    note_stopped(timing.stop_s)  # a vehicle that stopped without a warning (the FMU promises none)
    return records, diverged_at, lost_at


class EnsembleFailure(Exception):
    """The instance as a whole refused or failed: every sample of the chunk shares the fate."""

    def __init__(self, status: str, call: str, problems: Sequence[str], cause: Exception | None = None) -> None:
        said = "; ".join(problems) or (str(cause) if cause is not None else "")
        super().__init__(f"{call} failed for the whole ensemble chunk" + (f": {said}" if said else ""))
        self.status = status


# A chunk's records (the FMU's values and the per-sample histories, 8 bytes
# each) are held in memory until it lands; this bounds a default chunk.
CHUNK_MEMORY_BYTES = 512 * 2**20
MAX_CHUNK = 1000


def default_chunk(settings: RunSettings) -> int:
    """The most vehicles per instance whose records fit in `CHUNK_MEMORY_BYTES`."""
    per_vehicle = settings.timing.outputs * 2 * len(settings.signals) * 8
    return max(1, min(MAX_CHUNK, CHUNK_MEMORY_BYTES // per_vehicle))
