"""The Python blocks of README.md and of the documentation site run as written, and the
results their comments state after ``# ->`` are what they compute (tests/doc_blocks.py)."""

import pathlib
import re

import pytest

import doc_blocks

BLOCKS = [b for path in doc_blocks.documents() for b in doc_blocks.blocks(path)]


@pytest.fixture
def agg(monkeypatch):
    """Blocks run from the repository root (they read examples/models/...), with figures
    drawn off screen and closed afterwards."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    monkeypatch.chdir(doc_blocks.ROOT)
    yield
    plt.close("all")


@pytest.mark.parametrize("block", BLOCKS, ids=[b.name for b in BLOCKS])
def test_block_runs_and_states_true_results(block, agg):
    doc_blocks.run(block)


def test_blocks_are_found():
    names = {b.path.name for b in BLOCKS}
    assert {"README.md", "modes.md", "getting_started.md", "fe_wheel.md"} <= names
    plots = [b for b in BLOCKS if b.path.name == "getting_started.md" and "plt." in b.code]
    assert plots, "the {plot} block of getting_started.md is not extracted"
    checked = sum(len(doc_blocks._markers(b.code)) for b in BLOCKS)
    assert checked >= 15, f"only {checked} stated results in the blocks"


def test_site_has_no_inline_cpp():
    """C++ on the site's pages is included from examples/cpp/ (built and run by
    scripts/test.sh), never typed into a page where nothing compiles it."""
    for page in doc_blocks.documents()[1:]:
        fences = re.findall(r"^ *```+ *(cpp|c\+\+|\{code-block\} cpp)\s*$", page.read_text(), re.M)
        assert not fences, f"{page.relative_to(doc_blocks.ROOT)}: inline C++ block; use " \
                           "{literalinclude} of a file in examples/cpp/"
        for target in re.findall(r"^```\{literalinclude\} (\S+)", page.read_text(), re.M):
            assert (page.parent / target).resolve().is_file(), f"{page.name}: {target}"


# ------------------------------------------------ the checker itself can fail
def _block(code: str) -> doc_blocks.Block:
    return doc_blocks.Block(doc_blocks.ROOT / "README.md", 1, code)


@pytest.mark.parametrize("code", [
    "0.6622  # -> 0.662",
    "285290.08  # -> 2.853e5 N",
    "[0.21685, 0.04489]  # -> [0.217, 0.045]",
    "(3, 2001)  # -> (3, 2001)",
    "7.1e-13  # -> ~7e-13",
    "1e-16  # -> < 1e-14",
    "import numpy as np\nnp.array([[1.0]])  # -> [[1.0]]",
    "'lapack'  # -> 'lapack'",
    "True  # -> True",
    "x = 2\nx * 3  # -> 6",
    "y = 2 * 3  # -> 6",
])
def test_checker_accepts(code):
    assert doc_blocks.run(_block(code + "\n")) == 1


@pytest.mark.parametrize("code, words", [
    ("0.6628  # -> 0.662", "expected 0.662"),
    ("285360.0  # -> 2.853e5", "expected 2.853e5"),
    ("[0.217, 0.046]  # -> [0.217, 0.045]", "value[1]"),
    ("[1, 2, 3]  # -> [1, 2]", "expected 2 items"),
    ("3e-12  # -> ~7e-13", "expected ~"),
    ("2e-14  # -> < 1e-14", "expected <"),
    ("1  # -> True", "expected True"),
    ("float('nan')  # -> 1.0", "expected a number"),
    ("'eigen'  # -> 'lapack'", "expected 'lapack'"),
])
def test_checker_refuses(code, words):
    with pytest.raises(AssertionError, match=re.escape(words)):
        doc_blocks.run(_block(code + "\n"))


def test_checker_refuses_a_result_on_a_statement():
    with pytest.raises(AssertionError, match="follows an expression"):
        doc_blocks.run(_block("import math  # -> 1\n"))
    with pytest.raises(AssertionError, match="last line of its statement"):
        doc_blocks.run(_block("f = max(1,  # -> 1\n        2)\n"))


def test_plot_blocks_are_extracted(tmp_path):
    page = tmp_path / "p.md"
    page.write_text("```{eval-rst}\n.. plot::\n   :include-source: true\n\n   a = 1\n   a + 1  # -> 2\n```\n"
                    "```{plot}\n:width: 50%\nb = 3\n```\n```py\nc = 4\n```\n```bash\nexit 1\n```\n")
    found = doc_blocks.blocks(page)
    assert [b.code for b in found] == ["a = 1\na + 1  # -> 2\n", "b = 3\n", "c = 4\n"]
    assert [b.line for b in found] == [5, 10, 13]
