"""The architecture rules of docs/architecture.md that a test can hold: one-way imports in
the Python package, and a C++ tree whose module headers cover their folders."""

import ast
import pathlib
import re

import modalcpp

ROOT = pathlib.Path(__file__).parents[1]
PACKAGE = pathlib.Path(modalcpp.__file__).parent
INCLUDE = ROOT / "cpp" / "include" / "modalcpp"
MODULES = ["core", "modal", "contact", "wheel", "track", "excitation", "integrate", "impact",
           "vehicle", "accuracy", "acoustics", "io"]


def _package_imports() -> dict[str, set[str]]:
    """module -> the package modules it imports anywhere (top level or inside functions)."""
    graph = {}
    for path in PACKAGE.glob("*.py"):
        name = path.stem
        deps = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                if node.module:
                    deps.add(node.module.split(".")[0])
                else:
                    deps.update(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("modalcpp."):
                deps.add(node.module.split(".")[1])
        graph[name] = {d for d in deps if d != "_core" and (PACKAGE / f"{d}.py").exists()}
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state = {}

    def visit(node, stack):
        state[node] = "open"
        for dep in sorted(graph.get(node, ())):
            if state.get(dep) == "open":
                return stack[stack.index(dep):] + [dep] if dep in stack else [node, dep]
            if dep not in state:
                found = visit(dep, stack + [dep])
                if found:
                    return found
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node, [node])
            if found:
                return found
    return None


def test_python_imports_run_one_way():
    graph = _package_imports()
    assert "wheel" in graph and "fe_wheel" in graph["quiet_start"]
    cycle = _cycle({k: v for k, v in graph.items() if k not in ("__init__", "__main__")})
    assert cycle is None, f"import cycle: {' -> '.join(cycle)}"


def test_the_cycle_finder_finds_a_cycle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


def test_every_module_header_covers_its_folder_and_the_umbrella_covers_every_module():
    umbrella = (INCLUDE / "modalcpp.hpp").read_text()
    folders = sorted(p.name for p in INCLUDE.iterdir() if p.is_dir())
    assert folders == sorted(MODULES)
    for module in MODULES:
        assert f'#include "modalcpp/{module}.hpp"' in umbrella, module
        text = (INCLUDE / f"{module}.hpp").read_text()
        for header in (INCLUDE / module).glob("*.hpp"):
            assert f'#include "modalcpp/{module}/{header.name}"' in text, (module, header.name)


def test_public_headers_include_only_public_headers():
    for header in INCLUDE.rglob("*.hpp"):
        for inc in re.findall(r'#include "([^"]+)"', header.read_text()):
            assert inc.startswith("modalcpp/") and (INCLUDE.parent / inc).is_file(), (header, inc)


def test_bindings_mirror_the_modules():
    names = sorted(p.stem.removeprefix("register_") for p in (ROOT / "bindings").glob("register_*.cpp"))
    assert names == sorted(MODULES)


def test_cpp_modules_depend_only_on_modules_above_them():
    """The order of docs/architecture.md's table: a module includes only earlier ones."""
    order = ["core", "modal", "io", "contact", "wheel", "track", "excitation", "integrate",
             "impact", "vehicle", "accuracy", "acoustics"]
    assert sorted(order) == sorted(MODULES)
    files = list(INCLUDE.glob("*/*.hpp")) + list((ROOT / "cpp" / "src").glob("*/*.[ch]pp"))
    assert files
    for path in files:
        module = path.parent.name
        for inc in re.findall(r'#include "([^"]+)"', path.read_text()):
            m = re.match(r"(?:modalcpp/)?(\w+)[/.]", inc)
            other = m.group(1) if m else None
            if other in order and other != module:
                assert order.index(other) < order.index(module), (path, inc)


def _legend_calls_without_loc(source: str) -> list[int]:
    """Line numbers of ``.legend(...)`` calls that give no ``loc``."""
    return [node.lineno for node in ast.walk(ast.parse(source))
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
            and node.func.attr == "legend" and not any(k.arg == "loc" for k in node.keywords)]


def test_every_figure_legend_gives_its_location():
    """matplotlib's default ``loc="best"`` searches for a place and warns when that takes
    over a second, which depends on the machine's load: under pytest's warnings-as-errors
    that made figure tests fail at random. Every legend names its location."""
    files = sorted((ROOT / "python" / "modalcpp").rglob("*.py")) + sorted((ROOT / "examples").rglob("*.py"))
    missing = {str(f.relative_to(ROOT)): lines for f in files
               if (lines := _legend_calls_without_loc(f.read_text()))}
    assert not missing, f"legend() without loc=: {missing}"
    assert _legend_calls_without_loc("ax.legend(fontsize=8)\nax.legend(loc='upper left')") == [1]
