"""ecos (ecospy) flies the nominal mission. ecos keeps its clock by adding the
step (t += 1 ms, 3.5e-10 s off the grid at 150 s), so each run is compared with
FMPy driven by the same clock, to rounding, and bounded against the core run:
the closed-loop FMU within 2e-9 m; the plant + controller pair with ecos's
one-step command delay (it steps every FMU before passing values on), 0.3-1 mm
from the undelayed run."""

from __future__ import annotations

import ecos_master
from agreement import TIGHT_M, assert_mission_flown, assert_one_step_delay
from coupling import Coupling
from nominal import Trajectory, Version

# An accumulated clock drifts from the grid by ulps; the FMUs compare instants with a
# tolerance, so the bound only allows for rounding (docs/importers.md, "Clocks").
ACCUMULATED_CLOCK_M = 2e-9


def test_closed_loop_fmu_equals_fmpy_on_the_same_clock(
    core: Trajectory, fmpy_closed_loop_accumulated: Trajectory
) -> None:
    run = ecos_master.closed_loop()
    same_clock = run.largest_difference_m(fmpy_closed_loop_accumulated)
    to_core = run.largest_difference_m(core)
    print(f"ecos closed loop vs FMPy on ecos's clock: {same_clock:.2e} m; vs core: {to_core:.2e} m")
    assert same_clock <= TIGHT_M
    assert to_core < ACCUMULATED_CLOCK_M


def test_pair_equals_fmpy_in_the_delayed_order(
    coupling: Coupling, core: Trajectory, fmpy_delayed_accumulated: Trajectory
) -> None:
    run = ecos_master.pair(coupling)
    same_order = run.largest_difference_m(fmpy_delayed_accumulated)
    print(f"ecos pair vs FMPy delayed loop on ecos's clock: {same_order:.2e} m")
    assert same_order <= TIGHT_M
    delay = assert_one_step_delay(run, core)
    print(f"ecos pair vs core (one-step command delay): {delay:.3e} m")
    assert_mission_flown(run)


def test_fmi3_pair_equals_fmpy_in_the_delayed_order(
    coupling: Coupling, core: Trajectory, fmpy_delayed_accumulated: Trajectory
) -> None:
    # The FMI 3.0 FMUs compute what the FMI 2.0 ones do: FMPy's FMI 2.0 loop is the reference.
    run = ecos_master.pair(coupling, Version.FMI3)
    same_order = run.largest_difference_m(fmpy_delayed_accumulated)
    print(f"ecos FMI 3.0 pair vs FMPy delayed loop on ecos's clock: {same_order:.2e} m")
    assert same_order <= TIGHT_M
    assert_one_step_delay(run, core)
    assert_mission_flown(run)
