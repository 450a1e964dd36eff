"""The three FMUs pass FMPy's validation, list their variables, and declare
the names, units, causalities and structure the issue asks for."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from hexa_uq.fmu.archive import CLOSED_LOOP, CONTROLLER, PLANT, fmu_path

MODELS = [PLANT, CONTROLLER, CLOSED_LOOP]


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate_finds_no_problem(model: str) -> None:
    assert validate_fmu(str(fmu_path(model))) == []


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_info_lists_the_variables(model: str) -> None:
    out = subprocess.run(
        [sys.executable, "-m", "fmpy", "info", str(fmu_path(model))], check=True, capture_output=True, text=True
    ).stdout
    assert "Co-Simulation" in out
    expected = {
        PLANT: ["r[1]", "psi", "omega_cmd[6]", "F_b"],
        CONTROLLER: ["omega_cmd[6]", "q[4]", "T_cmd[3]"],
        CLOSED_LOOP: ["r[3]", "F_cmd", "F_dist[1]"],
    }
    for name in expected[model]:
        assert f"  {name} " in out, name


@pytest.mark.parametrize("model", MODELS)
def test_archive_layout(model: str) -> None:
    names = set(zipfile.ZipFile(fmu_path(model)).namelist())
    assert {"modelDescription.xml", f"binaries/linux64/{model}.so", "documentation/index.html"} <= names
    html = zipfile.ZipFile(fmu_path(model)).read("documentation/index.html").decode()
    assert "simulate_fmu" in html and "(4)" in html


def test_plant_variables_units_and_causality() -> None:
    md = read_model_description(str(fmu_path(PLANT)))
    v = {x.name: x for x in md.modelVariables}
    for name in [f"r[{i}]" for i in (1, 2, 3)] + [
        "phi",
        "theta",
        "psi",
        "F_b",
        "rho_air",
        "rho_helium",
        "q[4]",
        "omega[6]",
        "Omega[3]",
        "v[3]",
    ]:
        assert v[name].causality == "output", name
    for name in [f"omega_cmd[{i}]" for i in range(1, 7)] + ["F_dist[1]", "T_dist[3]"]:
        assert v[name].causality == "input", name
    assert (v["T_amb"].causality, v["T_amb"].variability, v["T_amb"].unit, v["T_amb"].displayUnit) == (
        "parameter",
        "tunable",
        "K",
        "degC",
    )
    assert (v["p_amb"].variability, v["p_amb"].unit, v["p_amb"].displayUnit) == ("tunable", "Pa", "atm")
    assert (v["phi"].unit, v["phi"].displayUnit) == ("rad", "deg")
    assert v["k_f"].variability == "fixed" and float(v["k_f"].start) == 1.2838e-5
    units = {u.name: u for u in md.unitDefinitions}
    degc = next(d for d in units["K"].displayUnits if d.name == "degC")
    assert (degc.factor, degc.offset) == (1.0, -273.15)
    # Plant outputs do not depend directly on its inputs (no feedthrough); they depend on its states only.
    assert all(d.causality != "input" for u in md.outputs for d in u.dependencies)
    assert md.defaultExperiment is not None


def test_controller_outputs_depend_on_its_inputs() -> None:
    md = read_model_description(str(fmu_path(CONTROLLER)))
    inputs = {x.name for x in md.modelVariables if x.causality == "input"}
    assert {"r[1]", "v[3]", "q[4]", "Omega[2]", "r_ext[1]", "psi_ext"} <= inputs
    outputs = {u.variable.name: u for u in md.outputs}
    assert {"omega_cmd[1]", "F_cmd", "T_cmd[3]", "r_ref[3]"} <= set(outputs)
    deps = {d.name for d in outputs["omega_cmd[1]"].dependencies}
    assert {"r[1]", "q[4]", "Omega[3]"} <= deps


@pytest.mark.parametrize(("model", "step"), [(CLOSED_LOOP, 0.01), (PLANT, 0.001), (CONTROLLER, 0.001)])
def test_regression_every_default_experiment_flies_the_whole_mission(model: str, step: float) -> None:
    # The plant's used to stop at 10 s, and tools that inherit it stopped the pair there.
    de = read_model_description(str(fmu_path(model))).defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize)) == (0.0, 150.0, step)


def test_guids_differ_and_are_stable() -> None:
    guids = {m: read_model_description(str(fmu_path(m))).guid for m in MODELS}
    assert len(set(guids.values())) == 3
    for m in MODELS:
        committed = (fmu_path(m).parents[2] / "modelDescription" / f"{m}.xml").read_text()
        assert guids[m] in committed


@pytest.mark.parametrize("model", MODELS)
def test_fmu_manipulation_toolbox_check_passes(model: str) -> None:
    # A second, independent checker: XSD conformity and FMI 2.0 semantic rules.
    fmutool = Path(sys.executable).with_name("fmutool")
    out = subprocess.run(
        [str(fmutool), "-input", str(fmu_path(model)), "-check"], capture_output=True, text=True, timeout=120
    )
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert "seems to be compliant with FMI-2.0" in text, text
    assert "No semantic error against the FMI-2 standard" in text, text
    assert "ERROR" not in text.replace("No semantic error", ""), text
