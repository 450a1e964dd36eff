"""A hand-written FMI 2.0 master: HexaAirshipPlant + HexaAirshipController,
exchanging states and rotor commands at every communication point (Jacobi
order with the controller's direct feedthrough: read the plant, feed the
controller, read its commands, feed the plant, step both)."""

from __future__ import annotations

import numpy as np

from airship import CONTROLLER, PLANT, Fmu

STATE = [f"r[{i}]" for i in (1, 2, 3)] + [f"v[{i}]" for i in (1, 2, 3)] + [f"q[{i}]" for i in (1, 2, 3, 4)] + [f"Omega[{i}]" for i in (1, 2, 3)]
COMMANDS = [f"omega_cmd[{i}]" for i in range(1, 7)]
RECORDED = ["r[1]", "r[2]", "r[3]", "psi", "omega[1]"]


def co_simulate(step: float, stop: float = 150.0, record_every: float = 0.01) -> dict[str, np.ndarray]:
    plant, controller = Fmu(PLANT, "plant").start(), Fmu(CONTROLLER, "controller").start()
    state_vr = [plant.vr[n] for n in STATE]
    state_in = [controller.vr[n] for n in STATE]
    cmd_out = [controller.vr[n] for n in COMMANDS]
    cmd_in = [plant.vr[n] for n in COMMANDS]
    rec_vr = [plant.vr[n] for n in RECORDED]
    t3_vr = [controller.vr["T_cmd[3]"]]
    n = int(round(stop / step))
    every = max(1, int(round(record_every / step)))
    rows: list[list[float]] = []
    p, c = plant.slave, controller.slave
    for k in range(n + 1):
        c.setReal(state_in, p.getReal(state_vr))
        p.setReal(cmd_in, c.getReal(cmd_out))
        if k % every == 0:
            rows.append([k * step, *p.getReal(rec_vr), *c.getReal(t3_vr)])
        if k == n:
            break
        t = k * step
        p.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        c.doStep(currentCommunicationPoint=t, communicationStepSize=step)
    plant.free()
    controller.free()
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(["time", *RECORDED, "T_cmd[3]"])}
