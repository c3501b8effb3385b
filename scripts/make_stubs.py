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
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "modalcpp._core", "-o", tmp],
                   check=True)
    pkg = pathlib.Path(tmp) / "modalcpp" / "_core"
    main = (pkg / "__init__.pyi").read_text()
    ex = (pkg / "examples.pyi").read_text()

funcs = ex[ex.index("def "):] if "def " in ex else ""
body = "\n".join(("    @staticmethod\n    " + line) if line.startswith("def ") else
                 ("    " + line if line.strip() else line) for line in funcs.splitlines())
main = main.replace("from . import examples\n", "")
main += "\nclass examples:\n    \"\"\"Small systems from the paper and for tests.\"\"\"\n" + body + "\n"
main = re.sub(r"\n{3,}", "\n\n", main)
(root / "python" / "modalcpp" / "_core.pyi").write_text(main)
print("wrote python/modalcpp/_core.pyi")
