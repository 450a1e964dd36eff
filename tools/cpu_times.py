"""CPU time per unit of work of the core scenes (`make bench-cpu`; not a test).

On a shared machine a wall-clock benchmark (criterion) also counts the time
the process waited for a core. The CPU time the kernel accounts to a child
process (`os.wait4`) does not, so it stays close to what an idle machine
shows (it still moves with cache and hyper-thread contention). Each scene of
`target/release/examples/fmu_steps` runs with N and 2N units of work; the
difference divided by N cancels start-up. Medians of several runs.

    python3 tools/cpu_times.py [--runs N]
"""

import argparse
import os
import statistics
import subprocess
from pathlib import Path

DRIVER = Path("target/release/examples/fmu_steps")
MISSION_CLI = Path("target/release/airship_mission")

# name, unit, the driver's scene argument, N (units of work of the shorter run)
SCENES: list[tuple[str, str, list[str], int]] = [
    ("plant derivative", "ns", ["derivative"], 2_000_000),
    ("closed-loop step, 1 ms", "ns", ["core"], 150_000),
    ("FMU step through the C ABI, 1 ms", "ns", ["airship"], 150_000),
    ("pass-through FMU step, 1 ms", "ns", ["pass-through"], 150_000),
    ("fmi2Instantiate + fmi2FreeInstance", "ns", ["instantiate"], 2_000),
]
STEP_ARGUMENT = {"derivative": "0", "instantiate": "0"}


def cpu_seconds(command: list[str]) -> float:
    """User + system CPU seconds of one run of `command`."""
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    if status != 0:
        raise SystemExit(f"{' '.join(command)}: exit status {status}")
    return usage.ru_utime + usage.ru_stime


def per_unit_ns(scene: list[str], n: int, runs: int) -> float:
    """Median CPU nanoseconds per unit, from runs of N and 2N units."""
    step = STEP_ARGUMENT.get(scene[0], "0.001")
    samples = []
    for _ in range(runs):
        once = cpu_seconds([str(DRIVER), *scene, str(n), step])
        twice = cpu_seconds([str(DRIVER), *scene, str(2 * n), step])
        samples.append(1e9 * (twice - once) / n)
    return statistics.median(samples)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=7, help="runs per scene (median reported)")
    args = parser.parse_args()
    for name, unit, scene, n in SCENES:
        print(f"{name:34} {per_unit_ns(scene, n, args.runs):9.1f} {unit} CPU (median of {args.runs})")
    mission = [str(MISSION_CLI), "--duration-s", "150", "--output-interval-s", "150"]
    seconds = statistics.median(cpu_seconds(mission) for _ in range(args.runs))
    print(
        f"{'150 s mission (airship_mission CLI)':34} {1e3 * seconds:9.1f} ms CPU"
        f" (median of {args.runs}, start-up included)"
    )


if __name__ == "__main__":
    main()
