"""The layout rules of the tree (docs/STYLE.md section 1, issue 13):

* the Python package has no import cycle: its import graph, read from the sources with
  ``ast``, is acyclic, and every module imports on its own in a fresh interpreter;
* one grep of a query's name finds every layer: its header, source, binding, Python
  module, test and benchmark. The queries are the C++ headers that declare a function
  of their own name; the few public functions that are not (a second function of a
  query's header, a Python-only function) are listed below with their reason.
"""

from __future__ import annotations

import ast
import inspect
import re
import subprocess
import sys
from pathlib import Path

import pytest
import shapequery as sq

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "python" / "shapequery"
HEADERS = ROOT / "cpp" / "include" / "shapequery"

# Public functions that are not a query of their own header, and where their layers are.
# A companion is declared in another query's header and bound, tested and benchmarked
# beside it; a Python-only function has no C++ layer and names its test file.
COMPANIONS = {
    "face_areas": "face_normals",  # face_normals.hpp: both come from one pass's cross products
    "vertex_areas": "gaussian_curvature",  # gaussian_curvature.hpp: its denominator
    "union_boundary_distance": "union_distance",  # union_distance.hpp: the same ball tree
}
PYTHON_ONLY = {
    # the power crust's labelling alone: _core.power_crust without building the crust
    "label_poles": "power_crust",
    # compositions of poles, the labelling and contains / voronoi, in Python
    "polar_balls": "polar_balls",
    "inner_balls": "polar_balls",
    "voronoi_balls": "polar_balls",
    # the whole pipeline: poles -> power crust -> inner balls -> dual shape
    "medial_axis": "medial_axis",
    # file formats, read and written in Python (io/)
    "load": "load",
    "save": "save",
    "save_balls": "save",
    "save_complex": "save",
    # the conversion every query starts with
    "as_mesh": "mesh",
    # many files through dask.distributed, each file through the queries above
    "batch": "batch",
}


def queries() -> list[str]:
    """The C++ headers that declare a function of their own name."""
    found = []
    for header in sorted(HEADERS.glob("*.hpp")):
        name = header.stem
        if re.search(rf"^SHAPEQUERY_EXPORT\s[^;(]*\b{name}\(", header.read_text(), re.M):
            found.append(name)
    return found


QUERIES = queries()


def grep(name: str) -> set[str]:
    """Files under cpp/, python/, tests/python and benchmarks/ that hold ``name`` as a word
    (``grep -rlw name``), relative to the root."""
    word = re.compile(rf"\b{re.escape(name)}\b")
    hits = set()
    for folder in ("cpp", "python", "tests/python", "benchmarks"):
        for path in (ROOT / folder).rglob("*"):
            if path.suffix in (".hpp", ".cpp", ".py") and word.search(path.read_text()):
                hits.add(path.relative_to(ROOT).as_posix())
    return hits


def defining_module(name: str) -> str:
    """The package file that defines ``def name`` at module level (exactly one)."""
    homes = [
        path.relative_to(ROOT).as_posix()
        for path in sorted(PACKAGE.rglob("*.py"))
        if any(isinstance(node, ast.FunctionDef) and node.name == name
               for node in ast.parse(path.read_text()).body)
    ]
    assert len(homes) == 1, f"def {name} in {homes or 'no module'}"
    return homes[0]


def calls(path: str, name: str, prefix: str = "") -> bool:
    return re.search(rf"{re.escape(prefix)}\b{name}\(", (ROOT / path).read_text()) is not None


def benchmarks_calling(name: str) -> list[str]:
    return [path.relative_to(ROOT).as_posix() for path in sorted((ROOT / "benchmarks").glob("*.py"))
            if re.search(rf"\bsq\.{name}\s*[(,]", path.read_text())]


def test_the_queries_are_found() -> None:
    assert len(QUERIES) >= 27  # 27 query headers when this test was written
    assert {"vertex_normals", "poles", "power_crust", "aabb"} <= set(QUERIES)
    assert not {"types", "error", "mesh", "shapequery"} & set(QUERIES)


@pytest.mark.parametrize("name", QUERIES)
def test_one_grep_finds_every_layer_of_a_query(name: str) -> None:
    hits = grep(name)
    module = defining_module(name)
    layers = {
        "header": f"cpp/include/shapequery/{name}.hpp",
        "source": f"cpp/src/{name}.cpp",
        "binding": f"cpp/bindings/bind_{name}.cpp",
        "python module": module,
        "test": f"tests/python/test_{name}.py",
    }
    missing = {layer: path for layer, path in layers.items() if path not in hits}
    assert not missing, f"grep -rlw {name} misses {missing}"
    assert f'"{name}"' in (ROOT / layers["binding"]).read_text(), "bound under its own name"
    assert calls(layers["test"], name), f"{layers['test']} never calls {name}"
    assert benchmarks_calling(name), f"no benchmark in benchmarks/ calls sq.{name}"
    assert getattr(sq, name).__module__ == module[len("python/"):-len(".py")].replace("/", ".")
    assert name in sq.__all__


@pytest.mark.parametrize("name", sorted(COMPANIONS))
def test_one_grep_finds_every_layer_of_a_companion(name: str) -> None:
    home = COMPANIONS[name]
    hits = grep(name)
    expected = [f"cpp/include/shapequery/{home}.hpp", f"cpp/src/{home}.cpp",
                f"cpp/bindings/bind_{home}.cpp", defining_module(home),
                f"tests/python/test_{home}.py"]
    assert defining_module(name) == defining_module(home)
    assert not [p for p in expected if p not in hits], f"grep -rlw {name}: {sorted(hits)}"
    assert calls(f"tests/python/test_{home}.py", name)
    assert benchmarks_calling(name), f"no benchmark in benchmarks/ calls sq.{name}"


@pytest.mark.parametrize("name", sorted(PYTHON_ONLY))
def test_python_only_functions_have_a_module_and_a_test(name: str) -> None:
    test = f"tests/python/test_{PYTHON_ONLY[name]}.py"
    assert test in grep(name) and calls(test, name), f"{test} never calls {name}"
    assert f"{name}.hpp" not in {p.name for p in HEADERS.glob("*.hpp")}, "not Python-only"
    defining_module(name)


def test_every_public_function_is_a_query_or_listed() -> None:
    functions = {n for n in sq.__all__ if inspect.isfunction(getattr(sq, n))}
    unlisted = functions - set(QUERIES) - set(COMPANIONS) - set(PYTHON_ONLY)
    assert not unlisted, f"public functions with no layer rule: {sorted(unlisted)}"
    stale = (set(COMPANIONS) | set(PYTHON_ONLY)) - functions
    assert not stale, f"listed but not public: {sorted(stale)}"


# --------------------------------------------------------------------------- imports


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def is_submodule(package: str, name: str) -> bool:
    """Whether ``from package import name`` imports a module (a .py file, a subpackage or
    the compiled ``_core``), which needs only ``package``'s parents, not its namespace."""
    folder = PACKAGE.parent.joinpath(*package.split("."))
    return (folder / f"{name}.py").is_file() or (folder / name).is_dir() or any(
        folder.glob(f"{name}.*.so")) or (folder / f"{name}.pyi").is_file()


def imported_modules(name: str) -> set[str]:
    """The package modules ``name`` imports, at any depth of its code (a function-level
    import is a dependency too), except under ``if TYPE_CHECKING:``."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    tree = ast.parse(path.read_text())
    skipped = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skipped |= {id(n) for stmt in node.body for n in ast.walk(stmt)}
    found = set()
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "shapequery"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                target = f"{base}.{node.module}" if node.module else base
            else:
                target = node.module or ""
            if target.split(".")[0] != "shapequery":
                continue
            submodules = {a.name for a in node.names if is_submodule(target, a.name)}
            found |= {f"{target}.{s}" for s in submodules}
            if len(submodules) < len(node.names):  # a name defined by the module itself
                found.add(target)
    return {m for m in found if m in MODULES and m != name}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """A cycle of ``graph`` as the path round it, or None (depth-first search: a cycle is
    an edge back to a node still on the path)."""
    state: dict[str, int] = {}  # 1 on the path, 2 done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for child in sorted(graph[node]):
            if state.get(child) == 1:
                return path[path.index(child):] + [child]
            if child not in state and (cycle := visit(child)):
                return cycle
        path.pop()
        state[node] = 2
        return None

    for name in sorted(graph):
        if name not in state and (cycle := visit(name)):
            return cycle
    return None


def test_the_import_graph_is_acyclic() -> None:
    graph = {name: imported_modules(name) for name in MODULES}
    assert "shapequery.poles" in graph["shapequery.crust"]  # the graph sees real imports
    assert "shapequery.medial_axis" in graph["shapequery"]
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle or [])


def test_the_graph_finds_a_cycle_when_there_is_one(tmp_path: Path) -> None:
    # the oracle of the test above: two modules that import each other, one of them
    # inside a function (as crust.py and medial.py did), read the same way
    (tmp_path / "a.py").write_text("from .b import f\n")
    (tmp_path / "b.py").write_text("def f():\n    from .a import g\n")
    (tmp_path / "c.py").write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
                                   "    from .a import g\n")
    saved = dict(MODULES)
    try:
        for stem in "abc":
            MODULES[f"shapequery.{stem}"] = tmp_path / f"{stem}.py"
        graph = {f"shapequery.{stem}": imported_modules(f"shapequery.{stem}") for stem in "abc"}
    finally:
        MODULES.clear()
        MODULES.update(saved)
    assert graph == {"shapequery.a": {"shapequery.b"}, "shapequery.b": {"shapequery.a"},
                     "shapequery.c": set()}
    assert find_cycle(graph) == ["shapequery.a", "shapequery.b", "shapequery.a"]
    assert find_cycle({"x": {"y"}, "y": set()}) is None


def test_every_module_imports_first_in_a_fresh_interpreter() -> None:
    # each module alone, in its own interpreter, so that no other import order hides a
    # module that only works once something else has been imported
    names = sorted(MODULES)
    script = "import importlib, sys; importlib.import_module(sys.argv[1])"
    failed = {}
    for start in range(0, len(names), 4):  # four interpreters at a time
        runs = {name: subprocess.Popen([sys.executable, "-c", script, name], cwd=ROOT,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                       text=True) for name in names[start:start + 4]}
        for name, run in runs.items():
            _, err = run.communicate()
            if run.returncode:
                failed[name] = err.strip().splitlines()[-1]
    assert not failed, failed
