"""The tolerances every importer test uses, and the facts of a flown mission."""

from __future__ import annotations

from nominal import Trajectory

# Same coupling order (and clock) as the reference: rounding only.
TIGHT_M = 1e-12
# One-step command delay at 1 ms (Jacobi masters): measured 0.52 mm from the
# undelayed run. Bounded on both sides: the delay is there, and it stays small.
DELAY_AT_1MS_M = (0.3e-3, 1.0e-3)


def assert_mission_flown(trajectory: Trajectory) -> None:
    """The mission ends at P5 = (0, 0, 5) m within 5 cm (docs/model.md section 8)."""
    x, y, z = trajectory.final_position_m()
    assert (x * x + y * y) ** 0.5 < 0.05 and abs(z - 5.0) < 0.05, (x, y, z)


def assert_one_step_delay(delayed: Trajectory, undelayed: Trajectory) -> float:
    difference = delayed.largest_difference_m(undelayed)
    low, high = DELAY_AT_1MS_M
    assert low < difference < high, f"{difference:.3e} m from the undelayed run"
    return difference
