"""The ensemble FMU as OpenTURNS functions (`hexa_uq.openturns`) against
`hexa-uq mc --mode ensemble`, and `hexa-uq surrogate`: the polynomial chaos's
held-out error, its leave-one-out error against brute force, its Sobol'
indices against Saltelli's and the static formula, the files it writes."""

from __future__ import annotations

import csv
import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import openturns as ot
import pytest
from test_uq_sensitivity import formula_indices

from hexa_uq.analysis import chaos
from hexa_uq.cli import main
from hexa_uq.modes.ensemble import EnsembleRunner
from hexa_uq.modes.ensemble_points import EnsemblePoints
from hexa_uq.openturns import ensemble_field_function, ensemble_function, input_distribution, paper_inputs
from hexa_uq.output.report import surrogate_section
from hexa_uq.samplers.box import P_RANGE_PA, T_RANGE_K

N_MC = 10
HELD_OUT_BOUND = 1e-3  # relative RMSE of the expansion on held-out runs (measured: 2e-6 and 3e-5 of the std)


@pytest.fixture(scope="module")
def points() -> Iterator[EnsemblePoints]:
    with EnsemblePoints() as flyer:
        yield flyer


@pytest.fixture(scope="module")
def mc_study(tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, str]]:
    """`hexa-uq mc --mode ensemble` (in this process): its samples.csv rows."""
    out = tmp_path_factory.mktemp("mc")
    assert main(["mc", "--mode", "ensemble", "--n", str(N_MC), "--seed", "5", "--out", str(out), "--no-report"]) == 0
    with (out / "samples.csv").open(newline="") as f:
        return list(csv.DictReader(f))


def test_the_ensemble_function_equals_hexa_uq_mc_bit_for_bit(
    points: EnsemblePoints, mc_study: list[dict[str, str]]
) -> None:
    inputs = np.array([[float(r["T_amb"]), float(r["p_amb"])] for r in mc_study])
    expected = np.array([[float(r["hold_offset_m"]), float(r["peak_horizontal_error_m"])] for r in mc_study])
    function = ensemble_function(points)
    assert list(function.getInputDescription()) == ["T_amb", "p_amb"]
    assert list(function.getOutputDescription()) == ["hold_offset_m", "peak_horizontal_error_m"]
    found = np.asarray(function(ot.Sample(inputs)))
    # samples.csv holds repr(float): the same flights give the same bits.
    assert np.array_equal(found, expected)
    # The inputs named in the other order: the columns are swapped back before flying.
    swapped = ensemble_function(points, input_names=("p_amb", "T_amb"))
    assert np.array_equal(np.asarray(swapped(ot.Sample(inputs[:, ::-1]))), expected)
    # One point alone is the same mission.
    assert np.array_equal(np.asarray(function(list(inputs[3]))), expected[3])


def test_a_sample_evaluation_flies_the_whole_sample_in_one_instance_call(
    points: EnsemblePoints, monkeypatch: pytest.MonkeyPatch
) -> None:
    chunks: list[int] = []
    original = EnsembleRunner.fly_chunk

    def counted(self: EnsembleRunner, samples: Any) -> Any:
        chunks.append(len(samples))
        return original(self, samples)

    monkeypatch.setattr(EnsembleRunner, "fly_chunk", counted)
    sample = input_distribution().getSample(7)
    ensemble_function(points)(sample)
    ensemble_field_function(points)(sample)
    assert chunks == [7, 7]


def test_the_field_function_gives_the_errors_whose_end_and_peak_are_the_metrics(points: EnsemblePoints) -> None:
    inputs = np.array([[280.0, 80000.0], [300.0, 100000.0], [310.0, 90000.0]])
    metrics = np.asarray(ensemble_function(points)(ot.Sample(inputs)))
    field_function = ensemble_field_function(points)
    grid = field_function.getOutputMesh()
    assert grid.getVerticesNumber() == 15001
    assert grid.getVertices()[1, 0] == 0.01 and grid.getVertices()[15000, 0] == pytest.approx(150.0)
    fields = field_function(ot.Sample(inputs))
    assert fields.getSize() == 3
    for i in range(3):
        values = np.asarray(fields[i])
        assert values.shape == (15001, 2)
        assert values[-1, 0] == metrics[i, 0]  # z - zbar at t_f = 150 s
        assert values[:, 1].max() == metrics[i, 1]  # the peak of |(r - rbar)_xy|
        assert values[0, 0] == 0.0  # the mission starts on its reference
    # Warmer and lower pressure: less lift, the airship hangs lower.
    assert np.asarray(fields[2])[-1, 0] < np.asarray(fields[1])[-1, 0]


def test_a_point_outside_the_declared_range_is_refused_before_flying(points: EnsemblePoints) -> None:
    before = points.runs
    with pytest.raises(ValueError, match="outside the FMU's declared ranges"):
        points.metrics([[293.15, 101325.0], [500.0, 101325.0]])
    assert points.runs == before


def test_the_inputs_must_be_the_ensembles_two() -> None:
    with pytest.raises(ValueError, match="T_amb and p_amb"):
        input_distribution([*paper_inputs(), ("m_t", paper_inputs()[0][1])])


@pytest.fixture(scope="module")
def surrogate(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """`hexa-uq sensitivity --base 16` and `hexa-uq surrogate` beside it (small: 64 + 30 + 60 missions)."""
    base = tmp_path_factory.mktemp("surrogate")
    assert main(["sensitivity", "--mode", "ensemble", "--base", "16", "--out", str(base / "sensitivity")]) == 0
    arguments = ["surrogate", "--out", str(base / "surrogate"), "--n", "30", "--degree", "3", "--held-out", "60"]
    assert main([*arguments, "--sensitivity", str(base / "sensitivity")]) == 0
    return base / "surrogate"


def read_runs(directory: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    with (directory / "surrogate_samples.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    parts = {}
    for part in ("design", "held_out"):
        chosen = [r for r in rows if r["set"] == part]
        inputs = np.array([[float(r["T_amb"]), float(r["p_amb"])] for r in chosen])
        outputs = np.array([[float(r["hold_offset_m"]), float(r["peak_horizontal_error_m"])] for r in chosen])
        parts[part] = (inputs, outputs)
    return parts


def test_the_surrogate_writes_its_files(surrogate: Path) -> None:
    result = json.loads((surrogate / "surrogate.json").read_text())
    assert result["design"]["runs"] == 30 and result["held_out"]["runs"] == 60 and result["basis_size"] == 10
    assert (surrogate / "figures" / "surrogate.png").read_bytes()[:4] == b"\x89PNG"
    text = (surrogate / "surrogate.md").read_text()
    assert "| final altitude error |" in text and "figures/surrogate.png" in text
    runs = read_runs(surrogate)
    assert runs["design"][0].shape == (30, 2) and runs["held_out"][0].shape == (60, 2)
    # The held-out sample is not the design.
    assert not np.isin(runs["held_out"][0][:, 0], runs["design"][0][:, 0]).any()


def test_the_surrogate_predicts_held_out_runs_and_a_fit_on_shuffled_outputs_does_not(surrogate: Path) -> None:
    result = json.loads((surrogate / "surrogate.json").read_text())
    for summary in result["outputs"]:
        print(summary["label"], summary["held_out"], summary["leave_one_out"])
        assert summary["held_out"]["relative_rmse"] < HELD_OUT_BOUND
        assert summary["held_out"]["relative_max_abs"] < 10 * HELD_OUT_BOUND
        assert summary["leave_one_out"]["q2"] > 1 - HELD_OUT_BOUND**2
    runs = read_runs(surrogate)
    (x, y), (x_held, y_held) = runs["design"], runs["held_out"]
    distribution = input_distribution()
    shuffled = np.random.default_rng(3).permutation(y[:, 0])
    broken = chaos.held_out_errors(chaos.predict(chaos.fit(x, shuffled, distribution, 3), x_held), y_held[:, 0])
    assert broken.relative_rmse > 100 * HELD_OUT_BOUND
    honest = chaos.held_out_errors(chaos.predict(chaos.fit(x, y[:, 0], distribution, 3), x_held), y_held[:, 0])
    assert honest.relative_rmse == pytest.approx(result["outputs"][0]["held_out"]["relative_rmse"], rel=1e-9)


def formula_std_m() -> float:
    """The std of the static hold offset dF / (m K1_33) (Table 1-2) over the uniform T-p box, by quadrature."""
    v, g, m_t, r_air, r_he, k1 = 5.3, 9.81, 9.392, 286.9, 2077.0, 0.7
    t, p = np.meshgrid(np.linspace(*T_RANGE_K, 801), np.linspace(*P_RANGE_PA, 801), indexing="ij")
    net = v * g * p / (r_air * t) - (m_t + v * p / (r_he * t)) * g
    return float((net / ((m_t + v * 101325.0 / (r_he * 293.15)) * k1)).std())


def test_the_pce_moments_are_the_sample_mean_and_the_formulas_spread(surrogate: Path) -> None:
    result = json.loads((surrogate / "surrogate.json").read_text())
    _, y_held = read_runs(surrogate)["held_out"]
    for j, summary in enumerate(result["outputs"]):
        standard_error = y_held[:, j].std(ddof=1) / np.sqrt(len(y_held))
        assert abs(summary["pce_mean"] - y_held[:, j].mean()) < 4 * standard_error
    # Each flown hold offset is the static formula's within 1 mm (test_uq_study.py): so is the spread.
    assert abs(result["outputs"][0]["pce_std"] - formula_std_m()) < 5e-3


def test_the_pce_indices_are_a_variance_decomposition_and_agree_with_saltelli_and_the_formula(surrogate: Path) -> None:
    result = json.loads((surrogate / "surrogate.json").read_text())
    formula = formula_indices()
    for summary in result["outputs"]:
        rows = {(r["parameter"], r["index"]): r for r in summary["indices"]}
        first = [rows[(p, "S1")]["pce"] for p in ("T_amb", "p_amb")]
        assert all(0.0 <= s <= 1.0 for s in first) and sum(first) <= 1.0 + 1e-12
        for parameter in ("T_amb", "p_amb"):
            s1, st = rows[(parameter, "S1")], rows[(parameter, "ST")]
            assert st["pce"] >= s1["pce"] - 1e-12 and st["pce"] <= 1.0 + 1e-12
            for row in (s1, st):
                low, high = row["pce_interval"]
                # Saltelli's estimate on the same model, within its 95 % interval of the PCE's.
                assert abs(row["pce"] - row["saltelli"]) <= row["saltelli_half_width"] + (high - low)
                assert row["saltelli_runs_for_target_width"] > row["pce_runs_for_target_width"]
        if summary["output"] == "hold_offset_m":  # nearly the static formula dF / (m K1_33), section 9
            for parameter, expected in formula.items():
                assert abs(rows[(parameter, "S1")]["pce"] - expected) < 0.01


def test_the_leave_one_out_error_equals_brute_force_refits(surrogate: Path) -> None:
    (x, y), _ = read_runs(surrogate).values()
    x, output = x[:20], y[:20, 1]  # degree 2 on 20 runs: residuals well above rounding
    distribution = input_distribution()
    fast = chaos.leave_one_out_mse(chaos.fit(x, output, distribution, 2))
    errors = []
    for i in range(len(x)):
        keep = np.arange(len(x)) != i
        errors.append(chaos.predict(chaos.fit(x[keep], output[keep], distribution, 2), x[i : i + 1])[0] - output[i])
    brute = float(np.mean(np.square(errors)))
    assert brute > 1e-12
    assert fast == pytest.approx(brute, rel=1e-8)
    # Not the training error, which is smaller.
    training = float(np.mean((chaos.predict(chaos.fit(x, output, distribution, 2), x) - output) ** 2))
    assert training < 0.9 * brute


def test_the_report_section_shows_the_surrogates_numbers(surrogate: Path) -> None:
    result = json.loads((surrogate / "surrogate.json").read_text())
    text = "\n".join(surrogate_section(surrogate, surrogate.parent))
    q2 = result["outputs"][0]["leave_one_out"]["q2"]
    assert f"| final altitude error | {1 - q2:.2e} |" in text
    assert "surrogate/figures/surrogate.png" in text


def test_a_design_too_small_for_the_degree_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["surrogate", "--out", str(tmp_path), "--n", "9", "--degree", "3"]) == 2
    assert "10 terms" in capsys.readouterr().err


def test_any_scipy_distribution_plugs_into_the_expansion() -> None:
    """Normal T and triangular p (scipy.stats, as `--uncertain` gives them): on a linear
    function the expansion's mean, variance and indices are the closed-form ones."""
    from scipy import stats

    inputs = [("T_amb", stats.norm(293.15, 5.0)), ("p_amb", stats.triang(0.3, loc=80000.0, scale=20000.0))]
    distribution = input_distribution(inputs)
    assert list(distribution.getDescription()) == ["T_amb", "p_amb"]
    unit = np.random.default_rng(2).random((40, 2))
    x = np.column_stack([frozen.ppf(unit[:, j]) for j, (_, frozen) in enumerate(inputs)])
    b, c = -0.03, 4e-5  # m/K, m/Pa
    y = 1.0 + b * x[:, 0] + c * x[:, 1]
    result = chaos.fit(x, y, distribution, 2)
    mean, variance = chaos.mean_and_variance(result)
    parts = (b**2 * inputs[0][1].var(), c**2 * inputs[1][1].var())
    assert mean == pytest.approx(1.0 + b * inputs[0][1].mean() + c * inputs[1][1].mean(), rel=1e-9)
    assert variance == pytest.approx(sum(parts), rel=1e-6)
    found = chaos.sobol_indices(result)
    for j, part in enumerate(parts):
        assert found["S1"][j] == pytest.approx(part / sum(parts), abs=1e-6)
        assert found["ST"][j] == pytest.approx(part / sum(parts), abs=1e-6)
