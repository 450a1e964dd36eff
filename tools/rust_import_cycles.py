#!/usr/bin/env python3
"""Finds import cycles between the files of a Rust crate.

    tools/rust_import_cycles.py CRATE_SRC [CRATE_SRC ...]

Each file is a node. File A depends on file B when A names (in a `use` or in
a path such as `crate::a::b::Item`) an item that B defines; re-exports are
followed to the file that defines the item, so a module's facade (`pub use`)
is not a dependency of its own. Paths may start at `crate`, `self`,
`super`, a child module or an imported name. Naming a module itself as a namespace is no
dependency. `#[cfg(test)]` blocks are left out: tests may use anything.

Prints every cycle (a strongly connected component of two or more files) and
exits 1 if there is one, else prints the number of files and dependencies and
exits 0.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

ITEM = re.compile(
    r"^\s*(?:pub(?:\([^)]*\))?\s+)?(?:(?:unsafe|async|const|extern\s+\"C\")\s+)*"
    r"(?:fn|struct|enum|trait|type|const|static|union)\s+([A-Za-z_]\w*)",
    re.MULTILINE,
)
MACRO = re.compile(r"^\s*macro_rules!\s*([A-Za-z_]\w*)", re.MULTILINE)
USE = re.compile(r"^\s*(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);", re.MULTILINE)
CHILD_MOD = re.compile(r"^\s*(?:#\[[^\]]*\]\s*)*(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*;", re.MULTILINE)
PATH = re.compile(r"(?<![\w:])[A-Za-z_]\w*(?:\s*::\s*[A-Za-z_]\w*)+")
TEST_BLOCK = re.compile(r"^\s*#\[cfg\(test\)\]\s*\n", re.MULTILINE)
COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)
STRING = re.compile(r'"(?:\\.|[^"\\])*"')

Module = tuple[str, ...]


@dataclass
class Source:
    """One file of the crate: the module it is, what it defines and imports."""

    path: Path
    module: Module
    text: str
    children: set[str] = field(default_factory=set)
    items: set[str] = field(default_factory=set)
    aliases: dict[str, list[str]] = field(default_factory=dict)
    globs: list[list[str]] = field(default_factory=list)
    imports: list[list[str]] = field(default_factory=list)


def module_of(root: Path, path: Path) -> Module:
    """`src/a/b.rs` and `src/a/b/mod.rs` are `a::b`; `lib.rs`/`main.rs` the root."""
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "mod" or (len(parts) == 1 and parts[0] in ("lib", "main")):
        parts.pop()
    return tuple(parts)


def without_tests(text: str) -> str:
    """The text up to the first `#[cfg(test)]` item and from after its block."""
    out: list[str] = []
    pos = 0
    for match in TEST_BLOCK.finditer(text):
        if match.start() < pos:
            continue
        out.append(text[pos : match.start()])
        brace = text.find("{", match.end())
        semicolon = text.find(";", match.end())
        if brace == -1 or (semicolon != -1 and semicolon < brace):
            pos = semicolon + 1
            continue
        depth = 0
        i = brace
        while i < len(text):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            if depth == 0:
                break
            i += 1
        pos = i + 1
    out.append(text[pos:])
    return "".join(out)


def expand_use(tree: str) -> list[tuple[list[str], str | None]]:
    """`a::{b, c::d as e, f::*}` -> [(path, alias)]: alias None for a glob."""
    tree = re.sub(r"\s+", "", tree)
    results: list[tuple[list[str], str | None]] = []

    def walk(prefix: list[str], part: str) -> None:
        if "{" in part:
            head, _, rest = part.partition("{")
            inner = rest[: rest.rindex("}")]
            base = prefix + [s for s in head.split("::") if s]
            depth, start = 0, 0
            for i, ch in enumerate(inner):
                depth += {"{": 1, "}": -1}.get(ch, 0)
                if ch == "," and depth == 0:
                    walk(base, inner[start:i])
                    start = i + 1
            if inner[start:]:
                walk(base, inner[start:])
            return
        name, _, alias = part.partition("as")
        segments = prefix + [s for s in name.split("::") if s]
        if not segments:
            return
        if segments[-1] == "*":
            results.append((segments[:-1], None))
        elif segments[-1] == "self":
            results.append((segments[:-1], alias or segments[-2]))
        else:
            results.append((segments, alias or segments[-1]))

    walk([], tree)
    return results


class Crate:
    """The files of one crate and the resolution of paths to defining files."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.sources: dict[Module, Source] = {}
        for path in sorted(root.rglob("*.rs")):
            if "bin" in path.relative_to(root).parts:
                continue
            text = STRING.sub('""', COMMENT.sub("", path.read_text()))
            source = Source(path, module_of(root, path), without_tests(text))
            source.children = set(CHILD_MOD.findall(source.text))
            source.items = set(ITEM.findall(source.text)) | set(MACRO.findall(source.text))
            for public, tree in USE.findall(source.text):
                for segments, alias in expand_use(tree):
                    if not public:
                        source.imports.append(segments)
                    if alias is None:
                        source.globs.append(segments)
                    else:
                        source.aliases[alias] = segments
            self.sources[source.module] = source

    def absolute(self, module: Module, segments: list[str]) -> tuple[Module, list[str]] | None:
        """Where a path written in `module` starts, and what is left of it."""
        head, rest = segments[0], segments[1:]
        if head == "crate":
            return (), rest
        if head == "self":
            return module, rest
        if head == "super":
            up = module[:-1]
            while rest and rest[0] == "super":
                up, rest = up[:-1], rest[1:]
            return up, rest
        source = self.sources.get(module)
        if source is not None and (head in source.children or head in source.aliases or head in source.items):
            return module, segments
        return None

    def resolve(self, module: Module, segments: list[str], depth: int = 0) -> Source | None:
        """The file that defines what `segments` names inside `module`, if in this crate
        (None for a module named as a namespace, or a name from outside the crate)."""
        source = self.sources.get(module)
        if source is None or not segments or depth > 32:
            return None
        head, rest = segments[0], segments[1:]
        if head in source.children:
            return self.resolve((*module, head), rest, depth + 1)
        if head in source.items:
            return source
        imported = [source.aliases[head]] if head in source.aliases else [[*glob, head] for glob in source.globs]
        for path in imported:
            start = self.absolute(module, path)
            found = None if start is None else self.resolve(start[0], start[1] + rest, depth + 1)
            if found is not None:
                return found
        return None

    def dependencies(self) -> dict[Path, set[Path]]:
        """File -> the files whose items it names."""
        graph: dict[Path, set[Path]] = {s.path: set() for s in self.sources.values()}
        for source in self.sources.values():
            # A re-export (`pub use`) is the facade's, not a dependency.
            paths = list(source.imports)
            paths += [re.sub(r"\s+", "", p).split("::") for p in PATH.findall(USE.sub("", source.text))]
            for segments in paths:
                start = self.absolute(source.module, segments)
                if start is None:
                    continue
                target = self.resolve(start[0], start[1])
                if target is not None and target.path != source.path:
                    graph[source.path].add(target.path)
        return graph


def cycles(graph: dict[Path, set[Path]]) -> list[list[Path]]:
    """The strongly connected components of two or more files (Tarjan)."""
    index: dict[Path, int] = {}
    low: dict[Path, int] = {}
    stack: list[Path] = []
    on_stack: set[Path] = set()
    found: list[list[Path]] = []

    def visit(node: Path) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for succ in sorted(graph[node]):
            if succ not in index:
                visit(succ)
                low[node] = min(low[node], low[succ])
            elif succ in on_stack:
                low[node] = min(low[node], index[succ])
        if low[node] == index[node]:
            component: list[Path] = []
            while True:
                top = stack.pop()
                on_stack.discard(top)
                component.append(top)
                if top == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    sys.setrecursionlimit(10_000)
    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def main(roots: list[str]) -> int:
    failed = False
    for root in roots:
        graph = Crate(Path(root)).dependencies()
        found = cycles(graph)
        edges = sum(len(v) for v in graph.values())
        if not found:
            print(f"{root}: no import cycle ({len(graph)} files, {edges} file dependencies)")
        for component in found:
            failed = True
            members = set(component)
            print(f"{root}: import cycle among {len(component)} files:")
            for path in component:
                uses = sorted(str(p) for p in graph[path] & members)
                print(f"  {path} -> {', '.join(uses)}")
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1:]))
