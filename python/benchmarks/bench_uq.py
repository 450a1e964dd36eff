"""Benchmarks of the uncertainty study (`make bench-uq`; not a test).

1. The default 100-sample study, closed loop, co-simulation at 1 ms and the
   ensemble FMU, through the `hexa-uq` command (wall time, FMUs already
   built), with the phases from the study's timings.json; `--ensemble-10k`
   adds a 10^4-sample ensemble study.
2. Per communication step, in one process: the FMU's own work, the raw
   ctypes loop the study uses, and the same loop through FMPy's wrappers.
3. A cProfile of the client side of a small study.

Figures depend on the machine and on what else it runs: the load average is
printed with them."""

from __future__ import annotations

import argparse
import cProfile
import ctypes
import io
import json
import os
import pstats
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from contextlib import nullcontext
from pathlib import Path
from typing import Any

from hexa_uq import signals
from hexa_uq.flight import Ambient, RunSettings, Sample
from hexa_uq.fmu.archive import CLOSED_LOOP, CONTROLLER, PLANT, FmuArchive, default_fmu_dir, fmu_path
from hexa_uq.fmu.fmi2_raw import reals
from hexa_uq.fmu.instance import ReusableInstance
from hexa_uq.fmu.variables import references, value_references
from hexa_uq.modes.cosim import CoSimulation
from hexa_uq.modes.registry import MODES
from hexa_uq.samplers.box import Box
from hexa_uq.samplers.registry import draw
from hexa_uq.study.cluster import connect
from hexa_uq.study.design import Design
from hexa_uq.study.pipeline import StudyPlan, run_study

HEXA_UQ = Path(sys.executable).with_name("hexa-uq")
NOMINAL = Ambient(293.15, 101325.0)


def best_of(repeats: int, run: Callable[[], object]) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times)


def study_wall_time(mode_args: list[str], scratch: Path, name: str, n: int = 100) -> dict[str, Any]:
    out = scratch / name
    args = ["mc", "--out", str(out), "--no-report", *mode_args] + (["--n", str(n)] if n != 100 else [])
    start = time.perf_counter()
    subprocess.run([str(HEXA_UQ), *args], check=True, capture_output=True)
    wall = time.perf_counter() - start
    timings = json.loads((out / "timings.json").read_text())
    return {
        "command": "hexa-uq " + " ".join(args).replace(str(out), "DIR"),
        "wall_s": wall,
        "samples_per_s_while_flying": n / timings["flying_s"],
        "phases_s": timings,
        "load_average_after": os.getloadavg(),
    }


def per_step_closed_loop(fmus: dict[str, FmuArchive]) -> dict[str, float]:
    """One 150 s flight of HexaAirship.fmu at 0.01 s communication steps."""
    steps, dt = 15000, 0.01
    instance = ReusableInstance(fmus[CLOSED_LOOP], "bench")
    raw, slave = instance.raw, instance.fmu.slave
    vrs = references(instance.fmu.vr, signals.STUDY)
    vr_array, buffer = value_references(instance.fmu.vr, signals.STUDY), reals(len(vrs))

    def fmu_only() -> None:
        instance.begin({})
        for k in range(steps):
            raw.do_step(raw.component, k * dt, dt, 1)

    def raw_loop() -> None:
        instance.begin({})
        for k in range(steps):
            raw.do_step(raw.component, k * dt, dt, 1)
            raw.get_real(raw.component, vr_array, len(vrs), buffer)

    def fmpy_loop() -> None:
        instance.begin({})
        for k in range(steps):
            slave.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
            slave.getReal(vrs)

    result = {
        name: best_of(3, run) / steps * 1e6
        for name, run in [("fmu_doStep_only", fmu_only), ("raw", raw_loop), ("fmpy", fmpy_loop)]
    }
    instance.close()
    return {f"{k}_us_per_step": v for k, v in result.items()}


def per_step_cosim(fmus: dict[str, FmuArchive], seconds: float = 20.0) -> dict[str, float]:
    """The co-simulation master at 1 ms: raw loop vs FMPy's wrappers, and the two doSteps alone."""
    step = 0.001
    steps = round(seconds / step)
    sim = CoSimulation(fmus[PLANT], fmus[CONTROLLER])

    def raw_master() -> None:
        sim.begin({}, {})
        sim.run(step, steps, 10, signals.STUDY)

    p, c = sim.plant.fmu, sim.controller.fmu
    state_out = references(p.vr, [link.source for link in sim.pair.plant_to_controller])
    state_in = references(c.vr, [link.target for link in sim.pair.plant_to_controller])
    command_out = references(c.vr, [link.source for link in sim.pair.controller_to_plant])
    command_in = references(p.vr, [link.target for link in sim.pair.controller_to_plant])
    plant_signals, controller_signals = sim.split(signals.STUDY)
    plant_rec, ctrl_rec = references(p.vr, plant_signals), references(c.vr, controller_signals)

    def fmpy_master() -> None:
        # The same exchange through FMPy's list-converting wrappers (the old tests/python/cosim.py).
        sim.begin({}, {})
        ps, cs = p.slave, c.slave
        for k in range(steps + 1):
            cs.setReal(state_in, ps.getReal(state_out))
            ps.setReal(command_in, cs.getReal(command_out))
            if k % 10 == 0:
                ps.getReal(plant_rec)
                cs.getReal(ctrl_rec)
            if k == steps:
                break
            ps.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            cs.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)

    def steps_only() -> None:
        # Both FMUs stepped with no exchange: what the FMUs cost (plus one call each).
        sim.begin({}, {})
        pr, cr = sim.plant.raw, sim.controller.raw
        for k in range(steps):
            pr.do_step(pr.component, k * step, step, 1)
            cr.do_step(cr.component, k * step, step, 1)

    result = {
        "two_doSteps_only": best_of(3, steps_only),
        "raw": best_of(3, raw_master),
        "fmpy": best_of(3, fmpy_master),
    }
    sim.close()
    return {f"{k}_us_per_step": v / steps * 1e6 for k, v in result.items()}


def ctypes_call_cost() -> float:
    """A bare ctypes call of a trivial C function (labs), in microseconds."""
    labs = ctypes.CDLL(None).labs
    labs.argtypes, labs.restype = [ctypes.c_long], ctypes.c_long
    n = 200_000
    return best_of(3, lambda: [labs(k) for k in range(n)]) / n * 1e6


def profile_client(scratch: Path) -> str:
    """cProfile of the study's own process (the Dask client): what it spends besides waiting."""
    settings = RunSettings("closed-loop", signals.STUDY)
    plan = StudyPlan(settings, Design(tuple(draw("mc", 32, 1, Box())), {"n": 32}), default_fmu_dir())
    with connect(2, None) as client:
        profiler = cProfile.Profile()
        profiler.enable()
        run_study(plan, scratch / "profiled", lambda: nullcontext(client), say=lambda _: None)
        profiler.disable()
    text = io.StringIO()
    pstats.Stats(profiler, stream=text).sort_stats("cumulative").print_stats(18)
    return text.getvalue()


def ensemble_studies(scratch: Path, ten_thousand: bool) -> dict[str, Any]:
    """`--mode ensemble` studies of 100 (and 10^4) samples, in one process."""
    results: dict[str, Any] = {"load_average_before": os.getloadavg()}
    results["study_ensemble"] = study_wall_time(["--mode", "ensemble"], scratch, "ensemble")
    if ten_thousand:
        results["study_ensemble_10k"] = study_wall_time(["--mode", "ensemble"], scratch, "ensemble-10k", n=10_000)
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", type=Path, help="also write the figures to this file")
    parser.add_argument("--skip-studies", action="store_true", help="only the per-step figures and the profile")
    parser.add_argument("--ensemble-only", action="store_true", help="only the ensemble studies")
    parser.add_argument("--ensemble-10k", action="store_true", help="also a 10^4-sample ensemble study")
    args = parser.parse_args()
    if args.ensemble_only:
        with tempfile.TemporaryDirectory(prefix="hexa-uq-bench-") as scratch_dir:
            print(json.dumps(ensemble_studies(Path(scratch_dir), args.ensemble_10k), indent=2))
        return
    fmus = {m: FmuArchive(fmu_path(m)) for m in (CLOSED_LOOP, PLANT, CONTROLLER)}
    results: dict[str, Any] = {"load_average_before": os.getloadavg(), "cores": len(os.sched_getaffinity(0))}
    with tempfile.TemporaryDirectory(prefix="hexa-uq-bench-") as scratch_dir:
        scratch = Path(scratch_dir)
        if not args.skip_studies:
            results["study_closed_loop"] = study_wall_time([], scratch, "closed-loop")
            results["study_cosim_1ms"] = study_wall_time(["--mode", "cosim", "--step", "0.001"], scratch, "cosim")
            results |= ensemble_studies(scratch, args.ensemble_10k)
        results["closed_loop_per_communication_step"] = per_step_closed_loop(fmus)
        results["cosim_1ms_per_communication_step"] = per_step_cosim(fmus)
        results["bare_ctypes_call_us"] = ctypes_call_cost()
        one = MODES["closed-loop"].runner(fmus, RunSettings("closed-loop", signals.STUDY))
        results["closed_loop_flight_s"] = best_of(3, lambda: one.fly(Sample(0, NOMINAL)))
        one.close()
        profile = profile_client(scratch)
    results["load_average_after"] = os.getloadavg()
    print(json.dumps(results, indent=2))
    print(profile)
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()
