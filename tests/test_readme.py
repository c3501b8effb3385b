"""The Python examples of the README and docs/ run as written."""

import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def python_blocks():
    return [block for doc in DOCS if doc.exists()
            for block in re.findall(r"```python\n(.*?)```", doc.read_text(), flags=re.S)]


@pytest.mark.parametrize("index", range(len(python_blocks())))
def test_readme_python_block_runs(index):
    exec(compile(python_blocks()[index], f"python block {index} of README.md/docs", "exec"), {})
