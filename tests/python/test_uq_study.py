"""Small studies through the package and the `hexa-uq` command: the three modes
agree, the physics of the outputs, faults, resume after SIGKILL, a real Dask
cluster, worker reuse, the report."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import nullcontext, suppress
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import xarray as xr
from fmpy import read_model_description

from hexa_uq.cli import main
from hexa_uq.flight import STUDY_OUTPUT_INTERVAL_S, RunSettings, Timing
from hexa_uq.fmu.archive import CLOSED_LOOP, ENSEMBLE, archive, default_fmu_dir, fmu_path
from hexa_uq.fmu.fmi3 import Fmu3
from hexa_uq.fmu.status import status_of
from hexa_uq.output.report import write_report
from hexa_uq.samplers.box import Box
from hexa_uq.samplers.registry import draw
from hexa_uq.signals import STATISTICS, STUDY
from hexa_uq.study.cluster import PLUGIN_PREFIX
from hexa_uq.study.design import Design
from hexa_uq.study.pipeline import StudyPlan, StudyRun, run_study
from hexa_uq.study.store import PlanMismatch, decode

BIN = Path(sys.executable).parent
N = 8


def plan(
    n: int,
    mode: str = "closed-loop",
    controller: str = "nominal",
    seed: int = 1,
    chunk: int | None = None,
    *,
    interval_s: float = 0.01,
) -> StudyPlan:
    """The study of `n` samples recorded every `interval_s` (0.01 s: every instant the FMUs give)."""
    step = 0.001 if mode == "cosim" else interval_s
    settings = RunSettings(mode, STUDY, Timing(output_interval_s=interval_s), step, controller_ambient=controller)
    source = {"sampler": "mc", "n": n, "seed": seed}
    return StudyPlan(settings, Design(tuple(draw("mc", n, seed, Box())), source), default_fmu_dir(), chunk)


def fly(client: Any, out: Path, the_plan: StudyPlan) -> StudyRun:
    return run_study(the_plan, out, lambda: nullcontext(client), say=lambda _: None)


def statistics(directory: Path) -> tuple[list[str], np.ndarray]:
    path = directory / "statistics.csv"
    return path.read_text().split("\n", 1)[0].split(","), np.loadtxt(path, delimiter=",", skiprows=1)


def samples_table(directory: Path) -> list[dict[str, str]]:
    with (directory / "samples.csv").open(newline="") as f:
        return list(csv.DictReader(f))


def band_width(directory: Path, signal_name: str) -> float:
    """Widest 95 % band of a signal, computed here from statistics.csv."""
    header, table = statistics(directory)
    high, low = table[:, header.index(f"{signal_name}_p97.5")], table[:, header.index(f"{signal_name}_p2.5")]
    return float(np.max(high - low))


@pytest.fixture(scope="module")
def closed_loop(dask_client: Any, tmp_path_factory: pytest.TempPathFactory) -> StudyRun:
    return fly(dask_client, tmp_path_factory.mktemp("closed-loop"), plan(N))


@pytest.fixture(scope="module")
def cosim(dask_client: Any, tmp_path_factory: pytest.TempPathFactory) -> StudyRun:
    return fly(dask_client, tmp_path_factory.mktemp("cosim"), plan(N, mode="cosim"))


@pytest.fixture(scope="module")
def ensemble(tmp_path_factory: pytest.TempPathFactory) -> StudyRun:
    """The same 8 samples as `closed_loop` through HexaAirshipEnsemble.fmu, in
    this process, in chunks of 3 (3 + 3 + 2 vehicles: instances reused, a
    partly filled lane group)."""
    return fly(None, tmp_path_factory.mktemp("ensemble"), plan(N, mode="ensemble", chunk=3))


@pytest.fixture(scope="module")
def measured(dask_client: Any, tmp_path_factory: pytest.TempPathFactory) -> StudyRun:
    return fly(dask_client, tmp_path_factory.mktemp("measured"), plan(N, controller="measured"))


def test_closed_loop_and_1ms_cosim_give_the_same_statistics(closed_loop: StudyRun, cosim: StudyRun) -> None:
    header, a = statistics(closed_loop.directory)
    header_b, b = statistics(cosim.directory)
    assert header == header_b and a.shape == b.shape == (15001, 1 + 3 * len(STATISTICS))
    position = [i for i, h in enumerate(header) if h.startswith("r[")]
    worst = float(np.max(np.abs(a[:, position] - b[:, position])))
    print(f"closed loop vs co-simulation at 1 ms, {N} samples: position statistics differ by {worst:.1e} m")
    assert worst < 1e-9
    scale = np.maximum(1.0, np.max(np.abs(a), axis=0))
    assert np.all(np.max(np.abs(a - b), axis=0) < 1e-9 * scale)
    # Not trivially equal: the samples differ from each other.
    assert band_width(closed_loop.directory, "r[3]") > 0.1


def test_the_ensemble_gives_the_closed_loop_statistics_bit_for_bit(closed_loop: StudyRun, ensemble: StudyRun) -> None:
    header, a = statistics(closed_loop.directory)
    header_b, b = statistics(ensemble.directory)
    assert header == header_b and a.shape == b.shape == (15001, 1 + 3 * len(STATISTICS))
    worst = float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(a))))
    print(f"ensemble vs closed loop, {N} samples in chunks of 3: statistics differ by {worst:.1e} (relative)")
    assert worst <= 1e-12
    assert np.array_equal(a, b)  # the FMU gives each vehicle HexaAirship's bits
    assert (ensemble.directory / "samples.csv").read_text() == (closed_loop.directory / "samples.csv").read_text()
    assert band_width(ensemble.directory, "r[3]") > 0.1  # the samples differ from each other
    assert ensemble.results.summary["mode"] == "ensemble"


def test_an_ambient_out_of_the_ensembles_range_fails_alone(tmp_path: Path) -> None:
    """The runner itself (a study refuses such rows before flying, see
    test_uq_first_use.py): an out-of-range vehicle is rejected alone, the
    others fly and hold the altitude the static formula gives."""
    from hexa_uq.analysis.metrics import sample_metrics
    from hexa_uq.flight import Ambient, Sample
    from hexa_uq.fmu.archive import FmuArchive
    from hexa_uq.modes.ensemble import EnsembleRunner

    rows = [(293.15, 101325.0), (-5.0, 90000.0), (303.15, 85000.5), (293.15, float("nan"))]
    samples = [Sample(i, Ambient(t, p)) for i, (t, p) in enumerate(rows)]
    fmus = {model: FmuArchive(fmu_path(model)) for model in (ENSEMBLE, CLOSED_LOOP)}
    runner = EnsembleRunner(fmus, RunSettings("ensemble", STUDY))
    try:
        flights = runner.fly_chunk(samples)
    finally:
        runner.close()
    assert [f.status for f in flights] == ["ok", "rejected", "ok", "rejected"]
    assert "T_amb = -5.0" in flights[1].message and "declared range" in flights[1].message, flights[1].message
    assert "p_amb = nan" in flights[3].message, flights[3].message
    description = read_model_description(str(fmu_path(CLOSED_LOOP)))
    for flight in (flights[0], flights[2]):
        assert flight.history is not None
        expected = independent_offset(
            flight.sample.ambient.temperature_k, flight.sample.ambient.pressure_pa, description
        )
        assert abs(sample_metrics(flight.history, STUDY, expected).hold_offset_m - expected) < 1e-3


def test_the_ensembles_own_messages_reach_the_study() -> None:
    fmu = Fmu3(archive(fmu_path(ENSEMBLE)), "messages")
    try:
        fmu.configure_uint64("N", 2)
        assert status_of(fmu.slave.setFloat64, [fmu.vr["T_amb"]], [293.15, 1.0]) == 3
        said = fmu.problems()
        assert any("T_amb[2] = 1" in m and "223.15" in m for m in said), said
    finally:
        fmu.free()


SURVIVES_ITS_THREAD = """
import sys
from concurrent.futures import ThreadPoolExecutor
from hexa_uq.flight import Ambient, RunSettings, Sample, Timing
from hexa_uq.fmu.archive import CLOSED_LOOP, ENSEMBLE, FmuArchive, fmu_path
from hexa_uq.modes.ensemble import EnsembleRunner
from hexa_uq.signals import STUDY

fmus = {m: FmuArchive(fmu_path(m)) for m in (ENSEMBLE, CLOSED_LOOP)}
runner = EnsembleRunner(fmus, RunSettings("ensemble", STUDY, Timing(stop_s=15.0)))  # 1500 steps
pool = ThreadPoolExecutor(1)  # a Dask worker's executor thread
samples = [Sample(i, Ambient(290.0, 95000.0 + 10.0 * i)) for i in range(int(sys.argv[1]))]
flights = pool.submit(runner.fly_chunk, samples).result()
runner.close()  # freed while the thread that stepped it lives on
pool.shutdown()  # then that thread exits
print(" ".join(sorted({f.status for f in flights})))
"""


# 1 vehicle: one lane-group chunk on the caller's thread; 80: ten groups, whose
# 0.01 s steps (100 group steps) are worth two threads (model/src/sim/ensemble/threads.rs).
@pytest.mark.parametrize("vehicles", [1, 80])
def test_the_ensemble_instance_freed_before_its_stepping_thread_ends_leaves_the_process_alive(vehicles: int) -> None:
    """FMPy's freeInstance unloads the library while the thread that stepped
    the instance lives on; that thread's exit must not reach into it."""
    script = [sys.executable, "-c", SURVIVES_ITS_THREAD, str(vehicles)]
    done = subprocess.run(script, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, (done.returncode, done.stderr[-2000:])  # -11: a segmentation fault
    assert done.stdout.strip() == "ok"


def test_altitude_spread_is_much_larger_than_horizontal(closed_loop: StudyRun) -> None:
    altitude = band_width(closed_loop.directory, "r[3]")
    horizontal = max(band_width(closed_loop.directory, s) for s in ("r[1]", "r[2]"))
    print(f"{N} samples: altitude band {altitude:.3f} m, horizontal band {horizontal * 100:.2f} cm")
    assert altitude > 10 * horizontal
    assert closed_loop.results.summary["spread_95"]["altitude_m"] == pytest.approx(altitude, rel=1e-12)


def independent_offset(t: float, p: float, description: Any) -> float:
    """docs/model.md section 9, from the FMU's declared start values."""
    start = {v.name: float(v.start) for v in description.modelVariables if v.start is not None and v.type == "Real"}
    v, g, m_t, r_air, r_he, k1 = (start[n] for n in ("V", "g", "m_t", "R_air", "R_helium", "K1[3]"))

    def net(t_k: float, p_pa: float) -> float:
        return v * g * p_pa / (r_air * t_k) - (m_t + v * p_pa / (r_he * t_k)) * g

    t0, p0 = start["T_nom"], start["p_nom"]
    return (net(t, p) - net(t0, p0)) / ((m_t + v * p0 / (r_he * t0)) * k1)


def test_each_hold_offset_equals_the_static_formula(closed_loop: StudyRun) -> None:
    description = read_model_description(str(fmu_path(CLOSED_LOOP)))
    ensemble = xr.open_zarr(closed_loop.directory / "histories.zarr", consolidated=False)
    assert ensemble.sizes == {"sample": N, "time": 15001} and ensemble["r[3]"].attrs["units"] == "m"
    rows = samples_table(closed_loop.directory)
    worst = 0.0
    for row in rows:
        index, t, p = int(row["index"]), float(row["T_amb"]), float(row["p_amb"])
        z = ensemble["r[3]"].sel(sample=index)
        assert float(z["time"][-1]) == pytest.approx(150.0)
        measured = float(z[-1]) - 5.0
        expected = independent_offset(t, p, description)
        worst = max(worst, abs(measured - expected))
        assert abs(measured - expected) < 1e-3, (t, p, measured, expected)
        assert abs(float(row["predicted_hold_offset_m"]) - expected) < 1e-9
        assert abs(float(row["hold_offset_m"]) - measured) < 1e-12
    print(f"largest |hold offset - dF/(m K1_33)| over {N} samples: {worst:.1e} m")
    # The samples span a real range of offsets, so the check has teeth.
    offsets = [float(r["hold_offset_m"]) for r in rows]
    assert max(offsets) - min(offsets) > 0.5


def test_a_controller_told_the_ambient_holds_the_altitude_band_under_1cm(
    measured: StudyRun, closed_loop: StudyRun
) -> None:
    told, nominal = band_width(measured.directory, "r[3]"), band_width(closed_loop.directory, "r[3]")
    print(f"altitude band: nominal controller {nominal:.3f} m, measured-ambient controller {told * 100:.3f} cm")
    assert told < 0.01
    assert nominal > 0.5
    assert all(abs(float(r["hold_offset_m"])) < 1e-3 for r in samples_table(measured.directory))


def test_workers_load_the_fmus_once_and_reuse_one_runner(dask_client: Any, closed_loop: StudyRun) -> None:
    def counts(dask_worker: Any) -> list[dict[str, int]]:
        return [p.counts() for name, p in dask_worker.plugins.items() if name.startswith(PLUGIN_PREFIX)]

    per_worker = dask_client.run(counts)
    assert len(per_worker) == 2
    for found in per_worker.values():
        # One plugin (one set of archives) per worker; one runner per settings
        # (closed-loop nominal, closed-loop measured, cosim) however many samples it flew.
        assert found and all(c["runners"] <= 3 for c in found), found
    flown = sum(c["runners"] for found in per_worker.values() for c in found)
    assert flown < 3 * N


def hexa_uq(*args: str, **kwargs: Any) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(BIN / "hexa-uq"), *args], capture_output=True, text=True, timeout=300, **kwargs)


def test_a_samples_file_is_flown_row_for_row_and_a_bad_row_fails_alone(tmp_path: Path) -> None:
    # Inside the declared ranges, refused by the FMU (hover speed above omega_max).
    rows = [("293.15", "101325"), ("333.15", "50000"), ("303.15", "85000.5")]
    design = tmp_path / "doe.csv"
    design.write_text("T_amb,p_amb\n" + "".join(f"{t},{p}\n" for t, p in rows))
    out = tmp_path / "faults"
    done = hexa_uq("mc", "--samples", str(design), "--out", str(out), "--workers", "2", "--no-report")
    assert done.returncode == 0, done.stderr
    table = samples_table(out)
    assert [(float(r["T_amb"]), float(r["p_amb"])) for r in table] == [(float(t), float(p)) for t, p in rows]
    assert [r["status"] for r in table] == ["ok", "rejected", "ok"]
    # The FMU's own message, captured from its logger.
    assert "omega_max" in table[1]["message"], table[1]["message"]
    assert table[0]["message"] == table[2]["message"] == ""
    summary = json.loads((out / "summary.json").read_text())
    assert (summary["samples"], summary["succeeded"], summary["excluded"]) == (3, 2, 1)
    assert summary["excluded_samples"][0]["index"] == 1
    # The statistics exclude the failed sample: the final mean altitude is that of the other two.
    header, stats = statistics(out)
    final_z = [5.0 + float(table[i]["hold_offset_m"]) for i in (0, 2)]
    assert abs(stats[-1, header.index("r[3]_mean")] - np.mean(final_z)) < 1e-12
    assert "1 excluded" in done.stdout


def test_a_step_above_the_stable_limit_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "refused"
    assert main(["mc", "--mode", "cosim", "--step", "0.01", "--out", str(out), "--n", "2"]) == 2
    message = capsys.readouterr().err
    assert "refusing --step 0.01" in message and "9 ms" in message and "5 ms or less" in message
    assert main(["mc", "--mode", "cosim", "--step", "0.003", "--out", str(out), "--n", "2"]) == 2
    assert "must divide" in capsys.readouterr().err
    assert not out.exists()


def test_another_plan_in_the_same_directory_is_refused(dask_client: Any, tmp_path: Path) -> None:
    out = tmp_path / "study"
    assert fly(dask_client, out, plan(2)).flown == 2
    with pytest.raises(PlanMismatch, match="design"):
        fly(dask_client, out, plan(3))
    assert fly(dask_client, out, plan(2)).flown == 0


def group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def test_a_study_killed_part_way_resumes_and_flies_only_the_missing_samples(dask_client: Any, tmp_path: Path) -> None:
    n, out = 24, tmp_path / "killed"
    args = ["mc", "--n", str(n), "--seed", "3", "--out", str(out), "--workers", "1", "--no-report"]
    study = subprocess.Popen(
        [str(BIN / "hexa-uq"), *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    try:
        deadline = time.monotonic() + 120
        while len(list((out / "runs").glob("*.npz"))) < 4 and time.monotonic() < deadline and study.poll() is None:
            time.sleep(0.02)
        study.send_signal(signal.SIGKILL)
        study.wait(timeout=30)
        # Its cluster's processes notice and exit by themselves.
        deadline = time.monotonic() + 30
        while group_alive(study.pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        orphans = group_alive(study.pid)
    finally:
        if group_alive(study.pid):
            os.killpg(study.pid, signal.SIGKILL)
    assert not orphans, "worker processes outlived the killed study"
    killed_at = time.time()
    before = {int(p.stem) for p in (out / "runs").glob("*.npz")}
    assert 4 <= len(before) < n, f"killed after {len(before)} of {n} samples"
    resumed = hexa_uq(*args)
    assert resumed.returncode == 0, resumed.stderr
    assert f"{len(before)} samples on disk, flying {n - len(before)}" in resumed.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["flown_by_last_run"] == n - len(before)
    # Each sample records when it landed: those on disk at the kill were not flown again.
    landed = {int(p.stem): decode(p.read_bytes()).flown_at_s for p in (out / "runs").glob("*.npz")}
    assert sorted(landed) == list(range(n))
    assert {i for i, at in landed.items() if at < killed_at} == before
    assert not list((out / "runs").glob(".*.tmp"))
    # The same results as a study that was never interrupted.
    reference = tmp_path / "uninterrupted"
    fly(dask_client, reference, plan(n, seed=3, interval_s=STUDY_OUTPUT_INTERVAL_S))
    for name in ("statistics.csv", "samples.csv", "convergence.csv"):
        assert (out / name).read_text() == (reference / name).read_text(), name


@pytest.fixture
def dask_cluster(tmp_path: Path) -> Iterator[str]:
    """A real cluster: `dask scheduler` and two `dask worker` processes on 127.0.0.1."""
    scheduler_file = tmp_path / "scheduler.json"
    common = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "start_new_session": True}
    processes = [
        subprocess.Popen(
            [
                str(BIN / "dask"),
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                str(scheduler_file),
            ],
            **common,  # type: ignore[call-overload]
        )
    ]
    try:
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for _ in range(2):
            processes.append(
                subprocess.Popen(
                    [str(BIN / "dask"), "worker", address, "--host", "127.0.0.1", "--nthreads", "1", "--no-dashboard"],
                    **common,  # type: ignore[call-overload]
                )
            )
        from distributed import Client

        with Client(address, timeout=60) as client:
            client.wait_for_workers(2, timeout=60)
        yield address
    finally:
        if scheduler_file.exists():
            # Ask the scheduler to close itself and its workers; signal what is left.
            from distributed import Client

            with suppress(Exception), Client(json.loads(scheduler_file.read_text())["address"], timeout=10) as client:
                client.shutdown()
        for process in processes:
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()


def test_a_study_on_a_real_dask_cluster_equals_the_local_one(
    dask_cluster: str, closed_loop: StudyRun, tmp_path: Path
) -> None:
    out = tmp_path / "remote"
    args = ["--seed", "1", "--scheduler", dask_cluster, "--output-interval", "0.01", "--out", str(out), "--no-report"]
    done = hexa_uq("mc", "--n", str(N), *args)
    assert done.returncode == 0, done.stderr
    header, remote = statistics(out)
    header_local, local = statistics(closed_loop.directory)
    assert header == header_local
    assert np.array_equal(remote, local)  # bit for bit: same FMUs, same samples
    assert [r["T_amb"] for r in samples_table(out)] == [r["T_amb"] for r in samples_table(closed_loop.directory)]


def test_the_report_shows_our_spreads_beside_the_papers(closed_loop: StudyRun, measured: StudyRun) -> None:
    report = write_report(closed_loop.directory, compare=measured.directory)
    text = report.read_text()
    for paper in ("less than 5 cm", "about 70 cm", "less than 0.3 deg", "linear"):
        assert paper in text
    assert f"{band_width(closed_loop.directory, 'r[3]') * 100:.1f} cm" in text
    horizontal = max(band_width(closed_loop.directory, s) for s in ("r[1]", "r[2]"))
    assert f"{horizontal * 100:.2f} cm" in text
    links = [line.split("](", 1)[1].rstrip(")") for line in text.splitlines() if line.startswith("![")]
    assert len(links) >= 8
    for link in links:
        png = (report.parent / link).read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000, link
