"""Break the code on purpose, one line at a time, and check that the test
guarding that line fails (`make mutants`).

Each mutation replaces one exact text in one file of a scratch copy of the
repository, runs the tests named for it there, and counts the mutation as
caught if they fail. The working tree is never touched. A mutation whose text
is not found exactly once is reported as stale, so the list cannot silently
rot when the code moves.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Mutation:
    """A one-line defect and the tests that must catch it."""

    name: str
    file: str
    find: str
    replace: str
    tests: tuple[tuple[str, ...], ...]


def cargo(*args: str) -> tuple[str, ...]:
    return ("cargo", "test", "--locked", "--profile", "test-opt", *args)


def pytest(*args: str) -> tuple[str, ...]:
    return ("PYTEST", *args)


MUTATIONS = [
    Mutation(
        "a diverged vehicle takes its non-finite state",
        "model/src/sim/ensemble/lane_group.rs",
        "*old = old.select(take, *new);",
        "*old = *new;",
        (cargo("--test", "ensemble_lanes", "diverg"),),
    ),
    Mutation(
        "a diverged vehicle keeps committing controller samples",
        "model/src/sim/ensemble/lane_group.rs",
        "fn commit(&mut self, output: &ControllerOutputOf<T>) {\n        let flying = self.diverged_at_s.nan_mask();",
        "fn commit(&mut self, output: &ControllerOutputOf<T>) {\n        let flying = all_lanes::<T>();",
        (cargo("--test", "ensemble_lanes", "diverg"),),
    ),
    Mutation(
        "HeldInput does not clamp the rotor commands to [0, wbar_max]",
        "model/src/physics/plant.rs",
        "k.k_omega * cmd[i].clamp_to(zero, k.omega_max_rad_s)",
        "k.k_omega * cmd[i].clamp_to(zero, k.omega_max_rad_s + k.omega_max_rad_s)",
        (cargo("-p", "hexa_airship_model", "--lib", "rotor_commands_are_clamped"),),
    ),
    Mutation(
        "the lanes of a group take their vehicles in the wrong order",
        "model/src/sim/ensemble/lane_group.rs",
        "let vehicle = |lane: usize| &vehicles[lane.min(vehicles.len() - 1)];",
        "let vehicle = |lane: usize| &vehicles[vehicles.len() - 1 - lane.min(vehicles.len() - 1)];",
        (cargo("--test", "ensemble_lanes", "bit_for_bit"),),
    ),
    Mutation(
        "a changed ambient goes to the next lane of the group",
        "model/src/sim/ensemble/mod.rs",
        "group.set_coefficients(lane, plant.coefficients());",
        "group.set_coefficients((lane + 1) % 4, plant.coefficients());",
        (cargo("--test", "ensemble_lanes", "changed_ambient"),),
    ),
    Mutation(
        "the re-layout for another instruction set shifts the vehicles by one",
        "model/src/sim/ensemble/mod.rs",
        "let (group, lane) = lane_of(groups, i);\n            group.vehicle(lane)",
        "let (group, lane) = lane_of(groups, (i + 1) % n);\n            group.vehicle(lane)",
        (cargo("--test", "ensemble_lanes", "switching"),),
    ),
    Mutation(
        "rotor-gyroscopic term of (38) with the wrong sign",
        "model/src/control/attitude.rs",
        "om_x_j_om[0] + om[1] * gyro",
        "om_x_j_om[0] - om[1] * gyro",
        (cargo("--lib", "control::"),),
    ),
    Mutation(
        "controller FMU never commits its sample",
        "src/fmi/models/controller.rs",
        "self.controller.commit(self.reference, self.output);",
        "let _ = (&self.reference, &self.output);",
        (
            cargo("--test", "fmi_session", "commits"),
            pytest("tests/python/test_cosim.py", "-k", "1ms"),
        ),
    ),
    Mutation(
        "declared min/max not checked when a value is set",
        "src/fmi/core/session.rs",
        "Kind::Real { attrs, .. } if !attrs.contains(x) => RealRefusal::OutOfRange,",
        "Kind::Real { attrs, .. } if false && !attrs.contains(x) => RealRefusal::OutOfRange,",
        (
            cargo("--test", "fmi_session", "declared_range"),
            pytest("tests/python/test_bad_input.py", "-k", "declared_range"),
        ),
    ),
    Mutation(
        "parameters set before step mode not marked for initialization",
        "src/fmi/core/session.rs",
        "self.parameters_changed = true;",
        "self.parameters_changed = false;",
        (cargo("--test", "fmi_session"),),
    ),
    Mutation(
        "a rejected tunable batch is not undone",
        "src/fmi/core/session.rs",
        'self.model = model;\n                    return self.fail(&format!("{function}: rejected:',
        'drop(model);\n                    return self.fail(&format!("{function}: rejected:',
        (cargo("--test", "fmi_session", "undone"),),
    ),
    Mutation(
        "the clock does not resynchronise to the accepted point",
        "src/fmi/core/session.rs",
        "let end_s = current_s + step_s;",
        "let end_s = self.time_s + step_s;",
        (cargo("--test", "fmi_session", "one_clock"),),
    ),
    Mutation(
        "stepping past the stop time accepted",
        "src/fmi/core/session.rs",
        "            && end_s > stop\n",
        "            && end_s > f64::INFINITY * stop\n",
        (pytest("tests/python/test_bad_input.py", "-k", "stop_time"),),
    ),
    Mutation(
        "time comparison without tolerance",
        "model/src/numerics/time.rs",
        "(a - b).abs() <= RELATIVE_TOLERANCE * a.abs().max(b.abs())",
        "a == b",
        (cargo("--lib", "numerics::"),),
    ),
    Mutation(
        "state table lets fmi2SetupExperiment through in any state",
        "src/fmi/fmi2/state_table.rs",
        "Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,",
        "Call::SetupExperiment => ANY,\n            Call::EnterInitializationMode => INSTANTIATED,",
        (
            cargo("--lib", "state_table"),
            pytest("tests/python/test_bad_input.py", "-k", "wrong_state"),
        ),
    ),
    Mutation(
        "controller FMU computes from a quaternion that is not a rotation",
        "src/fmi/models/controller.rs",
        "self.input_is_attitude = q.norm() >= MIN_QUATERNION_NORM;",
        "self.input_is_attitude = q.norm() >= 0.0;",
        (pytest("tests/python/test_bad_input.py", "-k", "zero_connections"),),
    ),
    Mutation(
        "the controller's design model accepts a vehicle that cannot hover",
        "model/src/control/controller.rs",
        "design.require_hover(v.omega_max_rad_s)?;",
        "let _ = design.require_hover(v.omega_max_rad_s);",
        (pytest("tests/python/test_bad_input.py", "-k", "rules_between"),),
    ),
    Mutation(
        "allocation falls back to zero commands on a singular geometry",
        "model/src/control/allocation.rs",
        ".filter(|p| p.iter().all(|x| x.is_finite()))",
        ".or(Some(Matrix6x4::zeros()))",
        (cargo("--lib", "allocation"),),
    ),
    Mutation(
        "ME/FMI3/SSP: a drifted quaternion is evaluated",
        "src/fmi/models/plant.rs",
        "if !((1.0 - QUATERNION_NORM_TOLERANCE)..=(1.0 + QUATERNION_NORM_TOLERANCE)).contains(&norm) {",
        "if false {",
        (cargo("--test", "fmi_model_exchange", "drifted"),),
    ),
    Mutation(
        "ME/FMI3/SSP: the output q is not renormalised",
        "src/fmi/models/attitude_outputs.rs",
        "let q = state.quaternion().normalize().coords;",
        "let q = state.quaternion().coords;",
        (cargo("--test", "fmi_model_exchange", "drifted"),),
    ),
    Mutation(
        "ME/FMI3/SSP: the roll acceleration declared without its disturbance torque",
        "src/fmi/models/plant.rs",
        "&force, &torque[..1]]),",
        "&force, &torque[..0]]),",
        (cargo("--test", "fmi_model_exchange", "dependencies"),),
    ),
    Mutation(
        "ME/FMI3/SSP: FMI 3.0 state table lets fmi3DoStep through in Event Mode",
        "src/fmi/fmi3/state_table.rs",
        "Call::DoStep => STEP,",
        "Call::DoStep => STEP | EVENT,",
        (cargo("--lib", "fmi3::state_table"),),
    ),
    Mutation(
        "ME/FMI3/SSP: fmi3SetFloat64 writes time",
        "src/fmi/fmi3/values.rs",
        "if vrs.contains(&inst.facts) {",
        "if false {",
        (cargo("--lib", "fmi3::entry"), pytest("tests/importers/test_fmi3.py", "-k", "independent")),
    ),
    Mutation(
        "ME/FMI3/SSP: a discarded FMI 3.0 step does not ask to terminate",
        "src/fmi/fmi3/co_simulation.rs",
        "terminate_simulation.write(inst.inner.wants_to_terminate());",
        "terminate_simulation.write(false);",
        (pytest("tests/importers/test_fmi3.py", "-k", "divergence"),),
    ),
    Mutation(
        "ME/FMI3/SSP: an FMI 2.0 model-exchange instance leaves initialization for step mode",
        "src/fmi/export/handle.rs",
        "            ModelState::EventMode\n        } else {",
        "            ModelState::StepMode\n        } else {",
        (pytest("tests/importers/test_model_exchange.py", "-k", "cvode_converges and FMI2"),),
    ),
    Mutation(
        "ME/FMI3/SSP: an SSP connection without its start element",
        "src/fmi/ssp.rs",
        "start_element: instance_name(c.from_model),",
        'start_element: "",',
        (cargo("--lib", "ssp::"),),
    ),
]


def copy_tree(destination: Path) -> None:
    """The tracked files of the working tree (with their current edits), over
    the last copy, so that its build directory is reused."""
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True).stdout.split(b"\0")
    for name in filter(None, files):
        source = ROOT / name.decode()
        if source.is_file():
            target = destination / name.decode()
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target)


def run(command: tuple[str, ...], cwd: Path, env: dict[str, str]) -> bool:
    """True if the command succeeds (the tests pass)."""
    if command[0] == "PYTEST":
        build = ["make", "-s", "fmus"]
        if subprocess.run(build, check=False, cwd=cwd, env=env, capture_output=True).returncode != 0:
            return False  # a mutant that does not build is caught
        command = (
            str(ROOT / ".venv" / "bin" / "python"),
            "-m",
            "pytest",
            "-q",
            "-x",
            "-p",
            "no:cacheprovider",
            *command[1:],
        )
    return subprocess.run(command, check=False, cwd=cwd, env=env, capture_output=True).returncode == 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", help="run only mutations whose name contains this text")
    args = parser.parse_args()
    scratch = ROOT / "target" / "mutants" / "tree"
    copy_tree(scratch)
    env = dict(os.environ)
    caught = stale = 0
    selected = [m for m in MUTATIONS if not args.only or args.only in m.name]
    for m in selected:
        path = scratch / m.file
        pristine = path.read_text()
        if pristine.count(m.find) != 1:
            print(f"STALE   {m.name}: the text to mutate is not in {m.file} exactly once")
            stale += 1
            continue
        path.write_text(pristine.replace(m.find, m.replace))
        start = time.monotonic()
        survived = all(run(t, scratch, env) for t in m.tests)
        path.write_text(pristine)
        verdict = "MISSED " if survived else "caught "
        caught += not survived
        print(f"{verdict} {m.name} ({time.monotonic() - start:.0f} s)", flush=True)
    print(f"{caught} of {len(selected)} mutations caught ({stale} stale)")
    return 0 if caught == len(selected) else 1


if __name__ == "__main__":
    sys.exit(main())
