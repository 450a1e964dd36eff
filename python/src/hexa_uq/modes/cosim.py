"""Co-simulation mode: an FMI 2.0 master over `HexaAirshipPlant.fmu` and
`HexaAirshipController.fmu`, the way users couple FMUs.

At every communication point (Jacobi order, with the controller's direct
feedthrough): read the plant's state, set the controller's inputs, read its
rotor commands, set the plant's inputs, then step both. At 1 ms (the
controller's own period) this flies the trajectory of `HexaAirship.fmu`
(tests/python/test_cosim.py bounds the difference). The loop calls the FMUs'
function pointers directly with pre-built buffers: the plant's state lands in
the buffer the controller reads it from, and recorded outputs land in their
numpy row."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from numpy.typing import NDArray

from ..flight import ALTITUDE_LOST, CONTROLLER_MEASURED, FAILED, OK, Flight, FmuFailure, RunSettings, Sample, Timing
from ..fmu.archive import CONTROLLER, PLANT, FmuArchive, archive, fmu_path
from ..fmu.connections import coupling
from ..fmu.fmi2_raw import reals
from ..fmu.instance import ReusableInstance
from ..fmu.status import FMI_WARNING
from ..fmu.variables import value_references
from .ambient import ambient_values, assumed_values
from .verdicts import altitude_lost, altitude_lost_message, step_failure

# docs/model.md section 7: coupled in this order (the commands passed on at
# once), the sampled loop is stable for exchange periods below about 9 ms (a
# 10 ms exchange diverges in yaw); a master that delays them by one step fails
# from 6 ms (docs/importers.md). 5 ms or less is advised.
STABLE_STEP_LIMIT_S = 0.009
RECOMMENDED_STEP_S = 0.005


class CoSimulation:
    """One plant and one controller instance, coupled, reused between runs."""

    def __init__(self, plant: FmuArchive, controller: FmuArchive) -> None:
        pair = coupling(plant, controller)
        self.plant = ReusableInstance(plant, "plant")
        self.controller = ReusableInstance(controller, "controller")
        self.pair = pair
        self._state_out = self._refs(self.plant, [c.source for c in pair.plant_to_controller])
        self._state_in = self._refs(self.controller, [c.target for c in pair.plant_to_controller])
        self._command_out = self._refs(self.controller, [c.source for c in pair.controller_to_plant])
        self._command_in = self._refs(self.plant, [c.target for c in pair.controller_to_plant])

    @staticmethod
    def _refs(instance: ReusableInstance, names: Sequence[str]) -> object:
        return value_references(instance.fmu.vr, names)

    def begin(self, plant_start: Mapping[str, float], controller_start: Mapping[str, float]) -> None:
        self.plant.begin(plant_start)
        self.controller.begin(controller_start)

    def end(self) -> None:
        self.plant.end()
        self.controller.end()

    def problems(self) -> list[str]:
        return [f"plant: {m}" for m in self.plant.problems()] + [f"controller: {m}" for m in self.controller.problems()]

    @staticmethod
    def _is_output(instance: ReusableInstance, name: str) -> bool:
        return instance.fmu.archive.has(name) and instance.fmu.archive.causality(name) == "output"

    def split(self, signals: Sequence[str]) -> tuple[list[str], list[str]]:
        """The signals as outputs of the plant and of the controller."""
        plant = [s for s in signals if self._is_output(self.plant, s)]
        controller = [s for s in signals if s not in plant]
        for s in controller:
            if not self._is_output(self.controller, s):
                raise ValueError(f"{s!r} is an output of neither the plant nor the controller FMU")
        return plant, controller

    def run(self, step_s: float, steps: int, every: int, signals: Sequence[str]) -> NDArray[np.float64]:
        """Exchange and step `steps` times by `step_s`; record `signals` at
        every `every`-th communication point (from t = 0) into the rows of
        the returned array."""
        plant_signals, controller_signals = self.split(signals)
        order = [*plant_signals, *controller_signals]
        recorded = np.empty((steps // every + 1, len(order)), dtype=np.float64)
        p, c = self.plant.raw, self.controller.raw
        pc, cc = p.component, c.component
        p_get, p_set, p_step = p.get_real, p.set_real, p.do_step
        c_get, c_set, c_step = c.get_real, c.set_real, c.do_step
        state_out, state_in, command_out, command_in = (
            self._state_out,
            self._state_in,
            self._command_out,
            self._command_in,
        )
        n_state, n_command = len(self.pair.plant_to_controller), len(self.pair.controller_to_plant)
        state, command = reals(n_state), reals(n_command)
        p_rec = value_references(self.plant.fmu.vr, plant_signals)
        c_rec = value_references(self.controller.fmu.vr, controller_signals)
        n_p, n_c = len(plant_signals), len(controller_signals)
        base, row_bytes, c_offset = recorded.ctypes.data, recorded.strides[0], n_p * recorded.itemsize
        for k in range(steps + 1):
            status = p_get(pc, state_out, n_state, state)
            status |= c_set(cc, state_in, n_state, state)
            status |= c_get(cc, command_out, n_command, command)
            status |= p_set(pc, command_in, n_command, command)
            if k % every == 0:
                row = base + (k // every) * row_bytes
                status |= p_get(pc, p_rec, n_p, row)
                status |= c_get(cc, c_rec, n_c, row + c_offset)
            # fmi2Status values OR together to above fmi2Warning iff one was.
            if status > FMI_WARNING:
                raise FmuFailure(FAILED, "fmi2GetReal/fmi2SetReal of the exchange", status)
            if k == steps:
                break
            t = k * step_s
            if (status := p_step(pc, t, step_s, 1)) > FMI_WARNING:
                raise step_failure("plant fmi2DoStep", status)
            if (status := c_step(cc, t, step_s, 1)) > FMI_WARNING:
                raise step_failure("controller fmi2DoStep", status)
        return recorded[:, [order.index(s) for s in signals]]

    def close(self) -> None:
        self.plant.close()
        self.controller.close()


def steps_per_output(step_s: float, timing: Timing) -> int:
    """Communication steps per output interval; the interval must be a multiple of the step."""
    every = round(timing.output_interval_s / step_s)
    if every < 1 or abs(every * step_s - timing.output_interval_s) > 1e-12:
        raise ValueError(
            f"the communication step {step_s} s must divide the output interval {timing.output_interval_s} s"
        )
    return every


class CoSimRunner:
    def __init__(self, fmus: Mapping[str, FmuArchive], settings: RunSettings) -> None:
        self.settings = settings
        self._every = steps_per_output(settings.step_s, settings.timing)
        self._steps = (settings.timing.outputs - 1) * self._every
        self._sim = CoSimulation(fmus[PLANT], fmus[CONTROLLER])
        self._sim.split(settings.signals)

    def fly(self, sample: Sample) -> Flight:
        plant_start = ambient_values(sample.ambient)
        measured = self.settings.controller_ambient == CONTROLLER_MEASURED
        controller_start = assumed_values(sample.ambient) if measured else {}
        # An uncertain parameter is set in each FMU of the pair that declares it (m_t: the plant and the
        # controller's design model alike, as in HexaAirship.fmu).
        for name, value in sample.parameters:
            for start, instance in ((plant_start, self._sim.plant), (controller_start, self._sim.controller)):
                if instance.fmu.archive.has(name):
                    start[name] = value
        try:
            self._sim.begin(plant_start, controller_start)
            history = self._sim.run(self.settings.step_s, self._steps, self._every, self.settings.signals)
            lost = altitude_lost(self._sim.controller)
            self._sim.end()
        except FmuFailure as failure:
            return Flight(sample, failure.status, "; ".join(self._sim.problems()) or str(failure))
        if lost:
            return Flight(
                sample, ALTITUDE_LOST, altitude_lost_message(self._sim.controller.warnings(), " (controller)")
            )
        return Flight(sample, OK, history=history)

    def close(self) -> None:
        self._sim.close()


RECORDED = ["r[1]", "r[2]", "r[3]", "psi", "omega[1]"]


def co_simulate(step: float, stop: float = 150.0, record_every: float = 0.01) -> dict[str, NDArray[np.float64]]:
    """The nominal mission co-simulated with exchange step `step` (s), the
    default FMUs, recording `RECORDED` and `T_cmd[3]` about every `record_every` s."""
    sim = CoSimulation(archive(fmu_path(PLANT).resolve()), archive(fmu_path(CONTROLLER).resolve()))
    try:
        sim.begin({}, {})
        steps, every = round(stop / step), max(1, round(record_every / step))
        names = [*RECORDED, "T_cmd[3]"]
        data = sim.run(step, steps, every, names)
        sim.end()
    finally:
        sim.close()
    time = np.arange(data.shape[0], dtype=np.float64) * every * step
    return {"time": time} | {name: data[:, i] for i, name in enumerate(names)}
