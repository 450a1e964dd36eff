"""The commands the README promises exist in the Makefile (two targets were
lost in merges before this test: `bench-uq`, `mutants`)."""

from __future__ import annotations

import re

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
