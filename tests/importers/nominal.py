"""The nominal mission as every importer test sees it: where the FMUs and the
core library's command-line program are, the core's run (the reference), and
the position trajectory all runs are compared by."""

from __future__ import annotations

import csv
import enum
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
SSP_PATH = FMU_DIR / "HexaAirship.ssp"
# Built by `make fmus` beside the FMUs' binary (`make mission-bin`).
MISSION_BIN = ROOT / "target" / "x86_64-unknown-linux-gnu" / "release" / "airship_mission"
PLANT, CONTROLLER, CLOSED_LOOP = "HexaAirshipPlant", "HexaAirshipController", "HexaAirship"
ENSEMBLE = "HexaAirshipEnsemble"  # FMI 3.0 only

STOP_TIME_S = 150.0
STEP_S = 0.001
RECORD_INTERVAL_S = 0.01
POSITION = ("r[1]", "r[2]", "r[3]")


def grid_time_s(k: int) -> float:
    """The k-th communication point: the double nearest to k ms (what libcosim's
    integer nanoseconds give). `k * 0.001` is an ulp off it for some k; the FMUs
    compare instants with a tolerance, so either clock flies the same mission
    (docs/importers.md, "Clocks")."""
    return k / 1000


class Version(enum.Enum):
    """The FMI version of an archive: FMI 2.0 in target/fmu/, FMI 3.0 in target/fmu/fmi3/."""

    FMI2 = "FMI 2.0"
    FMI3 = "FMI 3.0"


def fmu_path(model: str, version: Version = Version.FMI2) -> Path:
    return (FMU_DIR if version is Version.FMI2 else FMU_DIR / "fmi3") / f"{model}.fmu"


@dataclass(frozen=True)
class Ambient:
    """The plant's ambient (its parameters T_amb, p_amb)."""

    temperature_k: float
    pressure_pa: float

    def start_values(self) -> dict[str, float]:
        return {"T_amb": self.temperature_k, "p_amb": self.pressure_pa}


# The nominal ambient (the FMUs' start values) and the hot, thin corner of the
# paper's uncertainty study (40 degC, 0.7739 atm; docs/model.md section 9).
NOMINAL_AMBIENT = Ambient(293.15, 101_325.0)
HOT_THIN_AMBIENT = Ambient(313.15, 78_418.0)


@dataclass(frozen=True)
class Trajectory:
    """Position of B in S_G (m) on the 10 ms record grid of the mission."""

    time_s: np.ndarray
    position_m: np.ndarray  # shape (samples, 3)

    @staticmethod
    def from_rows(rows: list[list[float]]) -> Trajectory:
        data = np.asarray(rows, dtype=float)
        return Trajectory(time_s=data[:, 0], position_m=data[:, 1:4])

    def largest_difference_m(self, other: Trajectory) -> float:
        """The largest position difference (m) over the record instants both runs have
        (libcosim's observer has no value before the first step, so it starts at 10 ms)."""
        mine, theirs = (np.round(t / RECORD_INTERVAL_S).astype(np.int64) for t in (self.time_s, other.time_s))
        common, i, j = np.intersect1d(mine, theirs, return_indices=True)
        assert len(common) == min(len(mine), len(theirs)) and common[-1] == round(STOP_TIME_S / RECORD_INTERVAL_S)
        return float(np.max(np.abs(self.position_m[i] - other.position_m[j])))

    def final_position_m(self) -> tuple[float, float, float]:
        x, y, z = (float(c) for c in self.position_m[-1])
        return x, y, z


def record_steps() -> tuple[int, int]:
    """(number of 1 ms steps of the mission, steps between two records)."""
    return round(STOP_TIME_S / STEP_S), round(RECORD_INTERVAL_S / STEP_S)


@dataclass(frozen=True)
class Run:
    """One flight of the mission by one importer, with its wall time (s)."""

    trajectory: Trajectory
    seconds: float


def timed(fly: Callable[[], Trajectory]) -> Run:
    start = time.perf_counter()
    trajectory = fly()
    return Run(trajectory, time.perf_counter() - start)


def core_nominal_run(ambient: Ambient = NOMINAL_AMBIENT) -> Trajectory:
    """The core library's closed-loop run of the nominal mission (`airship_mission` CSV)."""
    arguments = ["--temperature-k", repr(ambient.temperature_k), "--pressure-pa", repr(ambient.pressure_pa)]
    out = subprocess.run(
        [str(MISSION_BIN), "--output-interval-s", str(RECORD_INTERVAL_S), *arguments],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    rows = list(csv.reader(out.splitlines()))
    header = rows[0]
    columns = [header.index(name) for name in ("time_s", "r1_m", "r2_m", "r3_m")]
    return Trajectory.from_rows([[float(row[c]) for c in columns] for row in rows[1:]])
