"""Regenerate python/modalcpp/_core.pyi from the built extension (developer tool).

    pip install pybind11-stubgen && python scripts/make_stubs.py

pybind11-stubgen writes a package (``_core/__init__.pyi`` + ``examples.pyi``); a folder
named ``_core`` beside the extension would confuse imports, so the submodule is folded
into one ``_core.pyi`` as a namespace class of static functions.
"""

import pathlib
import re
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parents[1]
def fold(name: str, text: str) -> str:
    """A submodule's stub as a namespace class: top-level functions become static methods."""
    lines = [ln for ln in text.splitlines()
             if not ln.startswith(("from __future__", "import ", "from ", "__all__"))]
    out = [f"class {name}:"]
    doc = ""
    if lines and lines[0].startswith('"""'):
        end = next(i for i, ln in enumerate(lines) if i > 0 and ln.endswith('"""')) if not (
            lines[0].count('"""') == 2) else 0
        doc = "\n".join(lines[: end + 1])
        lines = lines[end + 1:]
    if doc:
        out += ["    " + ln for ln in doc.splitlines()]
    for ln in lines:
        if ln.startswith("def "):
            out.append("    @staticmethod")
        out.append(("    " + ln) if ln.strip() else ln)
    return "\n".join(out) + "\n"


def generate() -> str:
    """The stub text of the importable ``modalcpp._core`` (docstrings kept), generated in a
    temporary directory; ``tests/test_docstrings.py`` compares it with the committed one."""
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", "modalcpp._core", "-o", tmp],
                       check=True, stdout=subprocess.DEVNULL)
        pkg = pathlib.Path(tmp) / "modalcpp" / "_core"
        main = (pkg / "__init__.pyi").read_text()
        subs = {p.stem: p.read_text() for p in sorted(pkg.glob("*.pyi")) if p.stem != "__init__"}
    for name, text in subs.items():
        main = main.replace(f"from . import {name}\n", "")
        main += "\n" + fold(name, text)
    return re.sub(r"\n{3,}", "\n\n", main)


if __name__ == "__main__":
    (root / "python" / "modalcpp" / "_core.pyi").write_text(generate())
    print("wrote python/modalcpp/_core.pyi")
