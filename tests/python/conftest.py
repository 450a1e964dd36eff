"""Shared fixtures. The FMU wrapper, the co-simulation master and the study
are the `hexa_uq` package, installed into the venv by `make venv`."""

from __future__ import annotations

import csv
import subprocess
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
# Built by `make fmus` beside the FMUs' binary (`make mission-bin`).
MISSION_BIN = ROOT / "target" / "x86_64-unknown-linux-gnu" / "release" / "airship_mission"


def _core_nominal_run(output_interval: float, extra: Iterable[str] = ()) -> dict[str, np.ndarray]:
    """The core library's closed-loop run, through its command-line program."""
    out = subprocess.run(
        [str(MISSION_BIN), "--output-interval-s", str(output_interval), *extra],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    rows = list(csv.reader(out.splitlines()))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


@pytest.fixture(scope="session")
def core_nominal_run() -> Callable[..., dict[str, np.ndarray]]:
    return _core_nominal_run


@pytest.fixture(scope="session")
def dask_client() -> Iterator[Any]:
    """One LocalCluster (two single-threaded worker processes) for the in-process studies."""
    from hexa_uq.study.cluster import connect

    with connect(2, None) as client:
        yield client
