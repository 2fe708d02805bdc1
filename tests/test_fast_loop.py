"""The fast loop (``make test-fast``, ``pytest -m "not slow"``) reaches every module of the package.

A module is reached when a test file holding a test not marked slow (itself, its class or
its file's ``pytestmark``) loads it: imports it (or a test helper of ``tests/`` that does),
runs a command of the command line that it defines (a list literal naming the command, as
``main(["run", ...])`` gets), or calls the public API through ``wearlife.run(...)`` and the
like, or imports a module that imports it, directly or further down. Imports are read from
the syntax trees, inside functions too; the command line's table of command modules and the
package's lazy front door are followed by name, as they are at run time.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

from wearlife.cli.commands import COMMANDS

TESTS = Path(__file__).resolve().parent
SRC = TESTS.parent / "src" / "wearlife"
API = frozenset({"run", "sweep", "reliability", "load_case", "Result", "SweepResult"})
#: The lazy front door: what it imports inside functions is what the API calls load, so only
#: its module-level imports count (the API call itself is found by name).
FRONT_DOOR = frozenset({"wearlife", "wearlife.callable_module"})


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(SRC.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(p): p for p in SRC.rglob("*.py")}
HELPERS = {p.stem: p for p in TESTS.glob("*.py") if not p.name.startswith("test_")}


@functools.cache
def _tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(encoding="utf-8"))


def imported_names(
    tree: ast.AST, module: str = "", is_package: bool = False, *, top_only: bool = False
) -> set[str]:
    """Names ``tree`` imports, anywhere or at module level only (``from a import b``: a, a.b)."""
    names: set[str] = set()
    nodes = tree.body if top_only else ast.walk(tree)
    for node in nodes:
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = module.split(".")
                parts = parts[: len(parts) - node.level + (1 if is_package else 0)]
                base = ".".join([*parts, node.module] if node.module else parts)
            names.add(base)
            names.update(f"{base}.{alias.name}" for alias in node.names)
    return names


def run_time_names(tree: ast.AST) -> set[str]:
    """Modules a test loads by name at run time: the commands it runs, the API it calls."""
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.List | ast.Tuple):
            words = [e.value for e in node.elts if isinstance(e, ast.Constant)]
            words = [w for w in words if isinstance(w, str) and not w.startswith("-")]
            if words and words[0] in COMMANDS:
                names.update(f"wearlife.cli.{m}" for m in COMMANDS[words[0]][0])
        elif (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id == "wearlife"
            and node.attr in API
        ):
            names.add("wearlife.api")
    return names


def _with_parents(name: str) -> set[str]:
    """``name`` and the packages above it (importing a module runs their ``__init__``)."""
    parts = name.split(".")
    return {".".join(parts[:i]) for i in range(1, len(parts) + 1)}


def reached(files: list[Path]) -> set[str]:
    """The package modules that the test files ``files`` load (see the module docstring)."""
    todo: list[str] = []
    for path in files:
        tree = _tree(path)
        for name in imported_names(tree) | run_time_names(tree):
            todo.extend(_with_parents(name))
    loaded: set[str] = set()
    while todo:
        name = todo.pop()
        path = MODULES.get(name) or HELPERS.get(name)
        if name in loaded or path is None:
            continue
        loaded.add(name)
        tree = _tree(path)
        top_only = name in FRONT_DOOR
        found = imported_names(tree, name, path.name == "__init__.py", top_only=top_only)
        if name in HELPERS:
            found |= run_time_names(tree)
        todo.extend(n for f in found for n in _with_parents(f) if n not in loaded)
    return loaded & MODULES.keys()


def _marked_slow(decorators: list[ast.expr]) -> bool:
    return any(ast.unparse(d).endswith("mark.slow") for d in decorators)


def has_fast_test(tree: ast.Module) -> bool:
    """Whether a test file holds a test function that is not marked slow."""
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else []
        if any(isinstance(t, ast.Name) and t.id == "pytestmark" for t in targets):
            if "mark.slow" in ast.unparse(node.value):
                return False
    tests = [(f, []) for f in tree.body if isinstance(f, ast.FunctionDef)]
    for cls in tree.body:
        if isinstance(cls, ast.ClassDef) and cls.name.startswith("Test"):
            tests += [(f, cls.decorator_list) for f in cls.body if isinstance(f, ast.FunctionDef)]
    return any(
        f.name.startswith("test") and not _marked_slow(f.decorator_list + outer)
        for f, outer in tests
    )


def fast_files(folder: Path = TESTS) -> list[Path]:
    """The test files of ``folder`` with at least one test not marked slow."""
    return [path for path in sorted(folder.glob("test_*.py")) if has_fast_test(_tree(path))]


def test_fast_tests_reach_every_module():
    missing = sorted(MODULES.keys() - reached(fast_files()))
    assert not missing, f"no test outside the slow ones loads {missing}"


def test_a_module_loaded_only_by_slow_tests_is_missing(tmp_path):
    (tmp_path / "test_a.py").write_text(
        "import pytest\nfrom wearlife.waves import dispersion\n\n\n"
        "@pytest.mark.slow\ndef test_a():\n    pass\n"
    )
    (tmp_path / "test_b.py").write_text(
        "import pytest\npytestmark = pytest.mark.slow\n\n\n"
        "def test_b():\n    from wearlife.hydro import ogilvie\n"
    )
    (tmp_path / "test_c.py").write_text(
        "class TestC:\n    def test_c(self):\n        from wearlife import errors\n"
    )
    assert fast_files(tmp_path) == [tmp_path / "test_c.py"]
    assert reached(fast_files(tmp_path)) == {"wearlife", "wearlife.errors"}


def test_commands_run_and_the_api_called_by_name_are_reached(tmp_path):
    cli = tmp_path / "test_cli.py"
    cli.write_text("from wearlife.cli import main\n\n\ndef test_x():\n    main(['-v', 'rii'])\n")
    assert "wearlife.cli.rii" in reached([cli]) and "wearlife.cli.sweep" not in reached([cli])
    api = tmp_path / "test_api.py"
    api.write_text("import wearlife\n\n\ndef test_x():\n    wearlife.run('case.toml')\n")
    assert "wearlife.api" in reached([api])
