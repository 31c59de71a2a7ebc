"""The type stub `funis/_core.pyi` against the built module (issue 13): every class, function,
method, property, constructor and constant it declares exists, with the same parameters in the same order, and
the module has nothing it does not declare."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

from funis import _core

STUB = Path(__file__).resolve().parents[2] / "python" / "funis" / "_core.pyi"
# Type aliases of the stub, not objects of the module.
ALIASES = {"ProgressCallback", "SharesCallback", "Floats", "ConstraintPairs"}


def parameters(node: ast.FunctionDef) -> list[str]:
    names = [a.arg for a in node.args.posonlyargs + node.args.args + node.args.kwonlyargs]
    return [n for n in names if n != "self"]


def native_parameters(obj: object) -> list[str]:
    return [p for p in inspect.signature(obj).parameters if p not in ("self", "py")]  # type: ignore[arg-type]


def test_the_stub_declares_the_module() -> None:
    tree = ast.parse(STUB.read_text())
    declared = set()
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            declared.add(node.name)
            assert parameters(node) == native_parameters(getattr(_core, node.name)), node.name
        elif isinstance(node, ast.ClassDef):
            declared.add(node.name)
            cls = getattr(_core, node.name)
            members = {m.name for m in node.body if isinstance(m, ast.FunctionDef) and m.name != "__init__"}
            assert members == {n for n in dir(cls) if not n.startswith("_")}, node.name
            for item in node.body:
                if not isinstance(item, ast.FunctionDef):
                    continue
                if item.name == "__init__":    # a constructor: the class's own signature
                    assert parameters(item) == native_parameters(cls), f"{node.name}()"
                    continue
                member = getattr(cls, item.name)
                is_property = any(isinstance(d, ast.Name) and d.id == "property" for d in item.decorator_list)
                assert isinstance(member, property) or not is_property or hasattr(member, "__get__"), item.name
                if not is_property:
                    assert parameters(item) == native_parameters(member), f"{node.name}.{item.name}"
        elif isinstance(node, (ast.AnnAssign, ast.Assign)):
            name = node.target.id if isinstance(node, ast.AnnAssign) else node.targets[0].id  # type: ignore[union-attr]
            declared.add(name)
            assert name in ALIASES or hasattr(_core, name), name
    public = {n for n in dir(_core) if not n.startswith("_")} | {"__version__"}
    assert public - declared == set(), f"undeclared in the stub: {sorted(public - declared)}"
