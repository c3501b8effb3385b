"""The gallery's scripts (examples/python/plot_*.py) run and each draws a figure; the
documentation build runs them too (sphinx-gallery), this catches a break in pytest."""

import pathlib
import runpy

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples" / "python").glob("plot_*.py"))


def test_there_are_examples():
    assert len(EXAMPLES) >= 3


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs_and_draws(script, monkeypatch, capsys):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.close("all")
    monkeypatch.chdir(ROOT)
    try:
        runpy.run_path(str(script), run_name="__main__")
        assert plt.get_fignums(), f"{script.name} draws no figure"
    finally:
        plt.close("all")
    # sphinx-gallery shows the docstring as the example's text: it must have a title line
    text = script.read_text()
    assert text.startswith('"""\n') and "\n====" in text.split('"""')[1]
