"""The documentation build's Python dependencies are declared in the ``docs`` extra, and
the site covers what it claims to: every public Python name and every public C++ header."""

import ast
import pathlib
import re
import sys

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    tomllib = None

import pytest

import modalcpp

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONF = ROOT / "docs" / "conf.py"
# import name of a Sphinx extension or theme -> the PyPI distribution that provides it
DISTRIBUTIONS = {
    "sphinx": "sphinx",
    "myst_parser": "myst-parser",
    "numpydoc": "numpydoc",
    "sphinx_gallery": "sphinx-gallery",
    "breathe": "breathe",
    "matplotlib": "matplotlib",
    "pydata_sphinx_theme": "pydata-sphinx-theme",
}


def _conf_value(name: str):
    for node in ast.parse(CONF.read_text()).body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == name for t in node.targets):
            return ast.literal_eval(node.value)
    raise AssertionError(f"docs/conf.py sets no {name}")


def _docs_extra() -> set[str]:
    if tomllib is None:
        pytest.skip("tomllib needs Python 3.11")
    extra = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]["docs"]
    return {re.split(r"[<>=!~\[ ;]", req, maxsplit=1)[0].lower() for req in extra}


def test_every_extension_and_the_theme_are_declared():
    declared = _docs_extra()
    local = {p.stem for p in (ROOT / "docs" / "_ext").glob("*.py")}
    for module in [*_conf_value("extensions"), _conf_value("html_theme")]:
        top = module.split(".")[0]
        if top in local:
            continue
        assert top in DISTRIBUTIONS, f"docs/conf.py uses {module}: add its distribution here and to the docs extra"
        assert DISTRIBUTIONS[top] in declared, f"{module}: {DISTRIBUTIONS[top]} missing from the docs extra"


def test_local_extensions_declare_what_they_import():
    declared = _docs_extra()
    mathjax = (ROOT / "docs" / "_ext" / "offline_mathjax.py").read_text()
    assert "sphinx-mathjax-offline" in mathjax and "sphinx-mathjax-offline" in declared
    assert "matplotlib" in declared  # the gallery and the {plot} directive draw with it


def test_docs_script_installs_doxygen_and_the_extra():
    script = (ROOT / "scripts" / "docs.sh").read_text()
    assert "doxygen" in script and "setup.sh\" docs" in script
    assert "-W --keep-going -n" in script


def _api_page() -> str:
    return (ROOT / "docs" / "api" / "python.rst").read_text()


def test_every_public_python_name_is_in_the_api_reference():
    listed = set(re.findall(r"^   ([\w.]+)$", _api_page(), re.M))
    listed |= set(re.findall(r"^\.\. data:: (\w+)", _api_page(), re.M))
    missing = [n for n in modalcpp.__all__
               if n not in listed and n not in ("__version__", "accuracy", "examples", "acoustics")]
    assert not missing, f"docs/api/python.rst does not list {missing}"
    import modalcpp.accuracy as acc
    public = [n for n, v in vars(acc).items() if not n.startswith("_") and callable(v)
              and getattr(v, "__module__", "") == acc.__name__]
    missing = [n for n in public if f"accuracy.{n}" not in listed]
    assert not missing, f"docs/api/python.rst does not list accuracy.{missing}"
    import modalcpp.acoustics as ac
    missing = [n for n in ac.__all__ if f"acoustics.{n}" not in listed]
    assert not missing, f"docs/api/python.rst does not list acoustics.{missing}"


def test_every_listed_python_name_exists():
    for name in re.findall(r"^   ([\w.]+)$", _api_page(), re.M):
        obj = modalcpp
        for part in name.split("."):
            if not hasattr(obj, part):
                import importlib
                obj = importlib.import_module(f"{obj.__name__}.{part}")
            else:
                obj = getattr(obj, part)


def test_every_public_header_gets_a_cpp_api_page():
    sys.path.insert(0, str(ROOT / "docs" / "_ext"))
    try:
        import cpp_api_pages
    finally:
        sys.path.pop(0)
    include = ROOT / "cpp" / "include" / "modalcpp"
    for folder in sorted(p for p in include.iterdir() if p.is_dir()):
        page = cpp_api_pages.module_page(include, folder.name, {})
        for header in folder.glob("*.hpp"):
            assert f".. doxygenfile:: {header.name}" in page, header
