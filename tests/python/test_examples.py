"""The Python scripts of examples/, each run as a user runs it (a subprocess,
small n), their printed numbers checked against the tool's own: `hexa-uq
nominal`, the closed-loop FMU, the study's sample moments and `hexa-uq mc`."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from test_uq_sensitivity import formula_indices
from test_uq_surrogate import formula_std_m

from hexa_uq.cli import main
from hexa_uq.flight import Ambient, RunSettings, Sample
from hexa_uq.fmu.archive import CLOSED_LOOP, archive, fmu_path
from hexa_uq.modes.closed_loop import ClosedLoopRunner
from hexa_uq.signals import POSITION

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run_example(name: str, *arguments: str) -> list[list[str]]:
    """The example's printed table: the rows after its header line (which names the columns)."""
    out = subprocess.run(
        [sys.executable, str(EXAMPLES / name), *arguments], check=True, capture_output=True, text=True, timeout=600
    ).stdout
    lines = out.splitlines()
    header = next(i for i, line in enumerate(lines) if "T_amb_K" in line or line.startswith("pce_mean"))
    return [line.split() for line in lines[header:]]


def closed_loop_positions(points: list[tuple[float, float]]) -> np.ndarray:
    """r(t_f) of HexaAirship.fmu (the study's closed-loop runner) at each ambient."""
    runner = ClosedLoopRunner({CLOSED_LOOP: archive(fmu_path(CLOSED_LOOP))}, RunSettings("closed-loop", POSITION))
    try:
        flights = [runner.fly(Sample(i, Ambient(t, p))) for i, (t, p) in enumerate(points)]
    finally:
        runner.close()
    histories = [f.history for f in flights]
    assert all(h is not None for h in histories)
    return np.array([h[-1] for h in histories if h is not None])


def test_the_simulate_fmu_loop_gives_hexa_uq_nominals_final_altitude(tmp_path: Path) -> None:
    rows = run_example("fmpy_simulate_loop.py", "1")[1:]
    assert len(rows) == 3
    table = {(float(r[0]), float(r[1])): (float(r[2]), float(r[3])) for r in rows}
    assert main(["nominal", "--out", str(tmp_path / "nominal")]) == 0
    nominal = json.loads((tmp_path / "nominal" / "metrics.json").read_text())
    assert table[(293.15, 101325.0)][0] == nominal["final_position_m"][2]
    # The reused instance flew each run at its own ambient: cold and dense air lifts, thin air sinks.
    assert table[(273.15, 101325.0)][1] > 0.3 and table[(273.15, 78417.0)][1] < -1.0
    # Its final positions are the closed-loop runner's, bit for bit.
    found = closed_loop_positions(list(table))
    assert [z for z, _ in table.values()] == list(found[:, 2])


def test_the_fmu3slave_ensemble_gives_the_closed_loop_fmus_bits() -> None:
    rows = run_example("ensemble_fmu3slave.py", "3")[1:]
    assert len(rows) == 3
    points = [(float(r[0]), float(r[1])) for r in rows]
    positions = np.array([[float(x) for x in r[2:]] for r in rows])
    assert np.array_equal(positions, closed_loop_positions(points))
    assert len({p for _, p in points}) == 3  # three different ambients, three different missions
    assert len(set(positions[:, 2])) == 3


def test_the_openturns_pce_mean_is_the_sample_mean() -> None:
    rows = {r[0]: float(r[1]) for line in run_example("openturns_pce.py", "20") for r in (line[:2], line[2:]) if r}
    standard_error = rows["sample_std_m"] / np.sqrt(20)
    assert abs(rows["pce_mean_m"] - rows["sample_mean_m"]) < 4 * standard_error
    # The expansion's moments and indices are those of the smooth static formula (section 9).
    assert abs(rows["pce_std_m"] - formula_std_m()) < 5e-3
    for name, expected in formula_indices().items():
        assert abs(rows[f"S1_{name}"] - expected) < 0.02


def test_the_dask_scheduler_run_equals_the_in_process_study(tmp_path: Path) -> None:
    rows = run_example("dask_scheduler.py", str(tmp_path / "dask"), "4")[1:]
    assert (
        main(["mc", "--mode", "ensemble", "--n", "4", "--seed", "1", "--out", str(tmp_path / "local"), "--no-report"])
        == 0
    )
    with (tmp_path / "local" / "samples.csv").open(newline="") as f:
        local = [
            [r["index"], r["T_amb"], r["p_amb"], r["hold_offset_m"], r["peak_horizontal_error_m"]]
            for r in csv.DictReader(f)
        ]
    assert rows == local
    assert len({r[3] for r in rows}) == 4


@pytest.mark.parametrize("script", sorted(p.name for p in EXAMPLES.glob("*.py")))
def test_each_example_is_short_and_says_what_it_shows(script: str) -> None:
    text = (EXAMPLES / script).read_text()
    assert text.startswith('"""') and len(text.splitlines()) <= 60
