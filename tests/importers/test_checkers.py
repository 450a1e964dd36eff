"""The FMUs added beside the FMI 2.0 co-simulation ones pass both checkers:
`fmpy validate` (XSD, names, ModelStructure, start values, units) and
fmu-manipulation-toolbox's `fmutool -check` (XSD and semantic rules): the
three FMI 3.0 FMUs, the FMI 3.0-only ensemble (arrays sized by the
structural parameter N), and the FMI 2.0 plant, now co-simulation and model
exchange. The one binary exports every function of both APIs."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from ctypes import CDLL
from pathlib import Path

import pytest
from fmpy.validation import validate_fmu

from nominal import CLOSED_LOOP, CONTROLLER, ENSEMBLE, PLANT, Version, fmu_path

NEW_FMUS = [
    (PLANT, Version.FMI3),
    (CONTROLLER, Version.FMI3),
    (CLOSED_LOOP, Version.FMI3),
    (ENSEMBLE, Version.FMI3),
    (PLANT, Version.FMI2),
]

# fmi3Functions.h of FMI 3.0: every function an FMU exports.
FMI3_FUNCTIONS = """GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation
InstantiateScheduledExecution FreeInstance EnterInitializationMode ExitInitializationMode EnterEventMode
Terminate Reset GetFloat32 GetFloat64 GetInt8 GetUInt8 GetInt16 GetUInt16 GetInt32 GetUInt32 GetInt64
GetUInt64 GetBoolean GetString GetBinary GetClock SetFloat32 SetFloat64 SetInt8 SetUInt8 SetInt16 SetUInt16
SetInt32 SetUInt32 SetInt64 SetUInt64 SetBoolean SetString SetBinary SetClock GetNumberOfVariableDependencies
GetVariableDependencies GetFMUState SetFMUState FreeFMUState SerializedFMUStateSize SerializeFMUState
DeserializeFMUState GetDirectionalDerivative GetAdjointDerivative EnterConfigurationMode ExitConfigurationMode
GetIntervalDecimal GetIntervalFraction GetShiftDecimal GetShiftFraction SetIntervalDecimal SetIntervalFraction
SetShiftDecimal SetShiftFraction EvaluateDiscreteStates UpdateDiscreteStates EnterContinuousTimeMode
CompletedIntegratorStep SetTime SetContinuousStates GetContinuousStateDerivatives GetEventIndicators
GetContinuousStates GetNominalsOfContinuousStates GetNumberOfEventIndicators GetNumberOfContinuousStates
EnterStepMode GetOutputDerivatives DoStep ActivateModelPartition""".split()

# fmi2Functions.h of FMI 2.0, model exchange (the co-simulation ones are older).
FMI2_MODEL_EXCHANGE_FUNCTIONS = """EnterEventMode NewDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep
SetTime SetContinuousStates GetEventIndicators GetContinuousStates GetDerivatives
GetNominalsOfContinuousStates""".split()


@pytest.mark.parametrize(("model", "version"), NEW_FMUS)
def test_fmpy_validate_finds_no_problem(model: str, version: Version) -> None:
    assert validate_fmu(str(fmu_path(model, version))) == []


@pytest.mark.parametrize(("model", "version"), NEW_FMUS)
def test_fmu_manipulation_toolbox_check_passes(model: str, version: Version) -> None:
    fmutool = Path(sys.executable).with_name("fmutool")
    out = subprocess.run(
        [str(fmutool), "-input", str(fmu_path(model, version)), "-check"], capture_output=True, text=True, timeout=120
    )
    text = out.stdout + out.stderr
    major = "3" if version is Version.FMI3 else "2"
    assert out.returncode == 0, text
    assert f"seems to be compliant with FMI-{major}.0" in text, text
    assert f"No semantic error against the FMI-{major} standard" in text, text
    assert "ERROR" not in text.replace("No semantic error", ""), text


def test_the_binary_exports_every_function_of_both_apis(tmp_path: Path) -> None:
    with zipfile.ZipFile(fmu_path(PLANT, Version.FMI3)) as archive:
        library = tmp_path / f"{PLANT}.so"
        library.write_bytes(archive.read(f"binaries/x86_64-linux/{PLANT}.so"))
    dll = CDLL(str(library))
    missing = [f"fmi3{f}" for f in FMI3_FUNCTIONS if not hasattr(dll, f"fmi3{f}")]
    missing += [f"fmi2{f}" for f in FMI2_MODEL_EXCHANGE_FUNCTIONS if not hasattr(dll, f"fmi2{f}")]
    assert len(FMI3_FUNCTIONS) == 75
    assert missing == []


@pytest.mark.parametrize("model", [PLANT, CONTROLLER, CLOSED_LOOP])
def test_fmi3_archives_carry_the_same_library_as_fmi2(model: str) -> None:
    with zipfile.ZipFile(fmu_path(model, Version.FMI3)) as fmi3, zipfile.ZipFile(fmu_path(model)) as fmi2:
        assert fmi3.read(f"binaries/x86_64-linux/{model}.so") == fmi2.read(f"binaries/linux64/{model}.so")
