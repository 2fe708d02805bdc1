"""The layer contract of the package (docs/architecture.md, "Layers"): an import points down.

Every ``import`` and ``from ... import`` of every module under ``src/wearlife`` is read from
its syntax tree, at module level and inside functions alike; only annotation imports under
``if TYPE_CHECKING:`` are left out (they load nothing at run time). Each module belongs to the
layer of its top-level package (or top-level module); a module may import its own package, any
package of its own layer, and any package of a lower layer; the packages form no cycle; the
physics and everything below it import no plotting, configuration or CLI library.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "wearlife"

#: Top to bottom; a module may import its own layer and the layers below it.
LAYERS: tuple[frozenset[str], ...] = tuple(
    frozenset(layer.split())
    for layer in (
        "cli",
        "api",
        "sweep study",
        "cases",
        "reliability published machine_run",
        "config",
        "plots report",
        "wec",
        "hydro waves hydraulics tribology engine wear dynamics measurement control",
        "results records stats residuals outdir progress interrupts formatting",
        "errors constants",
    )
)

#: The layers from ``wec`` down: no figures, no schemas, no command line.
LIGHT = frozenset().union(*LAYERS[LAYERS.index(frozenset({"wec"})) :])
HEAVY_LIBRARIES = ("matplotlib", "pydantic", "typer", "rich")

#: ``wearlife`` itself: ``__version__`` for everyone, the public API for users (lazily).
ROOT = "wearlife"
#: The front door: the root and the module that makes ``wearlife.sweep(...)`` and
#: ``wearlife.reliability(...)`` callable. Both import the API on first use only, and at import
#: time no wearlife module at all, so any layer may import them.
FACADE = frozenset({ROOT, "callable_module"})


@dataclass(frozen=True)
class Import:
    """One import statement: the importing module, what it imports, where."""

    module: str
    target: str
    line: int

    @property
    def source_package(self) -> str:
        return _package_of(self.module)

    @property
    def target_package(self) -> str:
        return _package_of(self.target)


def _package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ROOT


def _module_name(path: Path, src: Path) -> str:
    parts = list(path.relative_to(src.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imports_of(tree: ast.AST, module: str, is_package: bool, src: Path) -> list[tuple[str, int]]:
    """Absolute names imported anywhere in ``tree`` (relative imports resolved)."""
    found: list[tuple[str, int]] = []

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, ast.Import):
            found.extend((alias.name, node.lineno) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = module.split(".")
                base = base[: len(base) - node.level + (1 if is_package else 0)]
                name = ".".join([*base, node.module] if node.module else base)
            else:
                name = node.module or ""
            found.append((name, node.lineno))
            # ``from wearlife import cases`` imports the subpackage wearlife.cases
            if name == ROOT:
                found.extend(
                    (f"{ROOT}.{alias.name}", node.lineno)
                    for alias in node.names
                    if (src / alias.name).is_dir() or (src / f"{alias.name}.py").is_file()
                )
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return found


def import_graph(src: Path = SRC) -> list[Import]:
    """Every import of every module under ``src``."""
    edges = []
    for path in sorted(src.rglob("*.py")):
        module = _module_name(path, src)
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for target, line in _imports_of(tree, module, path.name == "__init__.py", src):
            edges.append(Import(module, target, line))
    return edges


def _layer_of(package: str) -> int:
    for i, layer in enumerate(LAYERS):
        if package in layer:
            return i
    raise AssertionError(f"package {package!r} is in no layer of the contract")


def _is_facade(edge: Import) -> bool:
    """An import by or of the front door (``from wearlife import __version__``)."""
    return edge.target == ROOT or FACADE & {edge.source_package, edge.target_package} != set()


def layer_violations(edges: list[Import]) -> list[str]:
    """The imports that point up (or sideways into another layer's package), as lines."""
    bad = []
    for e in edges:
        if not e.target.startswith(ROOT) or _is_facade(e):
            continue
        src, dst = e.source_package, e.target_package
        if src == dst:
            continue
        if _layer_of(dst) < _layer_of(src):
            bad.append(f"{e.module}:{e.line} imports {e.target} ({src} may not import {dst})")
    return bad


def case_module_imports(edges: list[Import]) -> list[str]:
    """Imports of one case module by another (the registry in ``cases/__init__`` excepted)."""
    prefix = f"{ROOT}.cases."
    return [
        f"{e.module}:{e.line} imports {e.target}"
        for e in edges
        if e.module.startswith(prefix) and e.target.startswith(prefix) and e.module != e.target
    ]


def package_cycles(edges: list[Import]) -> list[list[str]]:
    """Cycles of the package graph (each once, as a path that returns to its start)."""
    graph: dict[str, set[str]] = defaultdict(set)
    for e in edges:
        if e.target.startswith(ROOT) and not _is_facade(e) and e.source_package != e.target_package:
            graph[e.source_package].add(e.target_package)
    cycles, state = [], {}
    stack: list[str] = []

    def walk(node: str) -> None:
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                cycles.append([*stack[stack.index(nxt) :], nxt])
            elif nxt not in state:
                walk(nxt)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            walk(node)
    return cycles


def heavy_imports(edges: list[Import]) -> list[str]:
    """Imports of matplotlib, pydantic, typer or rich by the light layers."""
    return [
        f"{e.module}:{e.line} imports {e.target}"
        for e in edges
        if e.source_package in LIGHT and e.target.split(".")[0] in HEAVY_LIBRARIES
    ]


@pytest.fixture(scope="module")
def graph() -> list[Import]:
    return import_graph()


def test_every_package_has_a_layer(graph):
    packages = {e.source_package for e in graph} - FACADE
    on_disk = {p.stem if p.is_file() else p.name for p in SRC.iterdir()}
    assert packages <= on_disk
    for package in sorted(packages):
        _layer_of(package)


def test_imports_point_down_the_layers(graph):
    assert layer_violations(graph) == []


def test_no_package_cycles(graph):
    assert package_cycles(graph) == []


def test_no_case_module_imports_another(graph):
    """Shared builders of the case runners sit in the layers below ``cases/``."""
    assert case_module_imports(graph) == []


def test_a_case_module_importing_another_fails_the_check(graph):
    edges = _graph_with(graph, {"cases/_probe.py": "from .wec import run\n"})
    assert case_module_imports(edges) == ["wearlife.cases._probe:1 imports wearlife.cases.wec"]


def test_the_runner_importing_a_case_module_fails_the_check(graph):
    """The one WEC runner, which every WEC case kind imports, sits below ``cases/``."""
    text = (SRC / "machine_run.py").read_text(encoding="utf-8") + "from .cases import wec\n"
    edges = _graph_with(graph, {"machine_run.py": text})
    bad = sorted(set(layer_violations(edges)) - set(layer_violations(graph)))
    assert len(bad) == 1 and "machine_run may not import cases" in bad[0]


def test_physics_imports_no_plots_schemas_or_cli(graph):
    assert heavy_imports(graph) == []


@pytest.mark.parametrize("path", ["__init__.py", "callable_module.py"])
def test_the_front_door_imports_no_wearlife_module_at_import(path):
    """Any layer may import the root and callable_module: at import time they load nothing."""
    tree = ast.parse((SRC / path).read_text(encoding="utf-8"))
    top_level = [n for n in tree.body if isinstance(n, ast.Import | ast.ImportFrom)]
    names = [a.name for n in top_level for a in n.names] + [
        n.module or "" for n in top_level if isinstance(n, ast.ImportFrom)
    ]
    assert not [n for n in names if n.startswith(ROOT)]


def _graph_with(graph: list[Import], files: dict[str, str]) -> list[Import]:
    """``graph`` with ``files`` (relative path -> source) added or replaced (only they parsed)."""
    replaced = {_module_name(SRC / rel, SRC) for rel in files}
    edges = [edge for edge in graph if edge.module not in replaced]
    for rel, text in files.items():
        path = SRC / rel
        module = _module_name(path, SRC)
        tree = ast.parse(text, filename=rel)
        for target, line in _imports_of(tree, module, path.name == "__init__.py", SRC):
            edges.append(Import(module, target, line))
    return edges


@pytest.mark.parametrize(
    ("rel", "text", "expected"),
    [
        # a physics module reading a schema, at module level
        (
            "wear/_probe.py",
            "from wearlife.config.record import WearSection\n",
            "wear may not import config",
        ),
        # a physics module drawing a figure, inside a function
        (
            "hydro/_probe.py",
            "def f():\n    from wearlife.plots import motion\n    return motion\n",
            "hydro may not import plots",
        ),
        # relative import of the CLI from the API's level
        ("cases/_probe.py", "from ..cli import app\n", "cases may not import cli"),
        # the orchestration layer reaching into the sweep from a case runner
        ("cases/_probe2.py", "import wearlife.sweep.engine\n", "cases may not import sweep"),
    ],
)
def test_a_contract_breaking_import_fails_the_check(graph, rel, text, expected):
    edges = _graph_with(graph, {rel: text})
    bad = sorted(set(layer_violations(edges)) - set(layer_violations(graph)))
    assert len(bad) == 1
    assert expected in bad[0]
    assert bad[0].startswith(f"wearlife.{rel[:-3].replace('/', '.')}:")


def test_a_cycle_and_a_heavy_import_fail_the_check(graph):
    edges = _graph_with(
        graph,
        {
            # two physics packages importing each other: each import alone is allowed
            "waves/_probe.py": "from wearlife.wear import archard\n",
            "wear/_probe.py": "from wearlife.waves import spectra\nimport pydantic\n",
        },
    )
    assert layer_violations(edges) == layer_violations(graph)  # peers of one layer
    assert package_cycles(graph) == []
    assert any({"waves", "wear"} <= set(c) for c in package_cycles(edges))
    assert heavy_imports(edges) == [
        *heavy_imports(graph),
        "wearlife.wear._probe:2 imports pydantic",
    ]


def test_type_checking_imports_are_annotations_only(graph):
    text = (
        "from typing import TYPE_CHECKING\n"
        "if TYPE_CHECKING:\n"
        "    from wearlife.config.wec_linear import SeaStateSection\n"
        "else:\n"
        "    from wearlife.plots import wec\n"
    )
    edges = _graph_with(graph, {"waves/_probe.py": text})
    bad = sorted(set(layer_violations(edges)) - set(layer_violations(graph)))
    assert bad == ["wearlife.waves._probe:5 imports wearlife.plots (waves may not import plots)"]


@pytest.mark.parametrize(
    "code",
    [
        "import wearlife",
        "import sys; from wearlife.cli import main; sys.argv = ['wearlife', '--version']; main()",
    ],
)
def test_import_and_version_load_no_numba_matplotlib_or_xarray(code):
    probe = (
        f"{code}\nimport sys\n"
        "print('loaded:', *sorted({m.split('.')[0] for m in sys.modules} & "
        "{'numba', 'matplotlib', 'xarray', 'pydantic', 'scipy'}))"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=60, check=True
    )
    assert out.stdout.splitlines()[-1] == "loaded:"
