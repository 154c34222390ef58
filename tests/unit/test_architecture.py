"""The layout of the package (docs/architecture.md): stages import downwards only, no cycles,
no flat modules but the four that belong at the top, modules a reader can hold in their head.

The rules are read from the source with :mod:`ast`, so an import inside a function counts as
much as one at the top. Run ``python -m pytest tests/unit/test_architecture.py -q`` after moving
code; each failure names the module and the import.
"""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "ocl_sim"

#: The stages in the order data flows (docs/architecture.md). A module may import its own
#: package and any package of a lower rank, never one of the same rank or above.
RANK = {
    "__init__": 0,
    "errors": 0,
    "paths": 0,
    "results": 1,
    "spec": 2,
    "standards": 2,
    "model": 3,
    "solve": 4,
    "post": 5,
    "assess": 6,
    "report": 7,
    "run": 8,
    "batch": 9,
    "cli": 10,
}

#: Flat modules directly in ``ocl_sim/`` (the command line, the error types, the data folders).
FLAT = {"__init__", "cli", "cli_pantograph", "errors", "paths"}

#: Imports that may sit inside a function: optional extras and platform-only modules, which a
#: plain install must not need at import time.
DEFERRED_ALLOWED = {"dask", "distributed", "fcntl"}

#: Modules whose functions may import the package's stages: the command line loads the stage a
#: command calls when that command runs (``ocl --help`` 0.2 s instead of 1.9 s, ocl_sim/cli.py).
DEFERRED_STAGES_ALLOWED = {"ocl_sim.cli", "ocl_sim.cli_pantograph"}

MAX_LINES = 400


def _modules() -> dict[str, Path]:
    mods = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__" and len(parts) > 1:
            parts = parts[:-1]
        mods[".".join(parts)] = path
    return mods


MODULES = _modules()


def _unit(module: str) -> str:
    """The stage a module belongs to: its package below ``ocl_sim``, or the flat module."""
    parts = module.split(".")
    if len(parts) == 1:
        return "__init__"
    return "cli" if parts[1] == "cli_pantograph" else parts[1]  # a sub-app of the command line


def _module_level(tree: ast.Module) -> set[int]:
    """Ids of the statements run at import time: the module body and the bodies of its
    top-level ``try``/``if`` blocks (a guarded import of an optional library counts as top)."""
    ids: set[int] = set()
    stack = list(tree.body)
    while stack:
        node = stack.pop()
        ids.add(id(node))
        if isinstance(node, ast.Try):
            stack += [*node.body, *node.orelse, *node.finalbody]
            for handler in node.handlers:
                stack += handler.body
        elif isinstance(node, ast.If):
            stack += [*node.body, *node.orelse]
    return ids


def _imports(path: Path) -> list[tuple[int, str, bool]]:
    """``(line, imported ocl_sim module, at top level)`` for every internal import."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    top = _module_level(tree)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            base = node.module
            names = [
                f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in node.names
            ]
        else:
            continue
        for name in names:
            if name == "ocl_sim" or name.startswith("ocl_sim."):
                found.append((node.lineno, name, id(node) in top))
    return found


def _deferred_external(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    top = _module_level(tree)
    bad = []
    for node in ast.walk(tree):
        if id(node) in top or not isinstance(node, ast.Import | ast.ImportFrom):
            continue
        name = node.module if isinstance(node, ast.ImportFrom) else node.names[0].name
        if name and name.split(".")[0] not in DEFERRED_ALLOWED | {"ocl_sim"}:
            bad.append((node.lineno, name))
    return bad


def test_every_stage_has_a_rank():
    units = {_unit(m) for m in MODULES}
    assert units <= set(RANK), f"packages without a rank in RANK: {sorted(units - set(RANK))}"


def test_no_flat_module_but_the_four():
    flat = {m.split(".")[1] for m in MODULES if m.count(".") == 1 and MODULES[m].parent == PACKAGE}
    assert flat <= FLAT, f"flat modules in ocl_sim/: {sorted(flat - FLAT)}"


def test_imports_flow_downwards_only():
    upward = []
    for module, path in MODULES.items():
        own = _unit(module)
        for line, target, _ in _imports(path):
            other = _unit(target)
            if other == own:
                continue
            if RANK[other] >= RANK[own]:
                upward.append(f"{path.relative_to(PACKAGE.parent)}:{line}: {own} imports {target}")
    assert not upward, "imports against the flow:\n" + "\n".join(sorted(set(upward)))


def test_no_import_cycles():
    graph = {
        m: {t for _, t, _ in _imports(p) if t in MODULES and t != m} for m, p in MODULES.items()
    }
    # a package's __init__ is imported by each of its modules' imports; they are all empty
    state: dict[str, int] = {}
    cycles = []

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycles.append(" -> ".join([*stack[stack.index(nxt) :], nxt]))
            elif nxt not in state:
                visit(nxt, [*stack, nxt])
        state[node] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


def test_package_inits_are_empty():
    # an __init__ that imports its modules would hide the real dependencies and make cycles;
    # a docstring saying what the package is for is welcome
    full = [str(p) for m, p in MODULES.items() if p.name == "__init__.py" and m != "ocl_sim"]
    code = [
        p
        for p in full
        if any(
            not (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant))
            for n in ast.parse(Path(p).read_text(encoding="utf-8")).body
        )
    ]
    assert not code, f"package __init__ files with code: {code}"


def test_modules_stay_short():
    long = {
        str(p.relative_to(PACKAGE.parent)): n
        for p in MODULES.values()
        if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES
    }
    assert not long, f"modules over {MAX_LINES} lines: {long}"


def test_imports_at_the_top():
    deferred = []
    for module, path in MODULES.items():
        rel = path.relative_to(PACKAGE.parent)
        if module not in DEFERRED_STAGES_ALLOWED:
            deferred += [f"{rel}:{line}: {name}" for line, name, top in _imports(path) if not top]
        deferred += [f"{rel}:{line}: {name}" for line, name in _deferred_external(path)]
    assert not deferred, "imports inside functions (only optional extras may be):\n" + "\n".join(
        sorted(set(deferred))
    )
