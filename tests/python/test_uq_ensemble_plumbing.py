"""The ensemble mode's plumbing and the convergence study's arithmetic, without
an FMU: chunking, where FMI 3.0 puts each vehicle's elements (row-major),
how a diverged vehicle is recorded, the refusal of a measured-ambient
controller, the recording loop on a stand-in instance, band widths against
a known distribution."""

from __future__ import annotations

import ctypes
from pathlib import Path
from types import SimpleNamespace
from typing import Any, ClassVar

import numpy as np
import pytest
from SALib.sample import sobol as sobol_design

from hexa_uq.analysis.convergence import band_widths, prefix_bases, sample_counts
from hexa_uq.analysis.sobol_indices import problem
from hexa_uq.cli import main
from hexa_uq.flight import ALTITUDE_LOST, DIVERGED, FAILED, OK, Ambient, RunSettings, Sample, Timing
from hexa_uq.modes.ensemble import (
    ChunkOutcome,
    EnsembleFailure,
    OutputLayout,
    default_chunk,
    element_of,
    flights_of,
    record,
)
from hexa_uq.samplers.box import Box
from hexa_uq.signals import STUDY
from hexa_uq.study.cluster import chunks
from hexa_uq.study.pipeline import check_memory, chunk_size


def samples(n: int) -> list[Sample]:
    return [Sample(i, Ambient(280.0 + i, 90000.0 + i)) for i in range(n)]


def test_chunks_cover_the_samples_in_order_and_the_last_is_shorter() -> None:
    parts = chunks(samples(8), 3)
    assert [len(p) for p in parts] == [3, 3, 2]
    assert [s.index for p in parts for s in p] == list(range(8))
    with pytest.raises(ValueError, match="at least 1"):
        chunks(samples(2), 0)


def test_only_the_ensemble_is_chunked_and_its_chunks_fit_the_memory_bound() -> None:
    closed_loop, ensemble = RunSettings("closed-loop", STUDY), RunSettings("ensemble", STUDY)
    assert chunk_size(closed_loop, 100, 2) == 1
    assert chunk_size(ensemble, 100, 2) == 50  # spread over the workers
    assert chunk_size(ensemble, 100, 1, requested=7) == 7
    biggest = chunk_size(ensemble, 10**6, 1)
    assert biggest == default_chunk(ensemble)
    # 15001 instants x 14 signals x 8 bytes, twice (the FMU's values and the records), within 512 MiB.
    assert biggest * 15001 * 14 * 8 * 2 <= 512 * 2**20 < (biggest + 1) * 15001 * 14 * 8 * 2
    with pytest.raises(ValueError, match="--chunk"):
        chunk_size(ensemble, 10, 1, requested=0)


def fake_archive() -> Any:
    """A description with N (vr 1), r[N,3] (vr 10), phi[N] (vr 11), an input u[N] (vr 12)."""
    size = SimpleNamespace(valueReference=1, start=None)
    variables = [
        SimpleNamespace(name="N", causality="structuralParameter", dimensions=[]),
        SimpleNamespace(name="r", causality="output", dimensions=[size, SimpleNamespace(valueReference=None, start=3)]),
        SimpleNamespace(name="phi", causality="output", dimensions=[size]),
        SimpleNamespace(name="u", causality="input", dimensions=[size]),
    ]
    return SimpleNamespace(
        model="Fake",
        description=SimpleNamespace(modelVariables=variables),
        value_references={"N": 1, "r": 10, "phi": 11, "u": 12},
    )


def test_each_vehicles_elements_are_found_row_major() -> None:
    assert element_of("r[2]") == ("r", 1) and element_of("phi") == ("phi", 0)
    layout = OutputLayout.of(fake_archive(), ("phi", "r_ref[1]", "r[3]", "r[1]"), ("r_ref[1]",))
    assert layout.arrays == ("phi", "r") and layout.widths == (1, 3)
    assert layout.from_reference == (1,)
    assert layout.values(4) == 4 * (1 + 3)
    # phi[0..3] come first (4 values), then r row-major: r[i, j] at 4 + 3 i + j.
    assert layout.gather(4).tolist() == [[0, 6, 4], [1, 9, 7], [2, 12, 10], [3, 15, 13]]
    with pytest.raises(ValueError, match="no output 'u'"):
        OutputLayout.of(fake_archive(), ("u",), ())


def test_a_diverged_vehicle_is_a_failed_sample_and_the_others_keep_their_records() -> None:
    histories = np.arange(3 * 5 * 2, dtype=float).reshape(3, 5, 2)
    outcome = ChunkOutcome(histories, [None, 12.34, None], ["vehicle 1 diverged at t = 12.34 s: state not finite"])
    flights = flights_of(samples(3), outcome)
    assert [f.status for f in flights] == [OK, DIVERGED, OK]
    assert flights[1].history is None
    assert "vehicle 1 of 3" in flights[1].message and "12.34 s" in flights[1].message
    assert "state not finite" in flights[1].message
    assert flights[0].history is not None and flights[2].history is not None
    assert np.array_equal(flights[0].history, histories[0]) and np.array_equal(flights[2].history, histories[2])
    assert flights[2].message == ""


def test_regression_a_vehicle_that_lost_its_altitude_is_a_failed_mission_with_the_fmus_reason() -> None:
    histories = np.zeros((3, 5, 2))
    said = "vehicle 2: the vertical force command F_cmd_G[3] has been at its bound F_max[3] = 54.6 N since t = 3 s"
    outcome = ChunkOutcome(histories, [None, None, None], [said], [None, None, 13.0])
    flights = flights_of(samples(3), outcome)
    assert [f.status for f in flights] == [OK, OK, ALTITUDE_LOST]
    assert flights[2].history is None
    message = flights[2].message
    assert "mission failed (vehicle 2 of 3" in message and "by t = 13.00 s" in message, message
    assert "thrust_saturated became true" in message and "F_max[3] = 54.6 N" in message, message


def test_the_ensemble_refuses_a_controller_told_each_ambient(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "refused"
    args = ["mc", "--mode", "ensemble", "--controller-ambient", "measured", "--n", "2", "--out", str(out)]
    assert main(args) == 2
    message = capsys.readouterr().err
    assert "cannot fly --controller-ambient measured" in message and "share" in message
    assert "--mode closed-loop" in message
    assert not out.exists()


def test_sample_counts_climb_in_half_decades_to_n() -> None:
    assert sample_counts(10_000) == [10, 30, 100, 300, 1000, 3000, 10_000]
    assert sample_counts(12) == [10, 12]
    assert sample_counts(5) == [5]


def test_band_widths_of_a_uniform_sample_approach_095_and_their_interval_shrinks() -> None:
    values = np.random.default_rng(7).random(10_000)
    rows = band_widths(values, [30, 300, 10_000], seed=1)
    final = rows[-1]
    # U(0, 1): the 2.5th and 97.5th percentiles are 0.025 and 0.975.
    assert abs(final["width"] - 0.95) < 0.01
    assert final["low"] < 0.95 < final["high"]
    spans = [r["high"] - r["low"] for r in rows]
    assert spans[0] > spans[1] > spans[2]
    # A quantile's error falls as n^-1/2: 300 -> 10^4 samples shrinks the interval about 5.8 times.
    assert 3.0 < spans[1] / spans[2] < 12.0


def test_the_prefixes_of_a_saltelli_design_are_the_smaller_designs() -> None:
    assert prefix_bases(128) == [16, 32, 64, 128]
    box = Box()
    big = sobol_design.sample(problem(box), 128, calc_second_order=False, scramble=True, seed=3)
    small = sobol_design.sample(problem(box), 32, calc_second_order=False, scramble=True, seed=3)
    assert np.array_equal(big[: 4 * 32], small)


class SteppedFake:
    """Stands in for an initialized FMI 3.0 instance of `n` vehicles: every
    value read is the number of steps taken; vehicle `stops` is flagged
    diverged, with a Warning, in step `at_step`; a step may return `status`."""

    vr: ClassVar[dict[str, int]] = {"phi": 11, "r": 10, "diverged": 9}
    instance = 0

    def __init__(self, n: int, stops: int, at_step: int, status: int = 1) -> None:
        self.n, self.stops, self.at_step, self.status = n, stops, at_step, status
        self.steps, self.flags = 0, (ctypes.c_bool * n)()

    def step(self, time_s: float, step_s: float) -> int:
        self.steps += 1
        if self.steps == self.at_step:
            self.flags[self.stops] = True
            return self.status
        return 0

    def get_float64(self, instance: int, vrs: Any, nvr: int, address: int, count: int) -> int:
        values = np.full(count, float(self.steps))
        ctypes.memmove(address, values.ctypes.data, values.nbytes)
        return 0

    def get_boolean(self, instance: int, vrs: Any, nvr: int, address: int, count: int) -> int:
        ctypes.memmove(address, ctypes.addressof(self.flags), count)
        return 0

    def problems(self) -> list[str]:
        return [f"vehicle {self.stops}: state not finite"]


def test_the_step_that_stops_a_vehicle_is_noted_and_the_recording_goes_on() -> None:
    layout = OutputLayout.of(fake_archive(), ("phi", "r[1]"), ())
    fake = SteppedFake(n=3, stops=2, at_step=4)
    records, diverged_at, _ = record(fake, layout, Timing(stop_s=0.1), 3)  # type: ignore[arg-type]
    assert records.shape == (11, 3 * 4)
    assert np.array_equal(records[:, 0], np.arange(11.0))  # read after every step, stored at its instant
    assert diverged_at[:2] == [None, None]
    assert diverged_at[2] == pytest.approx(0.04)  # the end of the 4th step


def test_a_step_that_discards_or_fails_fails_the_whole_chunk() -> None:
    layout = OutputLayout.of(fake_archive(), ("phi",), ())
    for status, kind in ((2, DIVERGED), (3, FAILED)):
        with pytest.raises(EnsembleFailure) as failure:
            record(SteppedFake(3, 0, at_step=2, status=status), layout, Timing(stop_s=0.1), 3)  # type: ignore[arg-type]
        assert failure.value.status == kind
        assert "t = 0.01 s" in str(failure.value) and "vehicle 0: state not finite" in str(failure.value)


def test_a_study_whose_histories_cannot_fit_in_memory_is_refused_before_flying(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    settings, memory = RunSettings("ensemble", STUDY), 23 * 2**30
    check_memory(settings, 1000, memory)  # 1000 x 15001 x 14 x 8 B = 1.7 GB, three times: fits
    with pytest.raises(ValueError, match=r"hexa-uq convergence --n 10000"):
        check_memory(settings, 10_000, memory)  # 17 GB of histories
    out = tmp_path / "huge"
    assert main(["mc", "--mode", "ensemble", "--n", "1000000", "--out", str(out)]) == 2
    assert "refusing 1000000 samples" in capsys.readouterr().err
    assert not out.exists()
