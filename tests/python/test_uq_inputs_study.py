"""Uncertain inputs in flown studies: an uncertain m_t reaches the FMU (the
hover force command moves by the weight it adds) and is recorded in
samples.csv and study.json; a resume with another --uncertain set is
refused; a design outside the declared range and an ensemble study of a
shared parameter are refused before anything flies; the site-altitude
model flies and the report sets its bands beside the paper's box."""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from hexa_uq.cli import main
from hexa_uq.flight import Ambient, RunSettings
from hexa_uq.fmu.archive import default_fmu_dir
from hexa_uq.samplers import barometric
from hexa_uq.signals import STUDY
from hexa_uq.study.nominal import fly_once

NOMINAL_MASS_KG = 9.392  # Table 1's m_t, HexaAirship.fmu's start value
GRAVITY = 9.81  # the FMU's g (docs/model.md Table 1)


def rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def nominal_force_command_n() -> float:
    """F_cmd at the end of the mission at the nominal m_t and ambient."""
    history = fly_once(RunSettings("closed-loop", STUDY), default_fmu_dir(), Ambient(293.15, 101325.0))
    return float(history[-1, STUDY.index("F_cmd")])


MASS_STUDY = [
    "--n", "4", "--seed", "3", "--ambient", "nominal", "--store-signals", "all",
    "--uncertain", "m_t=normal(10.0,0.3)", "--no-report",
]  # fmt: skip


def test_an_uncertain_mass_reaches_the_fmu_and_is_recorded(tmp_path: Path, nominal_force_command_n: float) -> None:
    out = tmp_path / "mass"
    assert main(["mc", "--out", str(out), *MASS_STUDY]) == 0
    table = rows(out / "samples.csv")
    assert list(table[0])[:4] == ["index", "T_amb", "p_amb", "m_t"]
    masses = np.array([float(r["m_t"]) for r in table])
    assert all(r["status"] == "ok" for r in table)
    assert len(set(masses)) == 4 and np.all(np.abs(masses - 10.0) < 5 * 0.3)
    assert {(float(r["T_amb"]), float(r["p_amb"])) for r in table} == {(293.15, 101325.0)}
    # The controller holds the altitude of a heavier vehicle with m g - F_b more force (docs/model.md
    # section 2): F_cmd at the end of the final hold is up by (m_t - 9.392 kg) g, sample by sample.
    with xr.open_zarr(out / "histories.zarr", consolidated=False) as histories:
        force = histories["F_cmd"].values[:, -1]
        assert list(histories["sample"].values) == [int(r["index"]) for r in table]
    np.testing.assert_allclose(force - nominal_force_command_n, (masses - NOMINAL_MASS_KG) * GRAVITY, atol=2e-3)
    # The controller's design model has the same m_t (one parameter in HexaAirship.fmu): no altitude offset.
    assert max(abs(float(r["hold_offset_m"])) for r in table) < 1e-3
    # study.json: the input, its distribution, arguments and unit, and the drawn rows.
    plan = json.loads((out / "study.json").read_text())
    inputs = plan["design"]["source"]["inputs"]
    assert inputs["ambient"] == "nominal" and inputs["fixed"] == {"T_amb": 293.15, "p_amb": 101325.0}
    assert inputs["inputs"] == [
        {
            "name": "m_t",
            "distribution": "normal",
            "arguments": {"mean": 10.0, "std": 0.3},
            "scipy": "scipy.stats.norm(loc=mean, scale=std)",
            "unit": "kg",
        }
    ]
    assert plan["design"]["parameters"] == {"names": ["m_t"], "rows": [[m] for m in masses]}


def test_cosim_sets_an_uncertain_parameter_in_the_plant_and_the_controller_alike(
    tmp_path: Path, nominal_force_command_n: float
) -> None:
    out = tmp_path / "cosim"
    args = ["mc", "--out", str(out), "--mode", "cosim", "--step", "0.005", *MASS_STUDY[:2], *MASS_STUDY[4:]]
    assert main(args) == 0
    table = rows(out / "samples.csv")
    masses = np.array([float(r["m_t"]) for r in table])
    with xr.open_zarr(out / "histories.zarr", consolidated=False) as histories:
        force = histories["F_cmd"].values[:, -1]
    # The plant's weight (the force moves by (m_t - 9.392 kg) g) and the controller's model of it (its
    # feed-forward matches, so no altitude offset: a controller left at 9.392 kg would sag by dm g / (m K1_33)).
    np.testing.assert_allclose(force - nominal_force_command_n, (masses - NOMINAL_MASS_KG) * GRAVITY, atol=1e-2)
    assert max(abs(float(r["hold_offset_m"])) for r in table) < 1e-3


def test_a_resume_with_another_uncertain_set_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "mass"
    assert main(["mc", "--out", str(out), *MASS_STUDY]) == 0
    assert main(["mc", "--out", str(out), *MASS_STUDY]) == 0
    assert "resuming" in capsys.readouterr().out
    other = [*MASS_STUDY[:-2], "m_t=normal(10.0,0.2)", "--no-report"]
    assert main(["mc", "--out", str(out), *other]) == 2
    assert "holds a study with other design" in capsys.readouterr().err
    more = [*MASS_STUDY, "--uncertain", "V=triangular(5.2,5.3,5.4)"]
    assert main(["mc", "--out", str(out), *more]) == 2
    assert "holds a study with other design" in capsys.readouterr().err


def test_drawn_values_outside_the_declared_range_refuse_the_study_before_it_flies(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # normal(0.3, 0.5) is unbounded: checked by its draws, about a third of which fall below m_t's 0.1 kg.
    out = tmp_path / "light"
    args = ["mc", "--out", str(out), "--n", "30", "--ambient", "nominal", "--uncertain", "m_t=normal(0.3,0.5)"]
    assert main(args) == 2
    error = capsys.readouterr().err
    found = re.search(r"(\d+) value\(s\) of the design lie outside.*?sample (\d+): m_t = ([-\d.e]+) is outside", error)
    assert found is not None, error
    assert 1 <= int(found[1]) <= 30 and float(found[3]) < 0.1
    assert "[0.1, 1000] kg of m_t declared by HexaAirship.fmu" in error
    assert not (out / "study.json").exists() and not (out / "runs").exists()


@pytest.mark.parametrize("command", ["mc", "sensitivity", "convergence"])
def test_the_ensemble_mode_refuses_a_shared_parameter_and_names_the_modes_that_fly_it(
    command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / command
    args = [command, "--out", str(out), "--mode", "ensemble", "--uncertain", "m_t=normal(9.392,0.05)"]
    assert main(args) == 2
    error = capsys.readouterr().err
    assert "cannot vary m_t" in error and "shared by all vehicles" in error
    assert "--mode closed-loop, cosim" in error
    assert not out.exists()


def test_an_unknown_distribution_is_refused_by_the_command_line(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["mc", "--out", "unused", "--uncertain", "m_t=gauss(9.392,0.05)"])
    assert stop.value.code == 2
    assert "unknown distribution 'gauss'" in capsys.readouterr().err


def test_the_help_lists_every_distribution_and_its_scipy_mapping(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["mc", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for signature in (
        "uniform(low,high)",
        "normal(mean,std)",
        "truncnorm(mean,std,low,high)",
        "lognormal(mu,sigma)",
        "triangular(low,mode,high) = scipy.stats.triang(c=(mode-low)/(high-low), loc=low, scale=high-low)",
        "beta(alpha,beta,low,high)",
    ):
        assert signature in text, signature


def test_the_site_altitude_model_flies_and_the_report_compares_it_with_the_box(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    site, box = tmp_path / "site", tmp_path / "box"
    common = ["--mode", "ensemble", "--n", "32", "--seed", "2", "--sampler", "sobol", "--no-report"]
    assert main(["mc", "--out", str(site), "--ambient", "site-altitude", *common]) == 0
    assert main(["mc", "--out", str(box), *common]) == 0
    table = rows(site / "samples.csv")
    t, p = (np.array([float(r[k]) for r in table]) for k in ("T_amb", "p_amb"))
    # Each row's p is the barometric pressure of an altitude in [0, 2000] m at the row's T.
    altitude = t / barometric.LAPSE_K_PER_M * (1 - (p / barometric.SEA_LEVEL_PA) ** (1 / barometric.EXPONENT))
    assert np.all((altitude > -1e-6) & (altitude < 2000.0 + 1e-6)) and altitude.max() > 1500.0
    plan = json.loads((site / "study.json").read_text())
    assert plan["design"]["source"]["inputs"]["ambient"] == "site-altitude"
    assert [i["name"] for i in plan["design"]["source"]["inputs"]["inputs"]] == ["T_amb", "h_site"]
    capsys.readouterr()
    assert main(["report", str(site), "--ambient-compare", str(box)]) == 0
    report = (site / "report.md").read_text()
    section = report[report.index("## Uncertain inputs: `site-altitude` beside `box`") :]
    assert "correlation of T and p" in section
    # The bands in the table are the 2.5-97.5 percentiles of each study's samples.csv.
    for directory in (site, box):
        errors = np.array([float(r["hold_offset_m"]) for r in rows(directory / "samples.csv")])
        low, high = np.percentile(errors, [2.5, 97.5])
        assert f"{low:.3f} to {high:.3f} m (width {high - low:.3f})" in section


def test_sobol_indices_of_the_site_altitude_and_temperature(tmp_path: Path) -> None:
    out = tmp_path / "site-sobol"
    args = ["sensitivity", "--out", str(out), "--mode", "ensemble", "--ambient", "site-altitude", "--base", "32"]
    assert main(args) == 0
    table = rows(out / "sensitivity.csv")
    assert json.loads((out / "sensitivity.json").read_text())["runs"] == 32 * (2 + 2)
    altitude_error = {r["parameter"]: r for r in table if r["output"] == "final altitude error (m)"}
    assert list(altitude_error) == ["T_amb", "h_site"]
    # The hold offset follows the air density p / (R T): over 0-2000 m p falls by 23 %, while T spans
    # 273-313 K (14 %), so the altitude carries most of the variance.
    assert float(altitude_error["h_site"]["ST"]) > float(altitude_error["T_amb"]["ST"])
    assert float(altitude_error["h_site"]["ST"]) > 0.5
