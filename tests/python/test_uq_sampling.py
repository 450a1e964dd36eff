"""The study's design: samplers stay in the box, Latin hypercube and Sobol'
stratify, seeds reproduce, a samples file is read row for row."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_uq.flight import Sample
from hexa_uq.samplers.box import P_RANGE_PA, T_RANGE_K, Box
from hexa_uq.samplers.registry import SAMPLERS, draw, unit_points
from hexa_uq.study.design import read_samples


def as_array(samples: list[Sample]) -> np.ndarray:
    return np.array([[s.ambient.temperature_k, s.ambient.pressure_pa] for s in samples])


def test_the_default_box_is_the_papers() -> None:
    # 0..40 degC; 0.7739..1 atm (Section 5.1; 78417 Pa is the rounding of 78415.4 Pa).
    assert T_RANGE_K == (273.15, 313.15)
    assert abs(P_RANGE_PA[0] - 0.7739 * 101325.0) < 2.0 and P_RANGE_PA[1] == 101325.0


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_samples_lie_in_the_box_and_fill_it(sampler: str) -> None:
    box = Box((280.0, 300.0), (80000.0, 90000.0))
    points = as_array(draw(sampler, 256, 7, box))
    assert points.shape == (256, 2)
    assert np.all((points[:, 0] >= 280.0) & (points[:, 0] <= 300.0))
    assert np.all((points[:, 1] >= 80000.0) & (points[:, 1] <= 90000.0))
    # Uniform on the box: every quarter of each range holds about a quarter of the points.
    for column, (low, high) in ((0, box.temperature_k), (1, box.pressure_pa)):
        counts = np.histogram(points[:, column], bins=4, range=(low, high))[0]
        assert np.all(np.abs(counts - 64) < 25), counts


@pytest.mark.parametrize("n", [1, 7, 50])
def test_latin_hypercube_has_one_point_per_stratum_in_each_dimension(n: int) -> None:
    box = Box()
    points = as_array(draw("lhs", n, 3, box))
    for column, (low, high) in ((0, box.temperature_k), (1, box.pressure_pa)):
        strata = np.floor((points[:, column] - low) / (high - low) * n).astype(int)
        assert sorted(strata) == list(range(n))


def test_plain_monte_carlo_does_not_stratify() -> None:
    # The check above is not vacuous: 50 plain MC points miss some of 50 strata.
    strata = np.floor(unit_points("mc", 50, 3)[:, 0] * 50).astype(int)
    assert len(set(strata)) < 50


def test_scrambled_sobol_balances_each_dimension_at_powers_of_two() -> None:
    points = unit_points("sobol", 64, 11)
    for column in (0, 1):
        assert sorted(np.floor(points[:, column] * 64).astype(int)) == list(range(64))


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_the_same_seed_gives_the_same_samples(sampler: str) -> None:
    a, b, c = (as_array(draw(sampler, 32, seed, Box())) for seed in (5, 5, 6))
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_unknown_sampler_and_empty_study_are_refused() -> None:
    with pytest.raises(ValueError, match="unknown sampler"):
        unit_points("halton", 4, 1)
    with pytest.raises(ValueError, match="at least 1"):
        unit_points("mc", 0, 1)
    with pytest.raises(ValueError, match="positive"):
        Box((300.0, 280.0), P_RANGE_PA)


def test_a_samples_file_is_read_row_for_row(tmp_path: Path) -> None:
    path = tmp_path / "doe.csv"
    path.write_text("p_amb,T_amb,comment\n90000,280.5,a\n101325,313.15,b\n80000.25,273.15,c\n")
    samples = read_samples(path)
    assert [s.index for s in samples] == [0, 1, 2]
    assert as_array(samples).tolist() == [[280.5, 90000.0], [313.15, 101325.0], [273.15, 80000.25]]


def test_a_samples_file_without_the_columns_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "bad.csv"
    path.write_text("T,p\n280,90000\n")
    with pytest.raises(ValueError, match="T_amb"):
        read_samples(path)
    path.write_text("T_amb,p_amb\n280,lots\n")
    with pytest.raises(ValueError, match="line 2"):
        read_samples(path)
