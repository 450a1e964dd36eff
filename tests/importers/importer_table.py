"""Writes the cross-importer table (Markdown, stdout): every importer flying the
nominal 150 s mission, its agreement with the core library's run and with FMPy
in the same coupling order and clock, and the wall time of one run (median of
`REPEATS` runs, loading and instantiation included).

Run by `make importer-table` (which builds the FMUs and the Rust `fmi` crate's
`fly_with_rust_fmi` and sets `LD_LIBRARY_PATH` for ecos)."""

from __future__ import annotations

import subprocess
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import container_master
import ecos_master
import fmpy_masters
import libcosim_master
import me_masters
import ssp_masters
from coupling import pair
from fmpy_masters import Clock, Order, Start
from nominal import CLOSED_LOOP, ROOT, SSP_PATH, Run, Trajectory, Version, core_nominal_run, timed

REPEATS = 3
RUST_FLY = ROOT / "target" / "importer" / "fly_with_rust_fmi"
PAIR = "HexaAirshipPlant + HexaAirshipController"
FEEDTHROUGH = "feedthrough (Gauss-Seidel)"
DELAYED = "one-step command delay (Jacobi)"


@dataclass(frozen=True)
class Row:
    importer: str
    interface: str
    fmus: str
    coupling: str
    fly: Callable[[], Run]
    same_order: Trajectory | None  # FMPy in the same order and clock, where it differs from the core run


def rust_fmi(flight: str, version: str = "fmi2") -> Run:
    with tempfile.TemporaryDirectory() as tmp:
        csv = Path(tmp) / "run.csv"
        command = [str(RUST_FLY), flight, str(csv), version]
        seconds = float(subprocess.run(command, check=True, capture_output=True).stdout)
        data = np.loadtxt(csv, delimiter=",", skiprows=1)
    return Run(Trajectory(time_s=data[:, 0], position_m=data[:, 1:4]), seconds)


def container(directory: Path) -> Run:
    built = container_master.build(pair(), directory)
    return timed(lambda: container_master.fly(built))


def rows(directory: Path) -> list[Row]:
    coupling = pair()
    delayed = fmpy_masters.stepped(coupling, Order.DELAYED, Clock.GRID)
    delayed_ecos = fmpy_masters.stepped(coupling, Order.DELAYED, Clock.ACCUMULATED)
    alone_ecos = fmpy_masters.stepped(fmpy_masters.alone(CLOSED_LOOP), Order.DELAYED, Clock.ACCUMULATED)
    zero_start = fmpy_masters.stepped(coupling, Order.DELAYED, Clock.ACCUMULATED, start=Start.ZERO)
    fmi2, fmi3 = "FMI 2.0 CS", "FMI 3.0 CS"
    ssp = "SSP 1.0 (FMI 2.0 CS)"
    return [
        Row(
            "FMPy 0.3.32 `simulate_fmu`",
            fmi2,
            "HexaAirship",
            "- (10 ms steps)",
            lambda: timed(fmpy_masters.closed_loop),
            None,
        ),
        Row(
            "FMPy 0.3.32 loop (`tests/importers/fmpy_masters.py`)",
            fmi2,
            PAIR,
            FEEDTHROUGH,
            lambda: timed(lambda: fmpy_masters.stepped(coupling, Order.FEEDTHROUGH)),
            None,
        ),
        Row("libcosim (libcosimpy 0.0.6)", fmi2, "HexaAirship", "-", lambda: timed(libcosim_master.closed_loop), None),
        Row(
            "libcosim (libcosimpy 0.0.6)",
            fmi2,
            PAIR,
            DELAYED,
            lambda: timed(lambda: libcosim_master.pair(coupling)),
            delayed,
        ),
        Row(
            "ecos (ecospy 0.7.2)",
            fmi2,
            "HexaAirship",
            "- (clock t += 1 ms)",
            lambda: timed(ecos_master.closed_loop),
            alone_ecos,
        ),
        Row(
            "ecos (ecospy 0.7.2)",
            fmi2,
            PAIR,
            DELAYED + ", clock t += 1 ms",
            lambda: timed(lambda: ecos_master.pair(coupling)),
            delayed_ecos,
        ),
        Row("Rust `fmi` crate 0.8.0", fmi2, "HexaAirship", "-", lambda: rust_fmi("closed-loop"), None),
        Row("Rust `fmi` crate 0.8.0", fmi2, PAIR, FEEDTHROUGH, lambda: rust_fmi("pair"), None),
        Row(
            "fmucontainer 2.0, run by FMPy", fmi2 + " (container)", PAIR, DELAYED, lambda: container(directory), delayed
        ),
        Row(
            "FMPy 0.3.32 `simulate_fmu`",
            fmi3,
            "HexaAirship",
            "- (10 ms steps)",
            lambda: timed(lambda: fmpy_masters.closed_loop(Version.FMI3)),
            None,
        ),
        Row(
            "FMPy 0.3.32 loop (`FMU3Slave`)",
            fmi3,
            PAIR,
            FEEDTHROUGH,
            lambda: timed(lambda: fmpy_masters.stepped(coupling, Order.FEEDTHROUGH, version=Version.FMI3)),
            None,
        ),
        Row(
            "FMPy 0.3.32 CVode (rtol 1e-8, `me_masters.py`)",
            "FMI 3.0 ME plant + CS controller",
            PAIR,
            FEEDTHROUGH + ", CVode reset at every 1 ms sample",
            lambda: timed(lambda: me_masters.closed_loop_cvode(coupling, Version.FMI3, 1e-8)),
            None,
        ),
        Row(
            "ecos (ecospy 0.7.2)",
            fmi3,
            PAIR,
            DELAYED + ", clock t += 1 ms",
            lambda: timed(lambda: ecos_master.pair(coupling, Version.FMI3)),
            delayed_ecos,
        ),
        Row("Rust `fmi` crate 0.8.0", fmi3, "HexaAirship", "-", lambda: rust_fmi("closed-loop", "fmi3"), None),
        Row("Rust `fmi` crate 0.8.0", fmi3, PAIR, FEEDTHROUGH, lambda: rust_fmi("pair", "fmi3"), None),
        Row(
            "FMPy 0.3.32 `simulate_ssp`",
            ssp,
            "HexaAirship.ssp",
            DELAYED + ", inputs 0 over the first step, clock t += 1 ms",
            lambda: timed(lambda: ssp_masters.fmpy(SSP_PATH)),
            zero_start,
        ),
        Row(
            "libcosim (libcosimpy 0.0.6)",
            ssp,
            "HexaAirship.ssp",
            DELAYED,
            lambda: timed(lambda: ssp_masters.libcosim(SSP_PATH)),
            delayed,
        ),
        Row(
            'ecos (ecospy 0.7.2), `parameter_set="ambient"`',
            ssp,
            "HexaAirship.ssp",
            DELAYED + ", clock t += 1 ms",
            lambda: timed(lambda: ssp_masters.ecos(SSP_PATH)[0]),
            delayed_ecos,
        ),
    ]


def metres(value: float) -> str:
    return "0 (bit for bit)" if value == 0.0 else f"{value:.1e}"


def main() -> None:
    core = core_nominal_run()
    header = ["importer", "interface", "FMU(s)", "coupling", "max \\|r - r_core\\| (m)"]
    header += ["max \\|r - r_FMPy\\|, same order and clock (m)", "s / run"]
    print("| " + " | ".join(header) + " |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for row in rows(Path(tmp)):
            runs = [row.fly() for _ in range(REPEATS)]
            run = runs[0]
            seconds = float(np.median([r.seconds for r in runs]))
            same = "-" if row.same_order is None else metres(run.trajectory.largest_difference_m(row.same_order))
            to_core = metres(run.trajectory.largest_difference_m(core))
            cells = [row.importer, row.interface, row.fmus, row.coupling, to_core, same, f"{seconds:.2f}"]
            print("| " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
