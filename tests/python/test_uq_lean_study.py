"""A study that costs what its physics costs: what the command imports, where
it flies (in this process or on Dask, with the same bits), the instants it
records (the dense record's, every 10th by default) and what it keeps."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from contextlib import nullcontext
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from hexa_uq.cli import main
from hexa_uq.flight import DENSE_OUTPUT_INTERVAL_S, STUDY_OUTPUT_INTERVAL_S, RunSettings, Timing
from hexa_uq.fmu.archive import default_fmu_dir
from hexa_uq.samplers.box import Box
from hexa_uq.samplers.registry import draw
from hexa_uq.signals import STATISTICS, STUDY
from hexa_uq.study.cluster import CLUSTER_COST_S, ISOLATION_SHARE, SAMPLE_COST_S, InProcess, in_process
from hexa_uq.study.design import Design
from hexa_uq.study.pipeline import StudyPlan, StudyRun, run_study
from hexa_uq.study.store import decode

HEAVY = ("distributed", "dask", "xarray", "zarr", "matplotlib")
N = 6


def plan(n: int, interval_s: float, mode: str = "closed-loop", seed: int = 5) -> StudyPlan:
    settings = RunSettings(mode, STUDY, Timing(output_interval_s=interval_s), step_s=interval_s)
    design = Design(tuple(draw("mc", n, seed, Box())), {"sampler": "mc", "n": n, "seed": seed})
    return StudyPlan(settings, design, default_fmu_dir())


def fly(client: Any, out: Path, the_plan: StudyPlan, histories: bool = True) -> StudyRun:
    return run_study(the_plan, out, lambda: nullcontext(client), histories=histories, say=lambda _: None)


def table(path: Path) -> tuple[list[str], np.ndarray]:
    return path.read_text().split("\n", 1)[0].split(","), np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def samples_table(directory: Path) -> list[dict[str, str]]:
    with (directory / "samples.csv").open(newline="") as f:
        return list(csv.DictReader(f))


def modules_after(code: str) -> set[str]:
    """The top-level packages a fresh interpreter holds after running `code`."""
    script = f"import sys\n{code}\nprint(' '.join(sorted({{m.split('.')[0] for m in sys.modules}})))"
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300, check=True)
    return set(done.stdout.split())


def test_parsing_the_command_line_loads_no_dask_xarray_zarr_or_matplotlib() -> None:
    loaded = modules_after(
        "from hexa_uq.cli import parser\n"
        "for line in (['mc', '--out', 'x'], ['report', 'x'], ['convergence', '--out', 'x']):\n"
        "    parser().parse_args(line)"
    )
    assert "hexa_uq" in loaded
    assert not loaded & {*HEAVY, "numcodecs", "SALib", "tqdm"}, loaded & {*HEAVY, "numcodecs", "SALib", "tqdm"}


def test_an_in_process_study_loads_dask_xarray_and_zarr_only_when_it_uses_them(tmp_path: Path) -> None:
    def study(out: str, *extra: str) -> set[str]:
        args = ["mc", "--n", "2", "--workers", "1", "--no-report", "--out", str(tmp_path / out), *extra]
        return modules_after(f"from hexa_uq.cli import main\nassert main({args!r}) == 0")

    plain = study("plain")
    assert (tmp_path / "plain" / "statistics.csv").is_file() and not (tmp_path / "plain" / "histories.zarr").exists()
    assert not plain & set(HEAVY), plain & set(HEAVY)
    # The check can fail: the same study asked to write the Zarr ensemble loads xarray and Zarr.
    stored = study("stored", "--store-signals", "all")
    assert (tmp_path / "stored" / "histories.zarr").is_dir()
    assert {"xarray", "zarr"} <= stored and "distributed" not in stored


def test_the_rule_flies_in_process_where_a_cluster_costs_more_than_it_saves() -> None:
    # One worker, or a study on two workers whose flying is too short for the cluster's start and stop to be
    # a small price for isolating the FMUs in worker processes.
    break_even = CLUSTER_COST_S / ISOLATION_SHARE / (SAMPLE_COST_S / 2)
    assert 1000 < break_even < 10_000
    assert in_process("closed-loop", 10_000, workers=1, scheduler=None, workers_given=True)
    assert in_process("closed-loop", int(break_even) - 1, workers=2, scheduler=None, workers_given=False)
    assert not in_process("closed-loop", int(break_even) + 1, workers=2, scheduler=None, workers_given=False)
    assert not in_process("cosim", 5000, workers=2, scheduler=None, workers_given=False)
    # The ensemble FMU spreads its vehicles over the cores itself.
    assert in_process("ensemble", 10_000, workers=2, scheduler=None, workers_given=False)
    # Asked for: --workers N > 1 and --scheduler always use Dask.
    assert not in_process("closed-loop", 2, workers=2, scheduler=None, workers_given=True)
    assert not in_process("ensemble", 2, workers=2, scheduler=None, workers_given=True)
    assert not in_process("closed-loop", 2, workers=1, scheduler="tcp://127.0.0.1:8786", workers_given=False)


@pytest.fixture(scope="module")
def dense(tmp_path_factory: pytest.TempPathFactory) -> StudyRun:
    """Today's dense read: every 0.01 s, in this process."""
    return fly(None, tmp_path_factory.mktemp("dense"), plan(N, DENSE_OUTPUT_INTERVAL_S))


@pytest.fixture(scope="module")
def coarse(tmp_path_factory: pytest.TempPathFactory) -> StudyRun:
    """The study's default interval, in this process (no Zarr store)."""
    return fly(None, tmp_path_factory.mktemp("coarse"), plan(N, STUDY_OUTPUT_INTERVAL_S), histories=False)


def test_in_process_and_on_dask_a_study_gives_the_same_bits(dask_client: Any, coarse: StudyRun, tmp_path: Path) -> None:
    """`coarse` flew one sample after another in this thread; the same plan on
    two threads of this process and on the two workers of a LocalCluster."""
    on_dask = fly(dask_client, tmp_path / "dask", plan(N, STUDY_OUTPUT_INTERVAL_S), histories=False)
    threads = fly(InProcess(2), tmp_path / "threads", plan(N, STUDY_OUTPUT_INTERVAL_S), histories=False)
    for other in (on_dask, threads):
        for name in ("statistics.csv", "samples.csv", "convergence.csv"):
            assert (other.directory / name).read_bytes() == (coarse.directory / name).read_bytes(), name
        here, there = (json.loads((d / "summary.json").read_text()) for d in (coarse.directory, other.directory))
        assert here["spread_95"] == there["spread_95"] and here["command_extremes"] == there["command_extremes"]
        for path in sorted((coarse.directory / "runs").glob("*.npz")):
            a, b = decode(path.read_bytes()), decode((other.directory / "runs" / path.name).read_bytes())
            assert a.history is not None and b.history is not None
            assert np.array_equal(a.history, b.history)
    assert band_width(coarse.directory, "r[3]") > 0.1  # the samples differ: equality is not trivial


def band_width(directory: Path, signal_name: str) -> float:
    header, values = table(directory / "statistics.csv")
    return float(
        np.max(values[:, header.index(f"{signal_name}_p97.5")] - values[:, header.index(f"{signal_name}_p2.5")])
    )


def test_the_default_interval_gives_the_dense_statistics_at_its_instants(dense: StudyRun, coarse: StudyRun) -> None:
    header, dense_table = table(dense.directory / "statistics.csv")
    header_coarse, coarse_table = table(coarse.directory / "statistics.csv")
    assert header == header_coarse and len(header) == 1 + 3 * len(STATISTICS)
    every = round(STUDY_OUTPUT_INTERVAL_S / DENSE_OUTPUT_INTERVAL_S)
    assert dense_table.shape[0] == 15001 and coarse_table.shape[0] == 1501
    # At the instants both hold, the mean and the 95 % band of every signal are the dense ones, bit for bit.
    assert np.array_equal(coarse_table[:, 1:], dense_table[::every, 1:])
    # The stored instants are the documented interval's, k 0.1 s for k = 0 ... 1500 (the dense file's
    # k' 0.01 s differ from them in the last bit only).
    assert np.array_equal(coarse_table[:, 0], np.arange(1501) * STUDY_OUTPUT_INTERVAL_S)
    assert np.allclose(coarse_table[:, 0], dense_table[::every, 0], rtol=1e-15, atol=0.0)
    # What depends only on the final instant is the dense value; the peak over time is taken over fewer instants.
    for a, b in zip(samples_table(dense.directory), samples_table(coarse.directory), strict=True):
        assert a["status"] == b["status"] == "ok"
        for name in ("final_position_error_m", "hold_offset_m", "predicted_hold_offset_m"):
            assert a[name] == b[name], name
        peak_dense, peak_coarse = float(a["peak_horizontal_error_m"]), float(b["peak_horizontal_error_m"])
        assert peak_coarse <= peak_dense and peak_coarse == pytest.approx(peak_dense, rel=1e-3)


def test_each_sample_file_holds_its_history_at_the_interval_and_no_zarr_is_written(coarse: StudyRun) -> None:
    assert not (coarse.directory / "histories.zarr").exists()
    files = sorted((coarse.directory / "runs").glob("*.npz"))
    assert len(files) == N
    for path in files:
        flight = decode(path.read_bytes())
        assert flight.history is not None and flight.history.shape == (1501, len(STUDY))
        # r_ref[3] at t = 0 and at the end of the mission: the record spans 0 to 150 s.
        assert flight.history[-1, STUDY.index("r[3]")] != flight.history[0, STUDY.index("r[3]")]


def test_a_finished_study_without_zarr_resumes_to_the_same_files(coarse: StudyRun) -> None:
    before = {n: (coarse.directory / n).read_bytes() for n in ("statistics.csv", "samples.csv", "convergence.csv")}
    again = fly(None, coarse.directory, plan(N, STUDY_OUTPUT_INTERVAL_S), histories=False)
    assert again.flown == 0
    for name, content in before.items():
        assert (coarse.directory / name).read_bytes() == content, name


def test_the_zarr_ensemble_when_asked_for_is_at_the_interval(tmp_path: Path) -> None:
    import xarray as xr

    run = fly(None, tmp_path / "zarr", plan(2, 0.5, mode="ensemble"))
    with xr.open_zarr(run.directory / "histories.zarr", consolidated=False) as ensemble:
        assert ensemble.sizes == {"sample": 2, "time": 301}
        assert np.array_equal(ensemble["time"].values, np.arange(301) * 0.5)
    # The sample files then say only "in the ensemble".
    assert all(decode(p.read_bytes()).history is None for p in (run.directory / "runs").glob("*.npz"))


@pytest.mark.parametrize("interval", ["0.015", "0.07", "0", "-0.1", "nan"])
def test_an_interval_off_the_dense_grid_or_not_dividing_the_mission_is_refused(
    interval: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "refused"
    assert main(["mc", "--n", "2", "--output-interval", interval, "--out", str(out), "--no-report"]) == 2
    assert (
        "--output-interval must be a whole multiple of 0.01 s that divides the 150 s mission" in capsys.readouterr().err
    )
    assert not out.exists()


def test_the_report_draws_each_figure_once_and_gives_savefigs_pixels(
    coarse: StudyRun, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import matplotlib.image
    from matplotlib.figure import Figure

    from hexa_uq.output import figures
    from hexa_uq.output.report import write_report

    draws: list[Figure] = []
    plain_draw = Figure.draw

    def counted(self: Figure, renderer: Any) -> None:
        draws.append(self)
        plain_draw(self, renderer)

    monkeypatch.setattr(Figure, "draw", counted)
    write_report(coarse.directory)
    written = sorted((coarse.directory / "figures").glob("*.png"))
    assert len(written) >= 7
    assert len(draws) == len(written) == len({id(f) for f in draws})  # savefig draws a constrained figure twice
    monkeypatch.undo()

    # The pixels are those savefig gives the same figure.
    def figure() -> Figure:
        fig, axes = figures._column_figure(2, "title")
        axes[0].plot(np.arange(10.0))
        axes[1].plot(np.arange(10.0) ** 2)
        return fig

    figure().savefig(tmp_path / "savefig.png", dpi=figures.DPI)
    figures._save(figure(), tmp_path / "once.png")
    assert np.array_equal(
        matplotlib.image.imread(tmp_path / "savefig.png"), matplotlib.image.imread(tmp_path / "once.png")
    )


def test_in_process_threads_fly_on_that_many_threads_each_with_its_own_runner() -> None:
    import threading

    from hexa_uq.fmu.archive import fmu_path
    from hexa_uq.study.cluster import chunks, fly_here
    from hexa_uq.study.runner_pool import pool_for

    settings = plan(4, 1.0).settings
    pool = pool_for({"HexaAirship": fmu_path("HexaAirship")})
    where: dict[int, str] = {}

    def finish(flight: Any) -> int:
        where[flight.sample.index] = threading.current_thread().name
        return int(flight.sample.index)

    barrier = threading.Barrier(2, timeout=60)
    plain_fly = pool.fly

    def fly_together(*args: Any) -> Any:
        barrier.wait()  # both threads are in a flight at once, or this times out
        return plain_fly(*args)

    pool.fly = fly_together  # type: ignore[method-assign,assignment]
    landed = sorted(fly_here(pool, settings, chunks(plan(4, 1.0).design.samples, 1), finish, threads=2))
    assert landed == [0, 1, 2, 3]
    assert len(set(where.values())) == 2 and all(n.startswith("hexa-uq-flight") for n in where.values())
    assert pool.counts()["runners"] == 2
