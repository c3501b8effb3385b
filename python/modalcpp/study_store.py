"""The resumable store of a study (:func:`modalcpp.sweep`): a directory holding
``manifest.json`` (what the study is: factory, cases, end time, method, options, metrics,
modalcpp version) and ``cases/NNNNNN.json``, one file per finished case, each written
atomically (a temporary name in the same directory, then ``os.replace``), so a process
killed at any moment leaves only whole case files behind."""

from __future__ import annotations

import json
import os
import pathlib
import tempfile

import numpy as np

FORMAT = "modalcpp-study-1"


def jsonable(value, name: str):
    """``value`` as plain JSON types (numpy scalars and arrays converted); TypeError naming
    ``name`` for anything a JSON file cannot hold exactly."""
    if isinstance(value, (np.generic, np.ndarray)):
        value = value.tolist()
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, (list, tuple)):
        return [jsonable(v, name) for v in value]
    if isinstance(value, dict):
        return {str(k): jsonable(v, name) for k, v in value.items()}
    raise TypeError(f"{name}: a {type(value).__name__} cannot be recorded in a study store; use "
                    "numbers, strings, booleans or lists of them (or run without store=)")


def _text(value) -> str:
    # NaN compares unequal to itself: compare the canonical JSON text instead.
    return json.dumps(value, sort_keys=True)


def write_atomic(path: pathlib.Path, text: str) -> None:
    """Write ``text`` to ``path`` so that readers see the old file or the whole new one."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


class StudyStore:
    """A study's directory. Opening one that holds another study (any manifest entry
    differs) raises ValueError naming the entries, so results are never mixed."""

    def __init__(self, directory, manifest: dict) -> None:
        self.path = pathlib.Path(directory)
        self.manifest = {"format": FORMAT, **manifest}
        self.cases_dir = self.path / "cases"
        self.cases_dir.mkdir(parents=True, exist_ok=True)
        mpath = self.path / "manifest.json"
        if mpath.exists():
            try:
                old = json.loads(mpath.read_text())
            except (OSError, ValueError) as e:
                raise ValueError(f"store: {mpath} is not a modalcpp study manifest ({e}); give "
                                 "another directory") from None
            if not isinstance(old, dict):
                raise ValueError(f"store: {mpath} is not a modalcpp study manifest; give "
                                 "another directory")
            differ = [k for k in sorted(set(old) | set(self.manifest))
                      if _text(old.get(k)) != _text(self.manifest.get(k))]
            if differ:
                raise ValueError(
                    f"store: {self.path} holds a different study ({', '.join(differ)} "
                    "differ); give a new directory, or delete this one to start again")
        else:
            write_atomic(mpath, json.dumps(self.manifest, indent=1, sort_keys=True))

    def _case_path(self, index: int) -> pathlib.Path:
        return self.cases_dir / f"{index:06d}.json"

    def load(self) -> dict[int, dict]:
        """The finished cases: index -> record (as written by :meth:`save`)."""
        grid = self.manifest["grid"]
        out = {}
        for p in self.cases_dir.glob("*.json"):
            try:
                index = int(p.stem)
                record = json.loads(p.read_text())
            except (OSError, ValueError):
                continue  # not a case file: computed again
            if not 0 <= index < len(grid) or _text(record.get("params")) != _text(grid[index]):
                raise ValueError(f"store: {p} does not belong to this study's case {index}; "
                                 "the directory was edited: give a new one")
            out[index] = record
        return out

    def save(self, index: int, record: dict) -> None:
        """Write one finished case (atomically)."""
        write_atomic(self._case_path(index),
                     json.dumps({"index": index, "params": self.manifest["grid"][index], **record}))
