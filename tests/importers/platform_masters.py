"""The C master of tests/platforms/master.c on each platform the archives of
`make dist` ship: natively on Linux x86-64, under wine on Windows x86-64,
under qemu on Linux aarch64. This module builds its arguments from the model
descriptions (the master knows FMI, not the airship) and reads its rows."""

from __future__ import annotations

import enum
import functools
import os
import shutil
import subprocess
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from coupling import pair
from nominal import CLOSED_LOOP, CONTROLLER, ENSEMBLE, PLANT, ROOT, STOP_TIME_S, Version

DIST_DIR = ROOT / "target" / "dist"
WORK_DIR = ROOT / "target" / "platforms"  # the masters (built by make) and the extracted archives
# Debian's arm64 C library (libc6-arm64-cross), the root qemu-aarch64 loads it from.
AARCH64_SYSROOT = "/usr/aarch64-linux-gnu"
# A run under qemu emulates every instruction: minutes at most, never a hang.
TIMEOUT_S = 900


class Platform(enum.Enum):
    """A platform of the archives, by its FMI 3.0 tuple."""

    LINUX_X86_64 = "x86_64-linux"
    WINDOWS_X86_64 = "x86_64-windows"
    LINUX_AARCH64 = "aarch64-linux"

    @property
    def fmi2_folder(self) -> str | None:
        """The FMI 2.0 platform folder (FMI 2.0 names no aarch64 platform)."""
        return {"x86_64-linux": "linux64", "x86_64-windows": "win64"}.get(self.value)

    @property
    def suffix(self) -> str:
        return "dll" if self is Platform.WINDOWS_X86_64 else "so"

    def master(self) -> Path:
        return WORK_DIR / f"master-{self.value}{'.exe' if self is Platform.WINDOWS_X86_64 else ''}"

    def command(self) -> list[str]:
        """How this platform's master is started here."""
        if self is Platform.LINUX_AARCH64:
            return ["qemu-aarch64", "-L", AARCH64_SYSROOT, str(self.master())]
        if self is Platform.WINDOWS_X86_64:
            return [*wine_prefix(), str(self.master())]
        return [str(self.master())]


def wine_prefix() -> list[str]:
    """wine in the Debian 13 chroot of tools/ensure-platform-runners.sh, in a
    private mount namespace (its mounts vanish with it) where the repository
    is mounted at its own path, so that paths on both sides are the same."""
    root = os.environ.get("HEXA_WINE_ROOT")
    assert root, "HEXA_WINE_ROOT is not set: run the platform tests through `make platform-test`"
    assert os.geteuid() == 0, "the wine runs need root (unshare, mount, chroot), as `make platform-test` says"
    script = (
        'mount -t proc proc "$R/proc" && mkdir -p "$R$W" && mount --bind "$W" "$R$W" && '
        'exec chroot "$R" env HOME=/root XDG_RUNTIME_DIR=/tmp WINEDEBUG=-all "WINEDLLOVERRIDES=mscoree,mshtml=" '
        'sh -c \'cd "$0" && exec /usr/lib/wine/wine64 "$@"\' "$W" "$@"'
    )
    return ["unshare", "--mount", "--fork", "env", f"R={root}", f"W={ROOT}", "sh", "-c", script, "wine"]


def archive(model: str, version: Version) -> Path:
    return DIST_DIR / (f"{model}.fmu" if version is Version.FMI2 else f"fmi3/{model}.fmu")


@functools.cache
def extracted(model: str, version: Version) -> Path:
    """The dist archive of `model` extracted under target/platforms/fmus/."""
    directory = WORK_DIR / "fmus" / ("fmi2" if version is Version.FMI2 else "fmi3") / model
    shutil.rmtree(directory, ignore_errors=True)  # nothing of an earlier archive stays
    with zipfile.ZipFile(archive(model, version)) as fmu:
        fmu.extractall(directory)
    return directory


@dataclass(frozen=True)
class Description:
    """What the master needs of one model description."""

    token: str
    vr: dict[str, int]
    n_states: int

    def refs(self, names: list[str]) -> str:
        return ",".join(str(self.vr[name]) for name in names)


@functools.cache
def description(model: str, version: Version) -> Description:
    md = read_model_description(str(extracted(model, version)))
    return Description(md.guid, {v.name: v.valueReference for v in md.modelVariables}, len(md.derivatives))


def unit_arguments(prefix: str, model: str, version: Version, parameters: dict[str, float]) -> list[str]:
    d = description(model, version)
    assignments = ",".join(f"{d.vr[name]}:{value!r}" for name, value in parameters.items())
    arguments = [f"{prefix}.dir={extracted(model, version)}", f"{prefix}.id={model}", f"{prefix}.token={d.token}"]
    return [*arguments, f"{prefix}.set={assignments}", f"{prefix}.states={d.n_states}"]


# What every flight records: the position, velocity and attitude of the airship.
RECORDED = ["r[1]", "r[2]", "r[3]", "v[1]", "v[2]", "v[3]", "phi", "theta", "psi"]
# A warm, thin day (inside the paper's box), so that no run is only the start values.
AMBIENT = {"T_amb": 303.15, "p_amb": 90_000.0}


class Scenario(enum.Enum):
    """A flight of the nominal 150 s mission (docs/model.md section 9)."""

    ALONE = "alone"  # HexaAirship, 10 ms communication steps
    PAIR = "pair"  # plant and controller co-simulated at 1 ms
    MODEL_EXCHANGE = "me"  # the plant's model exchange (RK4 at 1 ms) and the controller
    ENSEMBLE = "ensemble"  # HexaAirshipEnsemble, 16 vehicles, 100 ms steps (FMI 3.0)


# The ensemble's vehicles and the ambient box they span (the paper's, docs/model.md section 8).
ENSEMBLE_VEHICLES = 16
ENSEMBLE_BOX = {"T.low": 273.15, "T.high": 313.15, "p.low": 78_418.0, "p.high": 101_325.0}
ENSEMBLE_RECORDED = ["r", "psi"]  # r[N, 3] and psi[N]: 4 values a vehicle


def arguments(scenario: Scenario, version: Version) -> list[str]:
    mission = [f"stop={STOP_TIME_S!r}"]
    if scenario is Scenario.ALONE:
        d = description(CLOSED_LOOP, version)
        unit = unit_arguments("fmu", CLOSED_LOOP, version, AMBIENT)
        return [*unit, *mission, "rate=100", "every=100", f"record={d.refs(RECORDED)}"]
    if scenario is Scenario.ENSEMBLE:
        d = description(ENSEMBLE, version)
        unit = unit_arguments("fmu", ENSEMBLE, version, {})
        vrs = [f"{key}.vr={d.vr[name]}" for key, name in (("n", "N"), ("T", "T_amb"), ("p", "p_amb"))]
        box = [f"{key}={value!r}" for key, value in ENSEMBLE_BOX.items()]
        recorded = [f"record={d.refs(ENSEMBLE_RECORDED)}", "record.width=4", f"diverged.vr={d.vr['diverged']}"]
        return [*unit, *mission, "rate=10", "every=100", f"n={ENSEMBLE_VEHICLES}", *vrs, *box, *recorded]
    connections = pair()
    plant, controller = description(PLANT, version), description(CONTROLLER, version)
    sensed = [c for c in connections.connections if c.from_instance == "plant"]
    commands = [c for c in connections.connections if c.from_instance == "controller"]
    links = [
        f"plant.out={plant.refs([c.from_variable for c in sensed])}",
        f"controller.in={controller.refs([c.to_variable for c in sensed])}",
        f"controller.out={controller.refs([c.from_variable for c in commands])}",
        f"plant.in={plant.refs([c.to_variable for c in commands])}",
    ]
    # The controller assumes the ambient the plant flies in.
    assumed = {"T_nom": AMBIENT["T_amb"], "p_nom": AMBIENT["p_amb"]}
    units = [
        *unit_arguments("plant", PLANT, version, AMBIENT),
        *unit_arguments("controller", CONTROLLER, version, assumed),
    ]
    return [*units, *links, *mission, "rate=1000", "every=1000", f"record={plant.refs(RECORDED)}"]


def run_master(
    platform: Platform, version: Version, scenario: str, extra: list[str]
) -> subprocess.CompletedProcess[str]:
    command = [*platform.command(), "fmi2" if version is Version.FMI2 else "fmi3", scenario, *extra]
    return subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT_S, check=False)


def fly(platform: Platform, version: Version, scenario: Scenario) -> np.ndarray:
    """The rows (time, values...) the master printed; every check it made passed."""
    done = run_master(platform, version, scenario.value, arguments(scenario, version))
    assert done.returncode == 0, (
        f"{platform.value} {version.value} {scenario.value}: exit {done.returncode}\n{done.stderr[-4000:]}"
    )
    assert done.stdout.splitlines()[-1].endswith(" 0 failed"), done.stdout[-2000:]
    rows = [[float(x) for x in line.split()[1:]] for line in done.stdout.splitlines() if line.startswith("row ")]
    return np.asarray(rows, dtype=float)
