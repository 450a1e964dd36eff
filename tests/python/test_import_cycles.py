"""The import-cycle checks of `make lint` (tools/rust_import_cycles.py,
tools/python_import_cycles.py) find a cycle where there is one (through
re-exports, deferred imports, subpackages) and none where there is none."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools" / "rust_import_cycles.py"


def _crate(tmp_path: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return tmp_path


def _check(root: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(TOOL), str(root)], capture_output=True, text=True, check=False)


# A facade re-exports both files; `b` uses `a` through it.
FACADE = "mod a;\nmod b;\npub use a::Alpha;\npub use b::Beta;\n"
A_ALONE = "pub struct Alpha;\n"
B_USES_A = "use crate::Alpha;\npub struct Beta(pub Alpha);\n"


def test_files_that_use_each_other_through_a_facade_are_a_cycle(tmp_path: Path) -> None:
    a_uses_b = "pub struct Alpha;\npub fn make() -> crate::Beta { crate::Beta(Alpha) }\n"
    root = _crate(tmp_path, {"lib.rs": FACADE, "a.rs": a_uses_b, "b.rs": B_USES_A})
    result = _check(root)
    assert result.returncode == 1
    assert "import cycle among 2 files" in result.stdout
    assert "a.rs" in result.stdout and "b.rs" in result.stdout


def test_a_one_way_dependency_and_the_facade_itself_are_no_cycle(tmp_path: Path) -> None:
    root = _crate(tmp_path, {"lib.rs": FACADE, "a.rs": A_ALONE, "b.rs": B_USES_A})
    result = _check(root)
    assert result.returncode == 0, result.stdout
    assert "3 files, 1 file dependencies" in result.stdout


def test_a_cycle_through_super_and_a_nested_module_is_found(tmp_path: Path) -> None:
    files = {
        "lib.rs": "pub mod m;\n",
        "m/mod.rs": "mod inner;\npub fn outer() { inner::deep() }\n",
        "m/inner.rs": "pub fn deep() {}\npub fn back() { super::outer() }\n",
    }
    result = _check(_crate(tmp_path, files))
    assert result.returncode == 1
    assert "m/inner.rs" in result.stdout


def test_uses_inside_test_modules_are_left_out(tmp_path: Path) -> None:
    a_tests_b = A_ALONE + "#[cfg(test)]\nmod tests {\n    use crate::Beta;\n}\n"
    root = _crate(tmp_path, {"lib.rs": FACADE, "a.rs": a_tests_b, "b.rs": B_USES_A})
    assert _check(root).returncode == 0


PY_TOOL = ROOT / "tools" / "python_import_cycles.py"


def _check_package(package: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(PY_TOOL), str(package)], capture_output=True, text=True, check=False)


def _package(tmp_path: Path, files: dict[str, str]) -> Path:
    package = tmp_path / "pkg"
    for name, text in {"__init__.py": "", **files}.items():
        path = package / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return package


def test_python_modules_that_import_each_other_are_a_cycle_even_when_deferred(tmp_path: Path) -> None:
    files = {"a.py": "from pkg import b\n", "b.py": "def f() -> None:\n    from pkg.a import x\n"}
    result = _check_package(_package(tmp_path, files))
    assert result.returncode == 1
    assert "pkg.a" in result.stdout and "pkg.b" in result.stdout


def test_python_subpackages_that_need_each_other_are_a_cycle(tmp_path: Path) -> None:
    files = {
        "s/__init__.py": "",
        "s/one.py": "from pkg.t.two import y\n",
        "t/__init__.py": "",
        "t/two.py": "y = 1\n",
        "t/three.py": "from ..s import four\n",
        "s/four.py": "z = 2\n",
    }
    result = _check_package(_package(tmp_path, files))
    assert result.returncode == 1


def test_python_one_way_imports_are_no_cycle(tmp_path: Path) -> None:
    files = {"a.py": "from pkg import b\n", "b.py": "import os\n"}
    assert _check_package(_package(tmp_path, files)).returncode == 0
