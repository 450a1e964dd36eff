"""Session fixtures of the importer tests: the core library's run and FMPy's
reference flights, each computed once."""

from __future__ import annotations

import pytest

import fmpy_masters
from coupling import Coupling, pair
from fmpy_masters import Clock, Order
from nominal import CLOSED_LOOP, Trajectory, core_nominal_run


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers", "platforms: flies dist's foreign-platform binaries (`make platform-test`, needs wine and qemu)"
    )


@pytest.fixture(scope="session")
def coupling() -> Coupling:
    return pair()


@pytest.fixture(scope="session")
def core() -> Trajectory:
    return core_nominal_run()


@pytest.fixture(scope="session")
def fmpy_delayed(coupling: Coupling) -> Trajectory:
    """The pair in FMPy, one-step delayed, on the 1 ms grid (libcosim's and the container's order and clock)."""
    return fmpy_masters.stepped(coupling, Order.DELAYED, Clock.GRID)


@pytest.fixture(scope="session")
def fmpy_delayed_accumulated(coupling: Coupling) -> Trajectory:
    """The pair in FMPy, one-step delayed, clock accumulated (ecos's order and clock)."""
    return fmpy_masters.stepped(coupling, Order.DELAYED, Clock.ACCUMULATED)


@pytest.fixture(scope="session")
def fmpy_closed_loop_accumulated() -> Trajectory:
    """HexaAirship alone in FMPy with ecos's accumulated clock."""
    return fmpy_masters.stepped(fmpy_masters.alone(CLOSED_LOOP), Order.DELAYED, Clock.ACCUMULATED)
