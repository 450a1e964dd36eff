"""`HexaAirship.ssp`, the pair as an SSP 1.0 system: its SSD validates against
the SSP XSD (FMPy's `read_ssd`) and holds the one connection list; FMPy's SSP
runner, libcosim and ecos fly the mission from it. All three step every FMU
before passing values on (the one-step command delay), so each is compared
with an FMPy loop in its order, start and clock to 1e-12 m and bounded
against the core run. ecos flies it with the parameter set, changed to the
hot, thin corner (40 degC, 0.7739 atm): the run is the FMPy loop at that
ambient, and 2 m lower in the hold than at the nominal one would be."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from fmpy.ssp.ssd import read_ssd

import fmpy_masters
import ssp_masters
from agreement import TIGHT_M, assert_mission_flown, assert_one_step_delay
from coupling import CONNECTIONS_FILE, Coupling
from fmpy_masters import Clock, Order, Start
from nominal import HOT_THIN_AMBIENT, NOMINAL_AMBIENT, SSP_PATH, Trajectory, core_nominal_run

# FMPy's runner starts the plant's rotor commands at 0 over the first 1 ms
# (the rotors spin down by 10 %), then flies with the one-step delay: measured
# 1.94 mm from the undelayed run (the delay alone: 0.52 mm).
ZERO_START_M = (1.0e-3, 3.0e-3)


def test_the_ssd_validates_and_holds_the_connection_list() -> None:
    ssd = read_ssd(str(SSP_PATH))  # validates against the SSP 1.0 XSD
    assert ssd.version == "1.0"
    names = {e.name: e for e in ssd.system.elements}
    document = json.loads(CONNECTIONS_FILE.read_text())
    assert {n: names[n].source for n in names} == {n: f"resources/{m}.fmu" for n, m in document["instances"].items()}
    listed = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]
    assert listed == [(*c["from"], *c["to"]) for c in document["connections"]]
    # Every connection names both its elements (libcosim rejects system-level connectors).
    assert all(c.startElement and c.endElement for c in ssd.system.connections)
    assert not ssd.system.connectors
    values = {p.name: float(p.value) for p in names["plant"].parameterBindings[0].parameterValues[0].parameters}
    assert values == NOMINAL_AMBIENT.start_values()


def test_fmpy_ssp_runner_equals_fmpy_in_its_order_start_and_clock(coupling: Coupling, core: Trajectory) -> None:
    run = ssp_masters.fmpy(SSP_PATH)
    same = fmpy_masters.stepped(coupling, Order.DELAYED, Clock.ACCUMULATED, start=Start.ZERO)
    same_order = run.largest_difference_m(same)
    gap = run.largest_difference_m(core)
    print(f"FMPy SSP runner vs FMPy loop (delayed, zero start, t += 1 ms): {same_order:.2e} m; vs core: {gap:.3e} m")
    assert same_order <= TIGHT_M
    low, high = ZERO_START_M
    assert low < gap < high
    assert_mission_flown(run)


def test_libcosim_flies_the_ssp_as_the_pair(core: Trajectory, fmpy_delayed: Trajectory) -> None:
    run = ssp_masters.libcosim(SSP_PATH)
    same_order = run.largest_difference_m(fmpy_delayed)
    print(f"libcosim SSP vs FMPy delayed loop: {same_order:.2e} m")
    assert same_order <= TIGHT_M
    delay = assert_one_step_delay(run, core)
    print(f"libcosim SSP vs core (one-step command delay): {delay:.3e} m")
    assert_mission_flown(run)


@pytest.fixture(scope="module")
def hot_ssp(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return ssp_masters.with_ambient(SSP_PATH, HOT_THIN_AMBIENT, tmp_path_factory.mktemp("ssp"))


def test_ecos_flies_the_ssp_with_its_parameter_set(coupling: Coupling, hot_ssp: Path) -> None:
    run, ambient = ssp_masters.ecos(hot_ssp, parameter_set="ambient")
    assert ambient == HOT_THIN_AMBIENT.start_values()
    start = {"plant": HOT_THIN_AMBIENT.start_values()}
    same = fmpy_masters.stepped(coupling, Order.DELAYED, Clock.ACCUMULATED, start_values=start)
    same_order = run.largest_difference_m(same)
    hot_core = core_nominal_run(HOT_THIN_AMBIENT)
    print(f"ecos SSP (hot, thin) vs FMPy delayed loop at that ambient: {same_order:.2e} m")
    assert same_order <= TIGHT_M
    delay = assert_one_step_delay(run, hot_core)
    print(f"ecos SSP vs core at that ambient (one-step command delay): {delay:.3e} m")
    # Thinner, warmer air lifts less: the hold sits 2.07 m lower (docs/model.md section 9).
    offset = run.final_position_m()[2] - 5.0
    assert -2.2 < offset < -1.9, offset


def test_without_a_parameter_set_ecos_keeps_the_fmus_start_values(hot_ssp: Path) -> None:
    run, ambient = ssp_masters.ecos(hot_ssp, parameter_set=None)
    assert ambient == NOMINAL_AMBIENT.start_values()
    assert_mission_flown(run)
