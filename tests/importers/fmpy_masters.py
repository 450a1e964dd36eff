"""FMPy as the reference master: the closed-loop FMU through `simulate_fmu`, and
the plant + controller pair in the two coupling orders masters use.

- `FEEDTHROUGH` (Gauss-Seidel, the order of the closed-loop FMU): read the plant,
  set the controller's inputs, read its commands (direct feedthrough), set the
  plant's inputs, then step both.
- `DELAYED` (Jacobi, what libcosim, ecos and the parallel container do): step
  every FMU, then read every output and pass it on. The controller's commands
  are read before it sees the new plant state, so over each step the plant
  flies the command computed from the previous step's state: a one-step delay.

and in the two clocks masters keep: communication points on the 1 ms grid
(libcosim's integer nanoseconds; `nominal.grid_time_s`), or accumulated
`t += 1 ms` (ecos), which drifts off the grid by rounding (3.5e-10 s at 150 s).

Every master propagates the initial outputs before the first step, except
FMPy's SSP runner (`fmpy.ssp.simulation.simulate_ssp`), which starts every
connector at 0: `Start.ZERO` flies that (the plant's rotor commands are 0 over
the first step, the controller sees no attitude and holds its hover command).
The FMUs are FMI 2.0 or FMI 3.0 (`nominal.Version`), the same numbers either way.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from coupling import Coupling
from nominal import (
    CLOSED_LOOP,
    PLANT,
    POSITION,
    RECORD_INTERVAL_S,
    STEP_S,
    STOP_TIME_S,
    Trajectory,
    Version,
    fmu_path,
    grid_time_s,
    record_steps,
)


class Order(enum.Enum):
    FEEDTHROUGH = "feedthrough (Gauss-Seidel)"
    DELAYED = "one-step delay (Jacobi)"


class Clock(enum.Enum):
    GRID = "t_k = k ms"
    ACCUMULATED = "t_k+1 = t_k + 1 ms"


class Start(enum.Enum):
    PROPAGATED = "initial outputs passed on before the first step"
    ZERO = "every connected input 0 over the first step (FMPy's SSP runner)"


@dataclass
class Slave:
    """An initialized FMI 2.0 or 3.0 co-simulation instance, addressed by variable names."""

    model: str
    instance: str
    version: Version = Version.FMI2
    start_values: dict[str, float] = field(default_factory=dict)
    vr: dict[str, int] = field(init=False)
    fmu: FMU2Slave | FMU3Slave = field(init=False)

    def __post_init__(self) -> None:
        path = str(fmu_path(self.model, self.version))
        description = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in description.modelVariables}
        arguments = {
            "guid": description.guid,
            "unzipDirectory": extract(path),
            "modelIdentifier": self.model,
            "instanceName": self.instance,
        }
        if self.version is Version.FMI2:
            fmu2 = FMU2Slave(**arguments)
            fmu2.instantiate()
            fmu2.setupExperiment(startTime=0.0)
            self.fmu = fmu2
            self.set(list(self.start_values), list(self.start_values.values()))
            fmu2.enterInitializationMode()
            fmu2.exitInitializationMode()
        else:
            fmu3 = FMU3Slave(**arguments)
            fmu3.instantiate()
            self.fmu = fmu3
            self.set(list(self.start_values), list(self.start_values.values()))
            fmu3.enterInitializationMode(startTime=0.0)
            fmu3.exitInitializationMode()

    def refs(self, names: list[str]) -> list[int]:
        return [self.vr[n] for n in names]

    def get(self, refs: list[int]) -> list[float]:
        if isinstance(self.fmu, FMU3Slave):
            return list(self.fmu.getFloat64(refs))
        return list(self.fmu.getReal(refs))

    def set_refs(self, refs: list[int], values: list[float]) -> None:
        if isinstance(self.fmu, FMU3Slave):
            self.fmu.setFloat64(refs, values)
        else:
            self.fmu.setReal(refs, values)

    def set(self, names: list[str], values: list[float]) -> None:
        if names:
            self.set_refs(self.refs(names), values)

    def do_step(self, t: float, step: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)

    def free(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def alone(model: str) -> Coupling:
    """One FMU flying alone: a coupling without connections."""
    return Coupling(models={"airship": model}, connections=())


def closed_loop(version: Version = Version.FMI2) -> Trajectory:
    """`HexaAirship.fmu` through `fmpy.simulate_fmu`."""
    path = str(fmu_path(CLOSED_LOOP, version))
    result = simulate_fmu(path, output_interval=RECORD_INTERVAL_S, output=list(POSITION))
    return Trajectory.from_rows([[row["time"], *(row[n] for n in POSITION)] for row in result])


def stepped(
    coupling: Coupling,
    order: Order,
    clock: Clock = Clock.GRID,
    version: Version = Version.FMI2,
    start: Start = Start.PROPAGATED,
    start_values: dict[str, dict[str, float]] | None = None,
) -> Trajectory:
    """The FMUs of `coupling` flown at 1 ms by a hand-written FMPy master in the given order, clock, FMI
    version and start (`start_values`: instance -> parameter values set before initialization)."""
    given = start_values or {}
    slaves = {name: Slave(model, name, version, given.get(name, {})) for name, model in coupling.models.items()}
    # One link per (source, target) pair: output refs of the source, input refs of the target.
    links: dict[tuple[str, str], tuple[list[int], list[int]]] = {}
    for c in coupling.connections:
        outs, ins = links.setdefault((c.from_instance, c.to_instance), ([], []))
        outs.append(slaves[c.from_instance].vr[c.from_variable])
        ins.append(slaves[c.to_instance].vr[c.to_variable])
    # In sequence, the plant's outputs go first: the controller's commands depend on them.
    plan = sorted(
        ((slaves[src], outs, slaves[dst], ins) for (src, dst), (outs, ins) in links.items()),
        key=lambda link: link[0].model != PLANT,
    )
    # The recorded instance: the plant, or the closed-loop FMU flying alone.
    plant = next(s for s in slaves.values() if s.model in (PLANT, CLOSED_LOOP))
    position = plant.refs(list(POSITION))
    steps, every = record_steps()

    def exchange_in_sequence() -> None:
        for source, outs, target, ins in plan:
            target.set_refs(ins, source.get(outs))

    def exchange_after_reading_all() -> None:
        values = [source.get(outs) for source, outs, _, _ in plan]
        for (_, _, target, ins), outputs in zip(plan, values, strict=True):
            target.set_refs(ins, outputs)

    rows: list[list[float]] = []
    if start is Start.PROPAGATED:
        exchange_in_sequence()  # initial values: most masters propagate them before the first step
    else:
        for _, _, target, ins in plan:
            target.set_refs(ins, [0.0] * len(ins))
    t = 0.0
    for k in range(steps + 1):
        if order is Order.FEEDTHROUGH:
            exchange_in_sequence()
        if k % every == 0:
            rows.append([k * STEP_S, *plant.get(position)])
        if k == steps:
            break
        # On the grid the step is the difference of two grid points; ecos passes
        # its fixed step and adds it to its clock.
        t_next = t + STEP_S if clock is Clock.ACCUMULATED else grid_time_s(k + 1)
        step = STEP_S if clock is Clock.ACCUMULATED else t_next - t
        for slave in slaves.values():
            slave.do_step(t, step)
        t = t_next
        if order is Order.DELAYED:
            exchange_after_reading_all()
    for slave in slaves.values():
        slave.free()
    assert abs(steps * STEP_S - STOP_TIME_S) < 1e-9
    return Trajectory.from_rows(rows)
