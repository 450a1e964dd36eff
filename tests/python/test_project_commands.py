"""The commands the README promises exist in the Makefile (two targets were
lost in merges before this test: `bench-uq`, `mutants`), and the Rust code is
compiled once for them: `make uq` runs one cargo build, and `make instructions`
counts the binaries of that build (it once built a second, host-target copy of
everything with the same fat-LTO profile)."""

from __future__ import annotations

import re
import shlex
import subprocess

from conftest import ROOT

MAKEFILE = (ROOT / "Makefile").read_text()
README = (ROOT / "README.md").read_text()


def rules() -> set[str]:
    return set(re.findall(r"^([a-z][a-z0-9-]*):(?!=)", MAKEFILE, flags=re.MULTILINE))


def phony() -> set[str]:
    declared = re.search(r"^\.PHONY:((?:.*\\\n)*.*)$", MAKEFILE, flags=re.MULTILINE)
    assert declared is not None, "the Makefile declares its phony targets"
    return set(declared.group(1).replace("\\\n", " ").split())


def test_every_phony_target_has_a_rule() -> None:
    assert phony() - rules() == set()


def test_every_make_command_in_the_readme_is_a_target() -> None:
    promised = set(re.findall(r"`make ([a-z][a-z0-9-]*)", README))
    assert {"uq", "test", "fmus", "bench-uq", "mutants"} <= promised
    assert promised - rules() == set()


# A cargo command that compiles: `cargo build`, `cargo zigbuild` (and their `run`, `test`, `bench`).
CARGO_COMPILES = re.compile(r"\bcargo (?:\+\S+ )?(?:zigbuild|build|run|test|bench|rustc)\b")


def dry_run(target: str) -> list[str]:
    """The commands `make -n TARGET` would run, one a line."""
    done = subprocess.run(["make", "-n", target], cwd=ROOT, capture_output=True, text=True, check=True)
    return done.stdout.splitlines()


def cargo_builds(commands: list[str]) -> list[str]:
    return [c for c in commands if CARGO_COMPILES.search(c)]


def build_flags(command: str) -> tuple[str, str]:
    """The profile (`--release` or `--profile X`) and `--target` of a cargo command."""
    words = shlex.split(command)
    profile = "release" if "--release" in words else words[words.index("--profile") + 1]
    return profile, words[words.index("--target") + 1]


def test_make_uq_compiles_the_rust_code_once() -> None:
    builds = cargo_builds(dry_run("uq"))
    assert len(builds) == 1, builds
    assert build_flags(builds[0]) == ("release", "x86_64-unknown-linux-gnu.2.17")


def test_make_instructions_counts_the_binaries_make_fmus_builds() -> None:
    (fmus,) = cargo_builds(dry_run("fmus"))
    script = (ROOT / "tools" / "instruction_count.sh").read_text().replace("\\\n", " ")
    (zigbuild,) = cargo_builds(script.splitlines())
    assert build_flags(zigbuild) == build_flags(fmus)
    # The script's first build is `make fmus`'s package set, so it finds it done (and
    # leaves airship_mission as `make fmus` built it).
    packages = re.findall(r"-p (\S+)", fmus)
    assert re.search(r"^ *zigbuild " + re.escape(" ".join(f"-p {p}" for p in packages)) + "$", script, re.MULTILINE)
    # ... and runs the binaries from where `make fmus` puts them.
    portable_dir = re.search(r"^PORTABLE_DIR := (\S+)$", MAKEFILE, flags=re.MULTILINE)
    assert portable_dir is not None
    assert f"bin=${{CARGO_TARGET_DIR:-target}}{portable_dir.group(1).removeprefix('target')}\n" in script
