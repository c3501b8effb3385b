"""The code blocks of README.md and the documentation site, and the results their comments
state: `tests/test_readme.py` runs them.

A block is a fenced ``python`` (or ``py``) block, a MyST ``{plot}`` block, or the body of
a ``.. plot::`` directive inside an ``{eval-rst}`` block. It runs statement by statement;
a statement whose last line ends in ``# -> VALUE`` is an expression (or ``name =
expression``) whose value must match VALUE:

- a number matches to half a unit of its last written digit (``0.662``: 0.6615 to
  0.6625; ``2.853e5``: 285 250 to 285 350; ``18``: 17.5 to 18.5);
- ``< x`` and ``> x`` are bounds, ``~x`` is within a factor of 3 of x;
- ``[...]`` and ``(...)`` match element by element (lists, tuples, numpy arrays, nested);
- ``True``, ``False``, ``None`` and quoted strings match exactly.

Text after the value is a comment (a unit, a remark).
"""

from __future__ import annotations

import ast
import dataclasses
import io
import math
import pathlib
import re
import tokenize

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
# Generated pages (gallery, API stubs) are not sources.
GENERATED = ("docs/auto_examples", "docs/api/generated", "docs/api/cpp")


def documents() -> list[pathlib.Path]:
    """README.md and every Markdown page of the site."""
    pages = sorted(p for p in (ROOT / "docs").rglob("*.md")
                   if not any(p.relative_to(ROOT).as_posix().startswith(g) for g in GENERATED))
    return [ROOT / "README.md", *pages]


@dataclasses.dataclass(frozen=True)
class Block:
    path: pathlib.Path
    line: int  # 1-based line of the block's first code line in its file
    code: str

    @property
    def name(self) -> str:
        return f"{self.path.relative_to(ROOT).as_posix()}:{self.line}"


_FENCE = re.compile(r"^(?P<indent> *)(?P<fence>`{3,}|~{3,})(?P<info>[^\n`]*)$")


def blocks(path: pathlib.Path) -> list[Block]:
    """The Python blocks of one Markdown file."""
    lines = path.read_text().splitlines()
    found = []
    k = 0
    while k < len(lines):
        m = _FENCE.match(lines[k])
        if not m:
            k += 1
            continue
        fence, info = m["fence"], m["info"].strip()
        end = k + 1
        while end < len(lines) and lines[end].strip() != fence:
            end += 1
        body = lines[k + 1:end]
        language = info.split()[0] if info else ""
        if language in ("python", "py", "{plot}"):
            body, first = _skip_directive_options(body, k + 2)
            found.append(Block(path, first, "\n".join(body) + "\n"))
        elif language == "{eval-rst}":
            found.extend(_rst_plots(path, body, k + 2))
        k = end + 1
    return found


def _skip_directive_options(body: list[str], first: int) -> tuple[list[str], int]:
    """Drop a MyST directive's ``:option:`` lines at the top of its body."""
    skip = 0
    while skip < len(body) and re.match(r"^:\w[\w-]*:", body[skip]):
        skip += 1
    return body[skip:], first + skip


def _rst_plots(path: pathlib.Path, body: list[str], first: int) -> list[Block]:
    out = []
    k = 0
    while k < len(body):
        if body[k].strip().startswith(".. plot::"):
            k += 1
            start = None
            code = []
            while k < len(body) and (not body[k].strip() or body[k].startswith("   ")):
                if body[k].strip().startswith(":") and start is None:
                    k += 1
                    continue
                if body[k].strip() and start is None:
                    start = k
                code.append(body[k][3:])
                k += 1
            if start is not None:
                code = code[next(i for i, c in enumerate(code) if c.strip()):]
                out.append(Block(path, first + start, "\n".join(code) + "\n"))
        else:
            k += 1
    return out


# ------------------------------------------------------------------ expected values
_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


@dataclasses.dataclass(frozen=True)
class Number:
    value: float
    tolerance: float
    text: str


@dataclasses.dataclass(frozen=True)
class Bound:
    op: str  # "<", ">" or "~"
    value: float


def _number(text: str) -> Number:
    m = _NUMBER.fullmatch(text)
    mantissa, exponent = m[1], m[2]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    e = int(exponent[1:]) if exponent else 0
    return Number(float(text), 0.5 * 10.0 ** (e - decimals), text)


class _Parser:
    def __init__(self, text: str) -> None:
        self.text = text
        self.pos = 0

    def _skip(self) -> None:
        while self.pos < len(self.text) and self.text[self.pos] == " ":
            self.pos += 1

    def value(self):
        self._skip()
        ch = self.text[self.pos:self.pos + 1]
        if ch in "[(":
            close = "]" if ch == "[" else ")"
            self.pos += 1
            items = []
            while True:
                self._skip()
                if self.text[self.pos:self.pos + 1] == close:
                    self.pos += 1
                    return items if ch == "[" else tuple(items)
                items.append(self.value())
                self._skip()
                if self.text[self.pos:self.pos + 1] == ",":
                    self.pos += 1
                elif self.text[self.pos:self.pos + 1] != close:
                    raise ValueError(f"expected ',' or {close!r} at {self.text[self.pos:]!r}")
        if ch in "<>~":
            self.pos += 1
            self._skip()
            number = self._token(_NUMBER)
            return Bound(ch, float(number))
        if ch in "'\"":
            end = self.text.index(ch, self.pos + 1)
            literal = self.text[self.pos + 1:end]
            self.pos = end + 1
            return literal
        for word, val in (("True", True), ("False", False), ("None", None)):
            if self.text.startswith(word, self.pos):
                self.pos += len(word)
                return val
        return _number(self._token(_NUMBER))

    def _token(self, pattern: re.Pattern) -> str:
        m = pattern.match(self.text, self.pos)
        if not m:
            raise ValueError(f"no value at {self.text[self.pos:]!r}")
        self.pos = m.end()
        return m[0]


def parse_expected(text: str):
    """The value written after ``# ->`` (the rest of the comment is ignored)."""
    return _Parser(text).value()


def mismatch(actual, expected, where: str = "value") -> str | None:
    """Why ``actual`` does not match ``expected``, or None when it does."""
    if isinstance(expected, (list, tuple)):
        if isinstance(actual, np.ndarray) and actual.ndim == 0:
            return f"{where}: expected a sequence of {len(expected)}, got the scalar {actual!r}"
        try:
            items = list(actual)
        except TypeError:
            return f"{where}: expected a sequence of {len(expected)}, got {actual!r}"
        if len(items) != len(expected):
            return f"{where}: expected {len(expected)} items, got {len(items)}: {actual!r}"
        for k, (a, e) in enumerate(zip(items, expected)):
            why = mismatch(a, e, f"{where}[{k}]")
            if why:
                return why
        return None
    if expected is None or isinstance(expected, bool):
        ok = actual is expected if expected is None else (
            isinstance(actual, (bool, np.bool_)) and bool(actual) == expected)
        return None if ok else f"{where}: expected {expected!r}, got {actual!r}"
    if isinstance(expected, str):
        return None if actual == expected else f"{where}: expected {expected!r}, got {actual!r}"
    try:
        x = float(actual)
    except (TypeError, ValueError):
        return f"{where}: expected a number, got {actual!r}"
    if isinstance(actual, (bool, np.bool_)) or math.isnan(x):
        return f"{where}: expected a number, got {actual!r}"
    if isinstance(expected, Bound):
        ok = {"<": x < expected.value, ">": x > expected.value,
              "~": expected.value / 3 <= x <= expected.value * 3 if expected.value > 0
              else expected.value * 3 <= x <= expected.value / 3}[expected.op]
        return None if ok else f"{where}: expected {expected.op} {expected.value:g}, got {x!r}"
    if abs(x - expected.value) <= expected.tolerance * (1 + 1e-9):
        return None
    return f"{where}: expected {expected.text} (+- {expected.tolerance:g}), got {x!r}"


# ------------------------------------------------------------------ running a block
def _markers(code: str) -> dict[int, str]:
    """Line (1-based) -> the text after ``# ->`` of each comment that states a result."""
    out = {}
    for tok in tokenize.generate_tokens(io.StringIO(code).readline):
        if tok.type == tokenize.COMMENT:
            m = re.match(r"#\s*->\s*(.*)$", tok.string)
            if m:
                out[tok.start[0]] = m[1]
    return out


def run(block: Block, namespace: dict | None = None) -> int:
    """Execute a block; raise AssertionError on the first stated result that does not
    match. Returns the number of results checked."""
    namespace = {} if namespace is None else namespace
    filename = block.name
    tree = ast.parse(block.code, filename)
    markers = _markers(block.code)
    checked = 0
    for stmt in tree.body:
        text = markers.pop(stmt.end_lineno, None)
        inner = [ln for ln in markers if stmt.lineno <= ln < stmt.end_lineno]
        if inner:
            raise AssertionError(f"{block.path.name}:{block.line + inner[0] - 1}: a '# ->' "
                                 "result must be on the last line of its statement")
        if text is None:
            exec(compile(ast.Module([stmt], []), filename, "exec"), namespace)
            continue
        if isinstance(stmt, ast.Expr):
            actual = eval(compile(ast.Expression(stmt.value), filename, "eval"), namespace)
        elif (isinstance(stmt, ast.Assign) and len(stmt.targets) == 1
              and isinstance(stmt.targets[0], ast.Name)):
            exec(compile(ast.Module([stmt], []), filename, "exec"), namespace)
            actual = namespace[stmt.targets[0].id]
        else:
            raise AssertionError(f"{block.path.name}:{block.line + stmt.end_lineno - 1}: a "
                                 "'# ->' result follows an expression or 'name = expression'")
        why = mismatch(actual, parse_expected(text))
        if why:
            line = block.line + stmt.end_lineno - 1
            source = ast.get_source_segment(block.code, stmt)
            raise AssertionError(f"{block.path.relative_to(ROOT)}:{line}: {source}: {why}")
        checked += 1
    return checked
