"""The solver's dependencies point one way: every import of solver/, those inside functions
included, read from the source (not from what happens to be imported at run time)."""

import ast
from pathlib import Path

import pytest

SOLVER = Path(__file__).resolve().parents[1] / "solver"
# Layers from the bottom up, by folder (states is one module); a module may import its own layer
# or one below it, never above. io is base-level: files and cells, no physics. Modules in no
# layer are the top: the CLI and the package's public face.
LAYERS = ("base", "vehicle", "kernel", "states", "studies")
FOLDER_LAYER = {"base": "base", "io": "base", "vehicle": "vehicle", "kernel": "kernel",
                "states": "states", "studies": "studies"}


def _module_name(path: Path) -> str:
    parts = path.with_suffix("").relative_to(SOLVER.parent).parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(SOLVER.rglob("*.py"))}


def _imports(name: str):
    """(imported module, imported name or None, line) for every import statement of a module."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, None, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            for alias in node.names:
                yield target, alias.name, node.lineno


def _edges():
    """{module: {solver module it imports: line}}; `from pkg import mod` counts as mod."""
    edges = {}
    for name in MODULES:
        out = edges.setdefault(name, {})
        for target, imported, line in _imports(name):
            if imported and f"{target}.{imported}" in MODULES:
                target = f"{target}.{imported}"
            if target in MODULES and target != name:
                out.setdefault(target, line)
    return edges


def _layer(name: str) -> str | None:
    """The layer of a module: its folder under solver/, or its own name for a top module."""
    parts = name.split(".")
    return FOLDER_LAYER.get(parts[1]) if len(parts) > 1 else None


def test_the_walk_sees_imports_inside_functions():
    """The walk is of the syntax tree: an import inside a function body is an edge too."""
    tree = ast.parse("def f():\n    from .kernel.batch import as_batch\n")
    assert any(isinstance(n, ast.ImportFrom) and n.module == "kernel.batch"
               for n in ast.walk(tree))
    assert len(MODULES) > 20 and sum(map(len, _edges().values())) > 40


def test_no_import_cycle_in_solver():
    edges = _edges()
    state, stack = {}, []

    def visit(name):
        state[name] = "open"
        stack.append(name)
        for target in sorted(edges[name]):
            if state.get(target) == "open":
                cycle = stack[stack.index(target):] + [target]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if target not in state:
                visit(target)
        stack.pop()
        state[name] = "done"

    for name in sorted(edges):
        if name not in state:
            visit(name)


def test_no_private_name_imported_from_another_module():
    crossing = [f"{name}:{line} imports {target}.{imported}"
                for name in MODULES for target, imported, line in _imports(name)
                if target.startswith("solver") and target != name and imported
                and imported.startswith("_") and imported != "__version__"]
    assert not crossing, crossing


def test_dependencies_point_down_the_layers():
    """cli -> studies -> states -> kernel -> vehicle -> base: no module imports a layer above
    its own, and the layers hold every module but the package's top."""
    edges = _edges()
    upward = []
    for name, targets in edges.items():
        mine = _layer(name)
        if mine is None:
            continue
        for target, line in targets.items():
            theirs = _layer(target)
            if theirs is None or LAYERS.index(theirs) > LAYERS.index(mine):
                upward.append(f"{name}:{line} ({mine}) imports {target} ({theirs or 'top'})")
    assert not upward, upward
    top = sorted(n for n in MODULES if _layer(n) is None)
    assert top == ["solver", "solver.__main__", "solver.cli"], top
