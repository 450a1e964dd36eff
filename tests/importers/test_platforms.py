"""Every platform's binary of every archive of `make dist`, flown: the C
master of tests/platforms/master.c built for Linux x86-64 (run natively),
Windows x86-64 (under wine 10) and Linux aarch64 (under qemu-aarch64) flies
the whole 150 s mission through FMI 2.0 and 3.0: the closed loop alone, the
plant-controller pair at 1 ms, the plant's model exchange with the controller,
and the ensemble (16 vehicles on two threads; freed and unloaded before the
process exits). Each foreign flight is compared with the Linux x86-64 one,
which is compared with the core library's run. Bad input is refused on every
platform. The archives' layout, the DLL's imports and exports, and the
aarch64 library's glibc needs are checked.

Run by `make platform-test` (part of `make test`), which builds the archives,
the masters and the runners first."""

from __future__ import annotations

import functools
import re
import subprocess
import zipfile

import numpy as np
import pytest

from nominal import CLOSED_LOOP, CONTROLLER, ENSEMBLE, PLANT, Ambient, Version, core_nominal_run, fmu_path
from platform_masters import (
    AMBIENT,
    DIST_DIR,
    ENSEMBLE_VEHICLES,
    Platform,
    Scenario,
    archive,
    description,
    fly,
    run_master,
    unit_arguments,
)
from test_portable_binary import MANYLINUX2014_GLIBC, glibc_symbols, needed_libraries

pytestmark = pytest.mark.platforms

FOREIGN = [Platform.WINDOWS_X86_64, Platform.LINUX_AARCH64]
MODELS_FMI2 = [CLOSED_LOOP, PLANT, CONTROLLER]
MODELS_FMI3 = [*MODELS_FMI2, ENSEMBLE]
# The recorded values of one vehicle: position (m), velocity (m/s), attitude (rad).
POSITION_COLUMNS = slice(1, 4)
# Windows' results differ from Linux' in the last bits of the C runtime's atan/asin
# (wine's ucrtbase, not glibc's libm), which the closed loop carries through the
# 150 s flight: at most 9.3e-16 (m, m/s, rad) measured here (docs/platforms.md).
# The bound is a thousand times that, and ten orders below what the mission can see.
WINDOWS_TOLERANCE = 1e-12


@functools.cache
def flight(platform: Platform, version: Version, scenario: Scenario) -> np.ndarray:
    """Each flight's rows once a session (the Linux x86-64 ones are every comparison's reference)."""
    return fly(platform, version, scenario)


def cases() -> list[tuple[Platform, Version, Scenario]]:
    every = []
    for platform in FOREIGN:
        for version in (Version.FMI2, Version.FMI3):
            if version is Version.FMI2 and platform.fmi2_folder is None:
                continue
            for scenario in Scenario:
                if scenario is Scenario.ENSEMBLE and version is Version.FMI2:
                    continue
                every.append((platform, version, scenario))
    return every


def case_id(case: tuple[Platform, Version, Scenario]) -> str:
    platform, version, scenario = case
    return f"{platform.value}-{'fmi2' if version is Version.FMI2 else 'fmi3'}-{scenario.value}"


@pytest.mark.parametrize("version", [Version.FMI2, Version.FMI3], ids=["fmi2", "fmi3"])
def test_the_linux_master_flies_the_core_librarys_mission(version: Version) -> None:
    """The reference of every comparison below is the mission itself: the C master's
    Linux x86-64 flight of HexaAirship equals `airship_mission`'s at every second."""
    core = core_nominal_run(Ambient(AMBIENT["T_amb"], AMBIENT["p_amb"]))
    rows = flight(Platform.LINUX_X86_64, version, Scenario.ALONE)
    at = np.searchsorted(core.time_s, rows[:, 0])
    assert np.array_equal(core.time_s[at], rows[:, 0])
    assert len(rows) == 151
    assert np.array_equal(rows[:, POSITION_COLUMNS], core.position_m[at])


@pytest.mark.parametrize("case", cases(), ids=case_id)
def test_a_foreign_platform_flies_as_linux_x86_64(case: tuple[Platform, Version, Scenario]) -> None:
    platform, version, scenario = case
    reference = flight(Platform.LINUX_X86_64, version, scenario)
    rows = flight(platform, version, scenario)
    # A row every second (the ensemble: every 10 s) from 0 to 150 s.
    assert rows.shape == reference.shape and rows.shape[0] == (16 if scenario is Scenario.ENSEMBLE else 151)
    assert np.array_equal(rows[:, 0], reference[:, 0])
    difference = float(np.max(np.abs(rows - reference)))
    print(f"{case_id(case)}: largest difference from Linux x86-64 {difference:.3g}")
    # The airship flew the mission (docs/model.md section 8: out to P2 (5, 0, 5) m and back to
    # P5 (0, 0, 5) m), not only its start values; a controller that assumes the nominal air holds
    # its altitude off by up to -2.07 m over the T-p box (docs/model.md section 9).
    assert np.max(reference[:, 1]) > 4.5
    assert np.max(np.abs(reference[-1, 1:3])) < 0.05
    assert 5.0 - 2.2 < reference[-1, 3] < 5.0 + 0.7
    if platform is Platform.LINUX_AARCH64:
        # The same Rust code and glibc's libm: the same bits.
        assert difference == 0.0
    else:
        assert difference <= WINDOWS_TOLERANCE


@pytest.mark.parametrize("platform", FOREIGN, ids=lambda p: p.value)
def test_every_ensemble_vehicle_reached_the_end_at_its_own_ambient(platform: Platform) -> None:
    rows = flight(platform, Version.FMI3, Scenario.ENSEMBLE)
    final = rows[-1, 1:]
    altitudes = final[: 3 * ENSEMBLE_VEHICLES].reshape(ENSEMBLE_VEHICLES, 3)[:, 2]
    # P5 is 5 m up; the hold offset over the box runs from -2.07 to +0.55 m (docs/model.md section 9).
    assert np.all((altitudes > 5.0 - 2.2) & (altitudes < 5.0 + 0.7)), altitudes
    # The vehicles flew different ambients: no two alike.
    assert len(set(altitudes.tolist())) == ENSEMBLE_VEHICLES


def bad_input_arguments(version: Version) -> list[str]:
    d = description(CLOSED_LOOP, version)
    unit = unit_arguments("fmu", CLOSED_LOOP, version, {})
    return [*unit, f"ambient.vr={d.vr['T_amb']}", f"position.vr={d.vr['r[1]']}"]


BAD_INPUT_CASES = [(p, v) for p in FOREIGN for v in (Version.FMI2, Version.FMI3) if p.fmi2_folder or v is Version.FMI3]


@pytest.mark.parametrize(
    ("platform", "version"), BAD_INPUT_CASES, ids=lambda x: x.value if isinstance(x, Platform) else x.name.lower()
)
def test_bad_input_is_refused_on_a_foreign_platform(platform: Platform, version: Version) -> None:
    done = run_master(platform, version, "bad-input", bad_input_arguments(version))
    assert done.returncode == 0, done.stderr[-4000:]
    # A wrong token, a NaN and an out-of-range ambient, an unknown value reference, a step
    # before initialization, a null value array, a NaN step: each refused, then freed.
    assert re.fullmatch(r"[1-9]\d* passed, 0 failed", done.stdout.splitlines()[-1]), done.stdout[-2000:]
    messages = done.stderr
    for words in ("T_amb", "999999", "null pointer"):
        assert words in messages, (words, messages[-3000:])


def names_in(path: str) -> list[str]:
    with zipfile.ZipFile(path) as fmu:
        return sorted(n for n in fmu.namelist() if n.startswith("binaries/"))


@pytest.mark.parametrize("model", MODELS_FMI3)
def test_every_archive_carries_every_platform(model: str) -> None:
    if model != ENSEMBLE:
        assert names_in(str(archive(model, Version.FMI2))) == [
            f"binaries/linux64/{model}.so",
            f"binaries/win64/{model}.dll",
        ]
    assert names_in(str(archive(model, Version.FMI3))) == [
        f"binaries/aarch64-linux/{model}.so",
        f"binaries/x86_64-linux/{model}.so",
        f"binaries/x86_64-windows/{model}.dll",
    ]


@pytest.mark.parametrize("model", MODELS_FMI3)
def test_the_dist_archives_describe_the_model_as_the_host_archives_do(model: str) -> None:
    """One model description (GUID / instantiation token unchanged) whatever the platforms;
    the Linux x86-64 binary is the one of `make fmus`."""
    versions = [Version.FMI3] if model == ENSEMBLE else [Version.FMI2, Version.FMI3]
    for version in versions:
        host = fmu_path(model, version)
        folder = "linux64" if version is Version.FMI2 else "x86_64-linux"
        with zipfile.ZipFile(host) as a, zipfile.ZipFile(archive(model, version)) as b:
            assert a.read("modelDescription.xml") == b.read("modelDescription.xml")
            binary = f"binaries/{folder}/{model}.so"
            assert a.read(binary) == b.read(binary)


def test_the_ssps_fmus_are_the_flown_fmi2_archives() -> None:
    """The SSP's two FMUs are, byte for byte, the FMI 2.0 archives flown above (linux64 and win64)."""
    with zipfile.ZipFile(DIST_DIR / "HexaAirship.ssp") as ssp:
        inner = sorted(n for n in ssp.namelist() if n.endswith(".fmu"))
        assert [n.rsplit("/", 1)[-1] for n in inner] == [f"{CONTROLLER}.fmu", f"{PLANT}.fmu"]
        for name in inner:
            model = name.rsplit("/", 1)[-1].removesuffix(".fmu")
            assert ssp.read(name) == archive(model, Version.FMI2).read_bytes()


def windows_library() -> bytes:
    with zipfile.ZipFile(archive(CLOSED_LOOP, Version.FMI3)) as fmu:
        return fmu.read(f"binaries/x86_64-windows/{CLOSED_LOOP}.dll")


def objdump(path: str, *options: str) -> str:
    return subprocess.run(["objdump", *options, path], check=True, capture_output=True, text=True).stdout


# The DLLs of Windows itself the FMU may import: the kernel, the C runtime (UCRT,
# part of Windows since 10) and the random-number provider of Rust's std.
SYSTEM_DLLS = re.compile(
    r"^(kernel32|ntdll|bcryptprimitives|advapi32|ws2_32|userenv|ucrtbase|api-ms-win-crt-[a-z]+-l1-1-0|"
    r"api-ms-win-core-synch-l1-2-0)\.dll$",
    re.IGNORECASE,
)


def test_the_dll_imports_only_windows_own_dlls_and_exports_every_fmi_function(
    tmp_path_factory: pytest.TempPathFactory,
) -> None:
    path = tmp_path_factory.mktemp("dll") / "HexaAirship.dll"
    path.write_bytes(windows_library())
    headers = objdump(str(path), "-p")
    imported = set(re.findall(r"^\s*DLL Name: (\S+)", headers, flags=re.MULTILINE))
    print("imports:", sorted(imported))
    assert imported and all(SYSTEM_DLLS.match(name) for name in imported), imported
    assert not any("gcc" in n.lower() or "stdc++" in n.lower() or "pthread" in n.lower() for n in imported)
    # Every fmi2*/fmi3* function the Linux library exports, the DLL exports.
    exported = set(re.findall(r"\]\s+(fmi[23]\w+)$", headers, flags=re.MULTILINE))
    linux = path.with_name("HexaAirship.so")
    with zipfile.ZipFile(fmu_path(CLOSED_LOOP)) as fmu:
        linux.write_bytes(fmu.read(f"binaries/linux64/{CLOSED_LOOP}.so"))
    linux_exports = set(re.findall(r"\s(fmi[23]\w+)$", objdump(str(linux), "-T"), flags=re.MULTILINE))
    assert len([e for e in linux_exports if e.startswith("fmi2")]) == 44
    assert len([e for e in linux_exports if e.startswith("fmi3")]) == 75
    assert exported == linux_exports
    # No link time in the PE header (lld's /Brepro puts a hash of the contents there): the same
    # sources give the same DLL.
    stamp = re.search(r"^Time/Date\s+(.*)$", headers, flags=re.MULTILINE)
    assert stamp is not None and "reproducible build file hash" in stamp.group(1), stamp


def test_the_aarch64_library_needs_glibc_2_17_and_nothing_else(tmp_path_factory: pytest.TempPathFactory) -> None:
    path = tmp_path_factory.mktemp("aarch64") / "HexaAirship.so"
    with zipfile.ZipFile(archive(CLOSED_LOOP, Version.FMI3)) as fmu:
        path.write_bytes(fmu.read(f"binaries/aarch64-linux/{CLOSED_LOOP}.so"))
    symbols = glibc_symbols(objdump(str(path), "-T"))
    assert symbols
    too_new = {name: v for name, v in symbols.items() if v > MANYLINUX2014_GLIBC}
    assert not too_new, too_new
    exported = set(re.findall(r"\s(fmi[23]\w+)$", objdump(str(path), "-T"), flags=re.MULTILINE))
    assert len(exported) == 44 + 75
    needed = needed_libraries(objdump(str(path), "-p"))
    assert needed <= {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1", "ld-linux-aarch64.so.1"}
