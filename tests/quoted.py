"""Numbers the README and docs quote, checked against what the code computes: a quoted
number is matched to its own precision (``285.3`` holds a value within 0.05 of it,
``1.1e-4`` one within 0.05e-4), and the quoting sentence must still be in the document,
so that a test fails when either the code or the text changes alone."""

from __future__ import annotations

import pathlib
import re

ROOT = pathlib.Path(__file__).parents[1]

_NUMBER = re.compile(r"^[-+]?(\d+)(?:\.(\d+))?(?:[eE]([-+]?\d+))?$")


def document(name: str) -> str:
    """The text of README.md or docs/<name>, with line breaks folded into spaces."""
    path = ROOT / name if (ROOT / name).exists() else ROOT / "docs" / name
    return " ".join(path.read_text().split())


def quantum(text: str) -> float:
    """The unit of the last digit of a quoted number (``"285.3"`` -> 0.1, ``"1.1e-4"`` ->
    1e-5, ``"289 549.5"`` -> 0.1)."""
    m = _NUMBER.match(text.replace(" ", ""))
    if not m:
        raise ValueError(f"not a number: {text!r}")
    return 10.0 ** (int(m[3] or 0) - len(m[2] or ""))


def rounds_to(value: float, text: str) -> bool:
    """Whether ``value`` rounds to the quoted ``text`` (half a unit of its last digit)."""
    return abs(value - float(text.replace(" ", ""))) <= 0.5 * quantum(text) * (1 + 1e-12)


def at_most(value: float, text: str) -> bool:
    """Whether ``value`` is within a quoted bound ("agree to 3e-8", "within 5.7 x"): at
    most the bound plus half a unit of its last digit."""
    return value <= float(text.replace(" ", "")) + 0.5 * quantum(text) * (1 + 1e-12)


def assert_quoted(value: float, text: str, where: str, sentence: str | None = None) -> None:
    """``value`` rounds to ``text``, and ``where`` (README.md or a docs page) still says
    ``sentence`` (default: ``text`` itself)."""
    doc = document(where)
    sentence = text if sentence is None else sentence
    assert " ".join(sentence.split()) in doc, f"{where} no longer says {sentence!r}"
    assert rounds_to(value, text), f"{where} quotes {text}, the code gives {value!r}"


def table_row(where: str, label: str) -> list[str]:
    """The cells after the first of the Markdown table row starting with ``| label |``."""
    path = ROOT / where if (ROOT / where).exists() else ROOT / "docs" / where
    for line in path.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells and cells[0] == label:
            return cells[1:]
    raise AssertionError(f"{where} has no table row {label!r}")
