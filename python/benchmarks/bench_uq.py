"""`make bench-uq`: the uncertainty study's commands, timed whole (not a test).

Runs, each in a fresh scratch directory and with the FMUs already built:

1. `hexa-uq mc --n 100 --mode ensemble --no-report` (the ensemble FMU),
2. `hexa-uq mc --n 100 --no-report` (the closed-loop FMU, one flight per sample),
3. `hexa-uq report DIR` on the study of 2 (the figures and report.md "on top"),
4. `hexa-uq mc --n 10000 --mode ensemble --no-report` (unless --skip-10k),

and prints a Markdown table: wall time, CPU time (user + system of the command
and every process it waited for: Dask workers included) and the phases the
study writes to its timings.json. "Rest" is the wall time no phase covers:
Python's start-up, imports, planning. Wall times depend on what else the
machine runs: the load average is printed with them, and the CPU times are
the figures to compare between runs."""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

HEXA_UQ = Path(sys.executable).with_name("hexa-uq")
# Entries of timings.json that are not consecutive phases of the command's wall time.
NOT_PHASES = frozenset({"flight_on_worker_mean_s"})


@dataclass
class Timed:
    """One command's figures: seconds of wall and CPU time, the study's phases (s)."""

    name: str
    command: str
    wall_s: float
    cpu_s: float
    phases_s: dict[str, float] = field(default_factory=dict)
    load_average: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def rest_s(self) -> float:
        """Wall time outside the study's phases: start-up, imports, planning."""
        return self.wall_s - sum(v for k, v in self.phases_s.items() if k not in NOT_PHASES)

    def breakdown(self) -> str:
        if not self.phases_s:
            return "-"
        parts = [f"{k.removesuffix('_s').replace('_', ' ')} {v:.2f}" for k, v in self.phases_s.items()]
        return ", ".join([*parts, f"rest {self.rest_s():.2f}"])


class CommandFailed(Exception):
    """A timed command exited with an error."""


def children_cpu_s() -> float:
    """User + system CPU seconds of every child process waited for so far."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(name: str, args: list[str], scratch: Path, study_dir: Path | None) -> Timed:
    """Runs `hexa-uq ARGS`; reads the phases from STUDY_DIR/timings.json if given."""
    cpu_before = children_cpu_s()
    start = time.perf_counter()
    done = subprocess.run([str(HEXA_UQ), *args], capture_output=True, text=True, check=False)
    wall_s = time.perf_counter() - start
    cpu_s = children_cpu_s() - cpu_before
    if done.returncode != 0:
        raise CommandFailed(f"`hexa-uq {' '.join(args)}` failed ({done.returncode}):\n{done.stderr}")
    phases: dict[str, float] = {}
    if study_dir is not None and (study_dir / "timings.json").is_file():
        raw = json.loads((study_dir / "timings.json").read_text())
        phases = {str(k): float(v) for k, v in raw.items() if isinstance(v, int | float)}
    command = "hexa-uq " + " ".join(args).replace(str(scratch), "DIR")
    return Timed(name, command, wall_s, cpu_s, phases, os.getloadavg())


def table(rows: list[Timed]) -> str:
    lines = [
        "| what | command | wall s | CPU s | phases (timings.json), s | load average after |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        load = " ".join(f"{x:.1f}" for x in r.load_average)
        lines.append(f"| {r.name} | `{r.command}` | {r.wall_s:.2f} | {r.cpu_s:.2f} | {r.breakdown()} | {load} |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--skip-10k", action="store_true", help="leave out the 10^4-sample ensemble study")
    parser.add_argument("--fmu-dir", type=Path, default=None, help="passed to hexa-uq (default: its own)")
    parser.add_argument("--json", type=Path, default=None, help="also write the figures to this file")
    args = parser.parse_args()
    fmu_dir = ["--fmu-dir", str(args.fmu_dir)] if args.fmu_dir is not None else []
    rows: list[Timed] = []
    load_before = os.getloadavg()
    failure: CommandFailed | None = None
    with tempfile.TemporaryDirectory(prefix="hexa-uq-bench-") as scratch_dir:
        scratch = Path(scratch_dir)

        def study(name: str, out: str, *options: str) -> None:
            directory = scratch / out
            mc = ["mc", "--out", str(directory), *options, "--no-report", *fmu_dir]
            rows.append(timed(name, mc, scratch, directory))

        try:
            study("100 samples, ensemble FMU", "ensemble", "--n", "100", "--mode", "ensemble")
            study("100 samples, closed-loop FMU per sample", "closed-loop", "--n", "100")
            report = ["report", str(scratch / "closed-loop")]
            rows.append(timed("the report on top (of the closed-loop study)", report, scratch, None))
            if not args.skip_10k:
                study("10^4 samples, ensemble FMU", "ensemble-10k", "--n", "10000", "--mode", "ensemble")
        except CommandFailed as error:
            failure = error  # the rows measured so far are still printed
    print(f"{len(os.sched_getaffinity(0))} cores; load average before: {' '.join(f'{x:.1f}' for x in load_before)}\n")
    print(table(rows))
    if args.json is not None:
        args.json.write_text(json.dumps([asdict(r) | {"rest_s": r.rest_s()} for r in rows], indent=2) + "\n")
    if failure is not None:
        sys.exit(f"bench_uq: {failure}")


if __name__ == "__main__":
    main()
