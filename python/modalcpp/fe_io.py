"""FE matrices in and out: Matrix Market files (read and written in C++, compatible with
``scipy.io.mmread``/``mmwrite``) and named-DOF maps (JSON ``{"contact": 123, "hub": [..]}``
or CSV ``name,dof``) so that a user can say where the contact and the load act.
"""

from __future__ import annotations

import json
import numbers
import os
import pathlib

import numpy as np

from . import _core
from .sparse_modes import _scipy_sparse, as_csc

DofMap = dict  # name -> list of 0-based DOF indices


def _path(value, name: str = "path") -> str:
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{name}: expected a file path (str or pathlib.Path), got {type(value).__name__}")
    return os.fspath(value)


def read_matrix_market(path):
    """A Matrix Market file (coordinate real/integer/pattern or array; general or
    symmetric, expanded to both triangles; duplicates summed) as a scipy.sparse.csc_matrix.
    ValueError ``"path:LINE: what was wrong"`` for a malformed file."""
    _scipy_sparse()  # the result crosses as a scipy matrix: say clearly if scipy is missing
    return _core.read_matrix_market(_path(path))


def write_matrix_market(path, matrix, symmetric: bool = True) -> None:
    """Writes ``matrix`` (scipy.sparse or 2-D array-like) as "coordinate real" with 17
    significant digits; symmetric storage (lower triangle) when ``symmetric`` and the
    matrix is exactly symmetric, general otherwise."""
    if not isinstance(symmetric, bool):
        raise TypeError(f"symmetric: expected True or False, got {type(symmetric).__name__}")
    _core.write_matrix_market(_path(path), as_csc(matrix, "matrix"), symmetric)


def _check_dof_map(dofs, where: str) -> dict[str, list[int]]:
    if not isinstance(dofs, dict):
        raise TypeError(f"{where}: expected a mapping name -> index or list of indices")
    out: dict[str, list[int]] = {}
    for name, value in dofs.items():
        if not isinstance(name, str) or not name.strip():
            raise ValueError(f"{where}: DOF names must be non-empty strings, got {name!r}")
        values = value if isinstance(value, (list, tuple)) else [value]
        idx = []
        for v in values:
            if isinstance(v, bool) or not isinstance(v, numbers.Integral) or v < 0:
                raise ValueError(f"{where}: '{name}' must map to non-negative integer DOF "
                                 f"indices (0-based), got {v!r}")
            idx.append(int(v))
        if not idx:
            raise ValueError(f"{where}: '{name}' maps to no DOF")
        out[name] = idx
    return out


def read_dof_map(path) -> dict[str, list[int]]:
    """Named DOFs from ``.json`` (``{"contact": 123, "hub": [4, 5]}``) or ``.csv``
    (header ``name,dof``, one row per index; a repeated name is a group)."""
    p = pathlib.Path(_path(path))
    if p.suffix.lower() == ".json":
        try:
            data = json.loads(p.read_text())
        except json.JSONDecodeError as exc:
            raise ValueError(f"{p}:{exc.lineno}: not valid JSON ({exc.msg})") from None
        return _check_dof_map(data, str(p))
    if p.suffix.lower() == ".csv":
        return {k: [int(i) for i in v] for k, v in _core.read_dof_map_csv(str(p)).items()}
    raise ValueError(f"path: '{p}' must end in .json or .csv")


def write_dof_map(path, dofs) -> None:
    """Writes a DOF map as JSON (single indices as numbers) or CSV, by the file's suffix."""
    p = pathlib.Path(_path(path))
    d = _check_dof_map(dofs, "dofs")
    if p.suffix.lower() == ".json":
        p.write_text(json.dumps({k: v[0] if len(v) == 1 else v for k, v in d.items()}, indent=2) + "\n")
    elif p.suffix.lower() == ".csv":
        _core.write_dof_map_csv(str(p), d)
    else:
        raise ValueError(f"path: '{p}' must end in .json or .csv")


def resolve_dofs(spec, dofs: dict | None = None, n: int | None = None,
                 name: str = "dof") -> np.ndarray:
    """DOF indices from a name in ``dofs``, an integer, a string of digits, or a list of
    these; checked against ``n`` DOFs when given. Returns a 1-D int array."""
    items = spec if isinstance(spec, (list, tuple)) else [spec]
    out: list[int] = []
    for item in items:
        if isinstance(item, str):
            if dofs is not None and item in dofs:
                vals = dofs[item]
                out.extend(int(v) for v in (vals if isinstance(vals, (list, tuple)) else [vals]))
            elif item.strip().isdigit():
                out.append(int(item))
            else:
                known = ", ".join(sorted(dofs)) if dofs else "none (no DOF map given)"
                raise ValueError(f"{name}: unknown DOF name {item!r}; known names: {known}")
        elif isinstance(item, numbers.Integral) and not isinstance(item, bool):
            out.append(int(item))
        else:
            raise TypeError(f"{name}: expected a DOF name or index, got {type(item).__name__}")
    if not out:
        raise ValueError(f"{name}: selects no DOF")
    arr = np.asarray(out, dtype=int)
    if n is not None and (arr.min() < 0 or arr.max() >= n):
        bad = arr[(arr < 0) | (arr >= n)][0]
        raise ValueError(f"{name}: DOF index {bad} outside 0..{n - 1}")
    return arr
