"""Refuse an import cycle in a Python package (`make lint`; hexa_uq by default).

    python tools/python_import_cycles.py [PACKAGE_DIR]

Reads every `import` and `from ... import` statement of the package's
modules with `ast` (those inside functions too: a deferred import is still a
dependency), resolves relative imports, and builds two graphs:

* modules: one node per file, a subpackage's `__init__.py` its own node.
  `from a.b import c` depends on the module `a.b.c` if there is one, else on
  `a.b` (the name is defined in it). The parent packages a submodule import
  initializes are not counted: `__init__` files are kept thin instead.
* subpackages: the modules of each direct subpackage merged into one node (a
  top-level module stays its own node), so that two subpackages that need
  each other are refused even when no two modules do.

Prints each cycle found (as `a -> b -> a`) and exits 1, else exits 0.
Imports of other packages are ignored.
"""

from __future__ import annotations

import ast
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path

DEFAULT_PACKAGE = Path(__file__).resolve().parents[1] / "python" / "src" / "hexa_uq"

Graph = dict[str, set[str]]


def module_name(package_dir: Path, path: Path) -> str:
    """`hexa_uq/fmu/archive.py` -> `hexa_uq.fmu.archive`; `hexa_uq/fmu/__init__.py` -> `hexa_uq.fmu`."""
    parts = [package_dir.name, *path.relative_to(package_dir).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules_of(package_dir: Path) -> dict[str, Path]:
    """Every module of the package (its .py files), by dotted name."""
    return {module_name(package_dir, path): path for path in sorted(package_dir.rglob("*.py"))}


def imported(name: str, path: Path, known: Iterable[str]) -> set[str]:
    """The package's modules that the module `name` (the file `path`) imports."""
    modules = set(known)
    is_package = path.name == "__init__.py"
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                found.add(alias.name)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                # Relative: level 1 is the module's own package (a package's __init__ is its own).
                base = name.split(".") if is_package else name.split(".")[:-1]
                anchor = base[: len(base) - (node.level - 1)]
                source = ".".join([*anchor, node.module] if node.module else anchor)
            else:
                source = node.module or ""
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                found.add(submodule if submodule in modules else source)
    return {m for m in found if m in modules and m != name}


def module_graph(package_dir: Path) -> Graph:
    modules = modules_of(package_dir)
    return {name: imported(name, path, modules) for name, path in modules.items()}


def subpackage_of(module: str, package: str, subpackages: set[str]) -> str:
    """The direct subpackage of `package` that holds `module`, or the module itself."""
    parts = module.split(".")
    head = ".".join(parts[:2])
    return head if len(parts) >= 2 and head in subpackages and head != package else module


def subpackage_graph(graph: Mapping[str, set[str]], package: str, package_dir: Path) -> Graph:
    subpackages = {module_name(package_dir, p) for p in package_dir.glob("*/__init__.py")}
    merged: Graph = {}
    for module, targets in graph.items():
        node = subpackage_of(module, package, subpackages)
        edges = merged.setdefault(node, set())
        edges.update(t for t in (subpackage_of(t, package, subpackages) for t in targets) if t != node)
    return merged


def cycles(graph: Mapping[str, set[str]]) -> list[list[str]]:
    """One cycle through each strongly connected component that has one
    (Tarjan's algorithm), as the path `a, b, ..., a`."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in sorted(graph.get(node, ())):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1 or node in graph.get(node, ()):
                components.append(component)

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return [cycle_in(graph, set(component)) for component in components]


def cycle_in(graph: Mapping[str, set[str]], component: set[str]) -> list[str]:
    """A shortest cycle through the component's first member, within the component (breadth first)."""
    start = min(component)
    parents: dict[str, str] = {}
    frontier = [start]
    while frontier:
        following = []
        for node in frontier:
            for target in sorted(graph.get(node, set()) & component):
                if target == start:
                    path = [node]
                    while path[-1] != start:
                        path.append(parents[path[-1]])
                    return [*reversed(path), start]
                if target not in parents:
                    parents[target] = node
                    following.append(target)
        frontier = following
    raise AssertionError(f"no cycle through {start}")


def main(argv: list[str]) -> int:
    package_dir = Path(argv[0]).resolve() if argv else DEFAULT_PACKAGE
    if not (package_dir / "__init__.py").is_file():
        print(f"{package_dir}: not a package (no __init__.py)", file=sys.stderr)
        return 2
    graph = module_graph(package_dir)
    found = [("module", c) for c in cycles(graph)]
    found += [("subpackage", c) for c in cycles(subpackage_graph(graph, package_dir.name, package_dir))]
    for kind, cycle in found:
        print(f"{package_dir.name}: import cycle between {kind}s: {' -> '.join(cycle)}")
    if not found:
        print(f"{package_dir.name}: {len(graph)} modules, no import cycle")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
