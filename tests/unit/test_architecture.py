"""The core crate's structure (issue 13): its folders are layers whose dependencies run one way, and
no two files import each other, directly or through others. Read from the sources, `#[cfg(test)]`
modules left out (a test may use a higher layer to build its inputs)."""

from __future__ import annotations

import re
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / "crates" / "funis" / "src"

# Lowest first; a module may use its own layer and the ones before it. lib.rs and error.rs (the one
# error over every layer's) are the top.
LAYERS = [["interval"], ["solver"], ["robot"], ["io"], ["statics"], ["cable"], ["collision"], ["constraints"],
          ["analysis"], ["job"], ["trajectory"], ["synthesis"], ["error", "lib"]]
RANK = {name: k for k, layer in enumerate(LAYERS) for name in layer}


def module_of(path: Path) -> list[str]:
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] == "mod":
        parts = parts[:-1]
    return parts or ["lib"]


def sources() -> dict[tuple[str, ...], str]:
    out = {}
    for path in SRC.rglob("*.rs"):
        text = path.read_text()
        cut = text.find("#[cfg(test)]")
        code = text if cut < 0 else text[:cut]
        # Comments (docs name other layers in prose and links) are not dependencies.
        out[tuple(module_of(path))] = re.sub(r"//[^\n]*", "", code)
    return out


def imports(module: tuple[str, ...], text: str, modules: set[tuple[str, ...]]) -> set[tuple[str, ...]]:
    """The modules (files) `module` names through `crate::` and `super::` paths (from `a/b.rs` or
    `a/mod.rs` alike, `super::x` is the sibling or parent `x` of `module[:-1]`)."""
    found = set()
    word = r"[a-z_][a-z0-9_]*"
    paths = [("crate",) + tuple(p.split("::")) for p in re.findall(rf"\bcrate::((?:{word}::)*{word})", text)]
    paths += [("super",) + tuple(p.split("::")) for p in re.findall(rf"\bsuper::((?:{word}::)*{word})", text)]
    # The crate-wide error is error.rs's.
    paths += [("crate", "error") for _ in re.findall(r"\bcrate::Error\b", text)]
    for root, items in re.findall(r"use (crate|super)::\{([^;]*)\};", text, re.S):
        paths += [(root, item) for item in re.findall(rf"\b({word})(?:::|\s*[,}}]|\s*$)", items)]
    for path in paths:
        target = (() if path[0] == "crate" else module[:-1]) + path[1:]
        # The longest prefix that is a module.
        while target and target not in modules:
            target = target[:-1]
        if target and target != module:
            found.add(target)
    return found


def test_folders_are_layers_and_files_have_no_cycle() -> None:
    src = sources()
    modules = set(src)
    edges = {m: imports(m, text, modules) for m, text in src.items()}
    wrong = []
    for m, targets in edges.items():
        for t in targets:
            a, b = RANK.get(m[0], -1), RANK.get(t[0], -1)
            if a < 0 or b < 0:
                wrong.append(f"{'/'.join(m)} → {'/'.join(t)}: a folder of no layer")
            elif b > a:
                wrong.append(f"{'/'.join(m)} → {'/'.join(t)}: a lower layer uses a higher one")
    assert not wrong, "\n".join(sorted(wrong))
    # Files: no cycle (a module index, mod.rs, re-exports its children and is left out).
    files = {m for m in modules if not any(n[:len(m)] == m and len(n) > len(m) for n in modules)}
    graph = {m: {t for t in edges[m] if t in files} for m in files}
    state: dict[tuple[str, ...], int] = {}
    def visit(m: tuple[str, ...], stack: list[tuple[str, ...]]) -> list[str] | None:
        state[m] = 1
        for t in graph[m]:
            if state.get(t) == 1:
                return ["/".join(x) for x in stack[stack.index(t):] + [t]] if t in stack else ["/".join(m), "/".join(t)]
            if state.get(t) is None:
                cycle = visit(t, stack + [t])
                if cycle:
                    return cycle
        state[m] = 2
        return None
    for m in sorted(files):
        if m not in state:
            cycle = visit(m, [m])
            assert cycle is None, "import cycle: " + " → ".join(cycle)
