"""The house rules, read from the source (ast; nothing is imported), so that they keep holding.

* Subpackages by role import one way: each may import only the subpackages below it
  (`ALLOWED`), and no two modules import each other, directly or through others. Imports inside
  functions and under ``TYPE_CHECKING`` count: a circle hidden that way is still a circle.
* Only ``plasma_fcs.fdm`` imports ``jsbsim``; nothing outside ``plasma_fcs.cli`` imports
  ``argparse`` or the CLI.
* Library errors speak Python keywords: no error raised outside the CLI names a ``--flag``.
* At most ten plain modules at the top, none over 600 lines, ``__all__`` in every public module.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "plasma_fcs"
#: The foundations: plain modules at the top of the package, importing only each other.
TOP = "top"
#: What each subpackage may import (besides itself). The package's own face (``__init__``) and
#: ``__main__`` hand names on and are exempt.
ALLOWED: dict[str, set[str]] = {
    TOP: set(),
    "vehicles": {TOP},
    "laws": {TOP},
    "grading": {TOP},
    # the free-flight door classifies its own linearisation (grading.modes: pure numerics)
    "fdm": {TOP, "vehicles", "grading"},
    "runs": {TOP, "vehicles", "fdm", "laws", "grading"},
    "plot": {TOP, "vehicles", "laws", "grading", "runs"},
    "execution": {TOP, "vehicles", "fdm", "laws", "grading", "runs"},
    "studies": {TOP, "vehicles", "fdm", "laws", "grading", "runs", "plot", "execution"},
    "report": {TOP, "vehicles", "fdm", "laws", "grading", "runs", "plot", "execution", "studies"},
    "cli": {
        TOP,
        "vehicles",
        "fdm",
        "laws",
        "grading",
        "runs",
        "plot",
        "execution",
        "studies",
        "report",
    },
}
EXEMPT = {"plasma_fcs", "plasma_fcs.__main__"}
#: Longest module, lines: past this a module is two.
MAX_LINES = 600
#: Plain modules at the top (``__init__`` and ``__main__`` included).
MAX_TOP_MODULES = 10


def _modules() -> dict[str, Path]:
    found = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        found[".".join(parts)] = path
    return found


MODULES = _modules()


def _resolve(module: str, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    base = module.split(".")
    if not MODULES[module].name == "__init__.py":
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _imports(module: str) -> set[str]:
    """Every module of ours or outside that ``module`` imports, at any depth of its code."""
    tree = ast.parse(MODULES[module].read_text())
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(module, node)
            submodules = {f"{target}.{a.name}" for a in node.names} & MODULES.keys()
            out |= submodules  # `from plasma_fcs.runs import case` imports a module
            if len(submodules) < len(node.names):
                out.add(target)
    return out


def _ours(module: str) -> set[str]:
    """Our modules that ``module`` imports (a package's face counts as the package)."""
    return {name for name in _imports(module) if name in MODULES and name != module}


def _layer(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 2 and not (PACKAGE / parts[1]).is_dir():
        return TOP
    return parts[1] if len(parts) > 1 else TOP


def test_subpackages_import_one_way():
    wrong = []
    for module in MODULES:
        if module in EXEMPT:
            continue
        here = _layer(module)
        for target in _ours(module):
            there = _layer(target) if target != "plasma_fcs" else "plasma_fcs"
            if there != here and there not in ALLOWED[here]:
                wrong.append(f"{module} -> {target}")
    assert wrong == []


def test_no_import_circles():
    graph = {m: {t for t in _ours(m) if t not in EXEMPT} for m in MODULES if m not in EXEMPT}
    # a subpackage's face stands for its modules: importing it imports what it hands on
    state: dict[str, int] = {}
    circles = []

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                circles.append(" -> ".join(path[path.index(nxt) :] + [nxt]))
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    assert circles == []


@pytest.mark.parametrize(("library", "home"), [("jsbsim", "fdm"), ("argparse", "cli")])
def test_libraries_behind_their_door(library, home):
    users = [
        m
        for m in MODULES
        if any(i == library or i.startswith(library + ".") for i in _imports(m))
        and _layer(m) != home
    ]
    assert users == []


def test_nothing_imports_the_cli():
    users = [
        m
        for m in MODULES
        if _layer(m) != "cli" and m not in EXEMPT and any(_layer(t) == "cli" for t in _ours(m))
    ]
    assert users == []


#: A flag in an error message: two dashes and a lower-case word.
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]+")


def test_library_errors_speak_python_keywords():
    """No string in a ``raise`` outside the CLI names a command-line flag."""
    wrong = []
    for module, path in MODULES.items():
        if _layer(module) == "cli":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Raise) and node.exc is not None:
                for sub in ast.walk(node.exc):
                    if (
                        isinstance(sub, ast.Constant)
                        and isinstance(sub.value, str)
                        and FLAG.search(sub.value)
                    ):
                        wrong.append(f"{module}:{node.lineno}: {sub.value[:60]!r}")
    assert wrong == []


def test_modules_are_small_and_the_top_is_short():
    long = [
        f"{m} ({n})"
        for m, p in MODULES.items()
        if (n := len(p.read_text().splitlines())) > MAX_LINES
    ]
    top = [p.name for p in PACKAGE.glob("*.py")]
    assert long == [] and len(top) <= MAX_TOP_MODULES, (long, top)


def test_every_public_module_declares_all():
    missing = [
        m
        for m, p in MODULES.items()
        if not m.rsplit(".", 1)[-1].startswith("_")
        and m not in EXEMPT
        and p.name != "__init__.py"
        and "__all__"
        not in {
            t.id
            for n in ast.parse(p.read_text()).body
            if isinstance(n, ast.Assign)
            for t in n.targets
            if isinstance(t, ast.Name)
        }
    ]
    assert missing == []


def test_every_subpackage_says_what_it_owns_and_may_import():
    silent = [
        p.parent.name
        for p in PACKAGE.glob("*/__init__.py")
        if "May import" not in (ast.get_docstring(ast.parse(p.read_text())) or "")
    ]
    assert silent == []
