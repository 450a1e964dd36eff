"""Wall-clock benchmark of an FMU in FMPy (`make bench-fmpy`; not a test).

Times `fmpy.simulate_fmu` of the 150 s mission at a 0.01 s output interval
(15 000 communication steps, every output recorded at each), reusing one
instance (instantiated once, reset between runs) and the extracted FMU, so
that only the run is timed, not unzipping, parsing or loading. It does the
same for the HexaPassThrough baseline, which has as many outputs and no
physics: its time per step is FMPy's cost with the FMI layer, and the
difference is the airship model alone.

    python tools/bench_fmpy.py AIRSHIP.fmu PASSTHROUGH.fmu [--runs N]

Both the wall-clock time and the process's CPU time are reported: on a
shared machine the wall clock also counts the time the process waited for a
core, the CPU time does not (it still moves with cache and hyper-thread
contention). The noise-free figures are the instruction counts of
`make instructions`.
"""

import argparse
import shutil
import statistics
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

STOP_TIME_S = 150.0
OUTPUT_INTERVAL_S = 0.01
STEPS = round(STOP_TIME_S / OUTPUT_INTERVAL_S)


def mission_times_s(fmu: Path, runs: int) -> list[tuple[float, float]]:
    """(wall-clock, CPU) seconds of `runs` missions of one reused instance (after one warm-up run)."""
    unzipdir = extract(str(fmu))
    try:
        description = read_model_description(unzipdir)
        if description.coSimulation is None:
            raise SystemExit(f"{fmu}: not a co-simulation FMU")
        slave = FMU2Slave(
            guid=description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName="bench",
        )
        slave.instantiate()
        times: list[tuple[float, float]] = []
        for run in range(runs + 1):
            if run > 0:
                slave.reset()
            start = (time.perf_counter(), time.process_time())
            result = simulate_fmu(
                unzipdir,
                model_description=description,
                fmu_instance=slave,
                stop_time=STOP_TIME_S,
                output_interval=OUTPUT_INTERVAL_S,
            )
            times.append((time.perf_counter() - start[0], time.process_time() - start[1]))
            if len(result) != STEPS + 1:
                raise SystemExit(f"{fmu}: {len(result)} rows recorded, {STEPS + 1} expected")
        slave.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    return times[1:]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("airship", type=Path, help="HexaAirship.fmu (FMI 2.0)")
    parser.add_argument("pass_through", type=Path, help="HexaPassThrough.fmu (FMI 2.0)")
    parser.add_argument("--runs", type=int, default=7, help="timed runs per FMU (medians reported)")
    args = parser.parse_args()
    medians_s: dict[str, tuple[float, float]] = {}
    for name, fmu in (("HexaAirship", args.airship), ("HexaPassThrough", args.pass_through)):
        runs = mission_times_s(fmu, args.runs)
        wall = statistics.median(w for w, _ in runs)
        cpu = statistics.median(c for _, c in runs)
        medians_s[name] = (wall, cpu)
        print(
            f"{name:16} simulate_fmu of the 150 s mission ({STEPS} steps), median of {args.runs}:"
            f" wall {1e3 * wall:6.1f} ms (min {1e3 * min(w for w, _ in runs):.1f}), CPU {1e3 * cpu:6.1f} ms;"
            f" per step wall {1e6 * wall / STEPS:5.2f} us, CPU {1e6 * cpu / STEPS:5.2f} us"
        )
    for i, clock in enumerate(("wall", "CPU")):
        floor = medians_s["HexaPassThrough"][i]
        model = medians_s["HexaAirship"][i] - floor
        print(
            f"{clock:4}: FMPy + FMI layer (the pass-through) {1e6 * floor / STEPS:5.2f} us per step;"
            f" the airship model alone {1e3 * model:6.1f} ms per mission, {1e6 * model / STEPS:5.2f} us per step"
        )


if __name__ == "__main__":
    main()
