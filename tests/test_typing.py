"""Type information ships with the package: py.typed and a stub of every compiled name."""

import ast
import pathlib

import modalcpp
from modalcpp import _core

PKG = pathlib.Path(modalcpp.__file__).parent


def test_py_typed_and_stub_are_installed():
    assert (PKG / "py.typed").exists()
    assert (PKG / "_core.pyi").exists()


def test_stub_names_every_public_compiled_object():
    tree = ast.parse((PKG / "_core.pyi").read_text())
    names = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(_core) if not n.startswith("_")}
    missing = public - names
    assert not missing, f"regenerate the stub (scripts/make_stubs.py): {sorted(missing)}"


def test_version_is_the_compiled_one():
    assert modalcpp.__version__ == _core.__version__
