"""The package's shape: light import, no import cycles, short functions, consistent exports."""

from __future__ import annotations

import ast
import functools
import importlib
import importlib.metadata
import pathlib
import subprocess
import sys

import networkx as nx

import wedgejax

PACKAGE = pathlib.Path(wedgejax.__file__).resolve().parent
MAX_FUNCTION_LINES = 60


@functools.cache
def _modules() -> dict[str, ast.Module]:
    """Every module of the package by dotted name, parsed (once: the tests only read it)."""
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = ast.parse(path.read_text(), filename=str(path))
    return out


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imports(name: str, tree: ast.Module, modules: set[str]) -> set[str]:
    """The package modules that ``name`` imports anywhere (functions too), typing-only aside."""
    package = name if name in modules and _is_package(name) else name.rpartition(".")[0]
    found: set[str] = set()

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            for alias in node.names:
                full = f"{base}.{alias.name}"
                found.add(full if full in modules else base)
        elif isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", "") == "import_module":
            if node.args and isinstance(node.args[0], ast.Constant):
                found.add(str(node.args[0].value))
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return {m for m in found if m in modules and m != name}


def _is_package(name: str) -> bool:
    return (PACKAGE.parent / pathlib.Path(*name.split(".")) / "__init__.py").exists()


def test_import_loads_neither_matplotlib_nor_the_figures():
    """``import wedgejax`` loads no rendering; ``wedgejax.render`` and its names load no
    matplotlib and not the analyzer's maps."""
    code = ("import sys, wedgejax; print('jax' in sys.modules, 'matplotlib' in sys.modules, "
            "any(m.startswith('wedgejax.render') for m in sys.modules)); "
            "import wedgejax.krobots, wedgejax.render; "
            "from wedgejax.render import EXTRA_FIGURES, animate_plan, animate_plan_k; "
            "print('matplotlib' in sys.modules, 'wedgejax.render.maps' in sys.modules)")
    assert _printed(code) == ["False", "False", "False", "False", "False"]


def _printed(code: str) -> list[str]:
    """The words a fresh Python process prints running ``code`` from the repository root."""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=PACKAGE.parent)
    return out.stdout.split()


def test_rendering_names_load_on_first_use():
    assert callable(wedgejax.render_figures)
    assert len(wedgejax.FIGURES) == 41


def test_no_import_cycle_among_the_package_modules():
    modules = _modules()
    graph = nx.DiGraph()
    for name, tree in modules.items():
        graph.add_node(name)
        for target in _imports(name, tree, set(modules)):
            # A package importing its own submodules (re-exports) is not a cycle of jobs.
            if not target.startswith(name + "."):
                graph.add_edge(name, target)
    cycles = [c for c in nx.simple_cycles(graph) if not all(_is_package(m) for m in c)]
    cycles = [c for c in cycles if not any(
        _is_package(a) and b.startswith(a + ".") for a, b in zip(c, c[1:] + c[:1], strict=True))]
    assert cycles == []


def test_core_never_imports_rendering():
    modules = _modules()
    core = [m for m in modules if not m.startswith("wedgejax.render") and m != "wedgejax"
            and not m.endswith("_cli") and not m.endswith("_command")]
    offenders = {m: sorted(t for t in _imports(m, modules[m], set(modules))
                           if t.startswith("wedgejax.render")) for m in core}
    assert {m: t for m, t in offenders.items() if t} == {}


def test_the_cycle_check_sees_lazy_imports():
    code = "def f():\n    import importlib\n    importlib.import_module('wedgejax._space')\n"
    tree = ast.parse(code)
    assert _imports("wedgejax.planners._api", tree, set(_modules())) == {"wedgejax._space"}


def test_library_functions_are_short():
    too_long = []
    for name, tree in _modules().items():
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                lines = node.end_lineno - node.lineno + 1
                if lines >= MAX_FUNCTION_LINES:
                    too_long.append(f"{name}.{node.name}: {lines} lines")
    assert too_long == []


def test_exports_agree_with_the_modules():
    assert len(wedgejax.__all__) == len(set(wedgejax.__all__))
    for name in wedgejax.__all__:
        assert getattr(wedgejax, name) is not None, name
    for package in (wedgejax, wedgejax.analysis):
        tree = _modules()[package.__name__]
        (checked,) = [n for n in tree.body if isinstance(n, ast.If)
                      and ast.unparse(n.test) == "TYPE_CHECKING"]
        seen = set()
        for node in ast.walk(checked):
            if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module:
                where = f"{package.__name__}.{node.module}"
                exported = set(getattr(importlib.import_module(where), "__all__", ()))
                for alias in node.names:
                    assert alias.name in exported, f"{alias.name} not in {where}.__all__"
                    assert alias.name in package.__all__, f"{alias.name} not in __all__"
                    assert package._LAZY[alias.name] == where, alias.name
                    seen.add(alias.name)
        assert set(package._LAZY) <= seen | {"krobots", "planners", "tracks"}, \
            set(package._LAZY) - seen


def test_version_and_help_load_no_jax():
    code = ("import sys, contextlib, io\n"
            "import wedgejax._cli as cli\n"
            "for argv in (['--version'], ['--help'], ['analyze', '--help']):\n"
            "    with contextlib.suppress(SystemExit), contextlib.redirect_stdout(io.StringIO()):\n"
            "        cli.main(argv)\n"
            "print('jax' in sys.modules, 'matplotlib' in sys.modules, 'numpy' in sys.modules)\n")
    assert _printed(code) == ["False", "False", "True"]


def test_version_comes_from_the_package_metadata():
    assert wedgejax.__version__ == importlib.metadata.version("wedgejax")


def test_typed_marker_ships_with_the_package():
    assert (PACKAGE / "py.typed").exists()


# -- the layers ----------------------------------------------------------------------------------

LAYERS = (
    ("wedgejax.tracks", "wedgejax._jit"),
    ("wedgejax._types", "wedgejax._status", "wedgejax._space",
     "wedgejax._steps", "wedgejax._lazy", "wedgejax._allocator"),
    ("wedgejax._retract", "wedgejax._network", "wedgejax._routes", "wedgejax._homology",
     "wedgejax._plan", "wedgejax.krobots._config", "wedgejax.krobots._graph",
     "wedgejax.krobots._retract", "wedgejax.krobots._routes", "wedgejax.krobots._circle",
     "wedgejax.krobots._planner", "wedgejax.krobots._explain", "wedgejax._explain"),
    ("wedgejax.planners",),
)
"""Lower layers first: a module imports only its own layer and the layers below (the core up to
the planners; the analyzer, the drawing and the command line sit above and are checked apart)."""


def _layer(name: str) -> int | None:
    for i, layer in enumerate(LAYERS):
        if any(name == m or name.startswith(m + ".") for m in layer):
            return i
    return None


def test_dependencies_point_down_the_layers():
    modules = _modules()
    upward = []
    for name, tree in modules.items():
        here = _layer(name)
        if here is None:
            continue
        for target in _imports(name, tree, set(modules)):
            there = _layer(target)
            if there is None or there > here:
                if not (target.startswith(name + ".")):          # a package's own modules
                    upward.append(f"{name} -> {target}")
    assert upward == []


def test_planners_never_import_the_analyzer_the_drawing_or_the_cli():
    modules = _modules()
    above = ("wedgejax.analysis", "wedgejax.render", "wedgejax._cli")
    offenders = {m: sorted(t for t in _imports(m, tree, set(modules)) if t.startswith(above))
                 for m, tree in modules.items() if _layer(m) is not None}
    assert {m: t for m, t in offenders.items() if t} == {}


_ROBOT_COUNTS = {"k", "robots", "n_robots", "num_robots"}


def _mentions_robot_count(node: ast.AST) -> bool:
    for n in ast.walk(node):
        if isinstance(n, ast.Name) and n.id in _ROBOT_COUNTS:
            return True
        if isinstance(n, ast.Attribute) and n.attr in _ROBOT_COUNTS:
            return True
        if isinstance(n, ast.Call) and getattr(n.func, "id", getattr(n.func, "attr", "")) in (
                "count_robots", "robots_of"):
            return True
    return False


def _asks_for_two_robots(test: ast.AST) -> bool:
    """Whether ``test`` compares a number of robots with 2 (``k == 2``, ``robots != 2`` …)."""
    for n in ast.walk(test):
        if isinstance(n, ast.Compare) and any(isinstance(op, ast.Eq | ast.NotEq)
                                              for op in n.ops):
            two = any(isinstance(c, ast.Constant) and c.value == 2 and type(c.value) is int
                      for c in [n.left, *n.comparators])
            if two and _mentions_robot_count(n):
                return True
    return False


def _robot_branches() -> dict[str, list[str]]:
    """Per module, the branches on "two robots?" that choose code (a branch whose body only
    raises refuses an input instead, and is listed apart)."""
    found: dict[str, list[str]] = {}
    for name, tree in _modules().items():
        for node in ast.walk(tree):
            if isinstance(node, ast.If | ast.IfExp) and _asks_for_two_robots(node.test):
                refuses = isinstance(node, ast.If) and all(isinstance(s, ast.Raise)
                                                           for s in node.body)
                found.setdefault(name, []).append(("refuses " if refuses else "") +
                                                  ast.unparse(node.test))
    return found


def test_one_function_chooses_the_code_by_the_number_of_robots():
    """``default_planner`` is the one place where the number of robots picks a planner; the
    grid optimum, a two-robot tool, refuses other numbers."""
    branches = _robot_branches()
    choosing = {m: b for m, b in branches.items() if any(not x.startswith("refuses ")
                                                          for x in b)}
    assert set(choosing) == {"wedgejax.planners._default"}, choosing
    refusing = {m for m, b in branches.items() if m not in choosing}
    assert refusing <= {"wedgejax._optimal"}, refusing


def test_the_robot_branch_check_sees_branches():
    code = "def f(cfg):\n    k = cfg.angle.shape[-1]\n    return a() if k == 2 else b()\n"
    tree = ast.parse(code)
    node = next(n for n in ast.walk(tree) if isinstance(n, ast.IfExp))
    assert _asks_for_two_robots(node.test)
    assert not _asks_for_two_robots(ast.parse("k == 3").body[0].value)
