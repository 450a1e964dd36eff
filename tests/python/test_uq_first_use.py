"""`hexa-uq` as a new user meets it (issue 18): every `--help` works, a study
box or a design row outside the FMU's declared ambient ranges is refused
before anything is flown (exit code 2, the range named), and a sample whose
mission cannot be flown (223.15 K, 50 kPa: hovering needs more than F_max[3])
is recorded as a failed mission with the reason, in both the closed-loop and
the ensemble mode."""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from hexa_uq.cli import main, parser

BIN = Path(sys.executable).parent
UNFLYABLE = ("223.15", "50000")  # inside the declared ranges; needs 57.1 N of hover thrust against 54.6 N


def hexa_uq(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(BIN / "hexa-uq"), *args], capture_output=True, text=True, timeout=600)


def subcommands() -> dict[str, argparse.ArgumentParser]:
    actions = [a for a in parser()._actions if isinstance(a, argparse._SubParsersAction)]
    assert len(actions) == 1
    found: dict[str, argparse.ArgumentParser] = actions[0].choices
    return found


def test_regression_every_help_works() -> None:
    top = hexa_uq("--help")
    assert top.returncode == 0, top.stderr
    commands = subcommands()
    assert set(commands) == {"nominal", "mc", "sensitivity", "convergence", "surrogate", "report"}
    for name in commands:
        assert name in top.stdout
    for name, sub in commands.items():
        done = hexa_uq(name, "--help")
        assert done.returncode == 0, f"{name}: {done.stderr}"
        options = [o for a in sub._actions for o in a.option_strings if o.startswith("--")]
        assert options, name
        for option in options:
            assert option in done.stdout, f"{name} --help does not name {option}"
        assert sub.format_help(), name  # in-process too


@pytest.mark.parametrize(("command", "mode"), [("mc", "closed-loop"), ("convergence", "ensemble")])
def test_regression_the_mode_help_names_the_default_the_command_uses(command: str, mode: str) -> None:
    sub = subcommands()[command]
    assert sub.parse_args(["--out", "x"]).mode == mode
    help_text = " ".join(sub.format_help().split())
    assert f"(default {mode})" in help_text


@pytest.mark.parametrize("command", ["mc", "sensitivity", "convergence"])
def test_regression_a_range_outside_the_declared_one_is_refused_before_flying(
    command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "refused"
    assert main([command, "--T-range", "400", "500", "--out", str(out)]) == 2
    message = capsys.readouterr().err
    assert "--T-range 400 500" in message and "[223.15, 333.15] K of T_amb" in message, message
    assert main([command, "--p-range", "20000", "90000", "--out", str(out)]) == 2
    message = capsys.readouterr().err
    assert "--p-range 20000 90000" in message and "[50000, 110000] Pa of p_amb" in message, message
    assert not out.exists(), "nothing was flown"


def test_regression_samples_rows_outside_the_declared_range_are_refused_before_flying(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    design = tmp_path / "doe.csv"
    design.write_text("T_amb,p_amb\n293.15,101325\n400,90000\n293.15,nan\n")
    out = tmp_path / "refused"
    for mode in ("closed-loop", "ensemble"):
        assert main(["mc", "--mode", mode, "--samples", str(design), "--out", str(out), "--no-report"]) == 2
        message = capsys.readouterr().err
        assert "sample 1: T_amb = 400.0 is outside [223.15, 333.15] K" in message, message
        assert "sample 2: p_amb = nan is outside [50000, 110000] Pa" in message, message
        assert "nothing was flown" in message
        assert not (out / "samples.csv").exists()


def samples_table(directory: Path) -> list[dict[str, str]]:
    with (directory / "samples.csv").open(newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("mode", ["closed-loop", "ensemble"])
def test_regression_an_unflyable_ambient_is_recorded_as_a_failed_mission(mode: str, tmp_path: Path) -> None:
    design = tmp_path / "doe.csv"
    design.write_text(f"T_amb,p_amb\n293.15,101325\n{UNFLYABLE[0]},{UNFLYABLE[1]}\n303.15,85000\n")
    out = tmp_path / mode
    workers = ["--workers", "1"] if mode == "closed-loop" else []  # the ensemble flies in this process
    done = hexa_uq("mc", "--mode", mode, "--samples", str(design), "--out", str(out), *workers)
    assert done.returncode == 0, done.stderr
    table = samples_table(out)
    assert [r["status"] for r in table] == ["ok", "altitude_lost", "ok"], table
    reason = table[1]["message"]
    assert "mission failed" in reason and "thrust_saturated became true" in reason, reason
    assert "F_max[3] = 54.6 N" in reason and "the altitude cannot be held" in reason, reason
    assert table[1]["hold_offset_m"] == "", "no metrics of a failed mission"
    summary: dict[str, Any] = json.loads((out / "summary.json").read_text())
    assert (summary["samples"], summary["succeeded"], summary["excluded"]) == (3, 2, 1)
    assert summary["failed_missions"] == 1
    assert summary["excluded_samples"][0]["status"] == "altitude_lost"
    report = (out / "report.md").read_text()
    assert "**1 mission(s) failed**" in report and "altitude_lost" in report, report[:2000]


def test_the_declared_range_is_what_every_fmu_accepts() -> None:
    """Two FMUs declaring overlapping ranges of the same width: the study may only use their
    intersection (a value inside one and outside the other is refused by that one)."""
    from types import SimpleNamespace

    from hexa_uq.study.ranges import declared_ranges

    def description(model: str, low: float, high: float) -> Any:
        variable = SimpleNamespace(name="T_amb", min=str(low), max=str(high))
        return SimpleNamespace(coSimulation=SimpleNamespace(modelIdentifier=model), modelVariables=[variable])

    ranges = declared_ranges([description("A", 250.0, 300.0), description("B", 260.0, 310.0)])
    assert (ranges["T_amb"].low, ranges["T_amb"].high) == (260.0, 300.0)
    assert not ranges["T_amb"].contains(255.0) and not ranges["T_amb"].contains(305.0)
