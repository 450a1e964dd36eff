"""Wall-clock benchmark of an FMU in FMPy (`make bench-fmpy`; not a test).

Times `fmpy.simulate_fmu` of the 150 s mission at a 0.01 s output interval
(15 000 communication steps), reusing one instance (instantiated once, reset
between runs) and the extracted FMU, so that only the run is timed, not
unzipping, parsing or loading. It does the same for the HexaPassThrough
baseline, which has as many outputs and no physics: its time per step is
FMPy's cost with the FMI layer, and the difference is the airship model alone.

Each FMU is timed three times over: recording every output (what
`simulate_fmu` does by default), one output, and none (`output=[]`). The
pass-through's rows are FMPy's own floor: what `simulate_fmu` costs on this
machine for any FMU with that many recorded outputs.

    python tools/bench_fmpy.py AIRSHIP.fmu PASSTHROUGH.fmu [--runs N]

Both the wall-clock time and the process's CPU time are reported: on a
shared machine the wall clock also counts the time the process waited for a
core, the CPU time does not (it still moves with cache and hyper-thread
contention). The noise-free figures are the instruction counts of
`make instructions`.
"""

import argparse
import os
import shutil
import statistics
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

STOP_TIME_S = 150.0
OUTPUT_INTERVAL_S = 0.01
STEPS = round(STOP_TIME_S / OUTPUT_INTERVAL_S)


def mission_times_s(fmu: Path, runs: int) -> dict[int, tuple[float, float]]:
    """Median (wall-clock, CPU) seconds of a mission of one reused instance, by number of recorded outputs."""
    unzipdir = extract(str(fmu))
    try:
        description = read_model_description(unzipdir)
        if description.coSimulation is None:
            raise SystemExit(f"{fmu}: not a co-simulation FMU")
        outputs = [v.name for v in description.modelVariables if v.causality == "output"]
        slave = FMU2Slave(
            guid=description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName="bench",
        )
        slave.instantiate()
        medians: dict[int, tuple[float, float]] = {}
        for recorded in (len(outputs), 1, 0):
            times: list[tuple[float, float]] = []
            for _ in range(runs + 1):  # the first run warms up
                slave.reset()
                start = (time.perf_counter(), time.process_time())
                result = simulate_fmu(
                    unzipdir,
                    model_description=description,
                    fmu_instance=slave,
                    stop_time=STOP_TIME_S,
                    output_interval=OUTPUT_INTERVAL_S,
                    output=outputs[:recorded],
                )
                times.append((time.perf_counter() - start[0], time.process_time() - start[1]))
                if len(result) != STEPS + 1 or len(result.dtype.names) != recorded + 1:
                    raise SystemExit(f"{fmu}: {len(result)} rows of {len(result.dtype.names)} columns recorded")
            medians[recorded] = (
                statistics.median(w for w, _ in times[1:]),
                statistics.median(c for _, c in times[1:]),
            )
        slave.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    return medians


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("airship", type=Path, help="HexaAirship.fmu (FMI 2.0)")
    parser.add_argument("pass_through", type=Path, help="HexaPassThrough.fmu (FMI 2.0)")
    parser.add_argument(
        "--runs",
        type=int,
        default=7,
        help="timed runs per FMU and output count (medians reported)",
    )
    args = parser.parse_args()
    print(
        f"load average {os.getloadavg()[0]:.2f};"
        f" simulate_fmu of the 150 s mission ({STEPS} steps), median of {args.runs}"
    )
    by_fmu = {
        name: mission_times_s(fmu, args.runs)
        for name, fmu in (
            ("HexaAirship", args.airship),
            ("HexaPassThrough", args.pass_through),
        )
    }
    for name, medians in by_fmu.items():
        for recorded, (wall, cpu) in medians.items():
            print(
                f"{name:16} {recorded:2} outputs recorded: wall {1e3 * wall:6.1f} ms, CPU {1e3 * cpu:6.1f} ms;"
                f" per step CPU {1e6 * cpu / STEPS:5.2f} us"
            )
    for recorded in by_fmu["HexaAirship"]:
        model = by_fmu["HexaAirship"][recorded][1] - by_fmu["HexaPassThrough"][recorded][1]
        print(
            f"{recorded:2} outputs: the airship model alone (CPU, airship - pass-through)"
            f" {1e3 * model:6.1f} ms per mission"
        )


if __name__ == "__main__":
    main()
