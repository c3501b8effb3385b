"""Matrix Market files through the C++ reader/writer, checked against scipy.io, and
named-DOF maps (JSON and CSV)."""

import json

import numpy as np
import pytest

import scipy.io as sio
import scipy.sparse as sp

from modalcpp.fe_io import (  # noqa: E402
    read_dof_map,
    read_matrix_market,
    resolve_dofs,
    write_dof_map,
    write_matrix_market,
)


def fe_pair(n=60, seed=3):
    """A consistent-mass bar with a few random (symmetric) couplings and awkward values."""
    rng = np.random.default_rng(seed)
    K = sp.diags([np.full(n - 1, -1e4 / 3), np.full(n, 2e4 / 3), np.full(n - 1, -1e4 / 3)],
                 [-1, 0, 1]).tolil()
    for i, j in rng.integers(0, n, size=(10, 2)):
        if i != j:
            v = rng.standard_normal() * np.pi
            K[i, j] += v
            K[j, i] += v
    M = sp.diags([np.full(n - 1, 1 / 6), np.full(n, 2 / 3 + 1e-17), np.full(n - 1, 1 / 6)], [-1, 0, 1])
    return M.tocsc(), K.tocsc()


def test_round_trip_is_exact_and_symmetric_storage_is_used(tmp_path):
    M, K = fe_pair()
    for name, A in (("M.mtx", M), ("K.mtx", K)):
        path = tmp_path / name
        write_matrix_market(path, A)
        text = path.read_text()
        assert text.startswith("%%MatrixMarket matrix coordinate real symmetric\n")
        stored = int(text.splitlines()[2].split()[2])
        assert stored == (sp.tril(A).nnz)  # lower triangle only
        B = read_matrix_market(path)
        assert isinstance(B, sp.csc_matrix)
        assert abs(B - A).max() == 0.0
        C = sio.mmread(path)  # scipy reads our file identically
        assert abs(sp.csc_matrix(C) - A).max() == 0.0


def test_unsymmetric_matrix_is_written_general(tmp_path):
    A = sp.random(20, 15, density=0.2, random_state=1, format="csc")
    write_matrix_market(tmp_path / "a.mtx", A)
    assert "general" in (tmp_path / "a.mtx").read_text().splitlines()[0]
    assert abs(read_matrix_market(tmp_path / "a.mtx") - A).max() == 0.0
    write_matrix_market(tmp_path / "d.mtx", np.eye(3), symmetric=False)
    assert "general" in (tmp_path / "d.mtx").read_text().splitlines()[0]


@pytest.mark.parametrize("symmetry", ["general", "symmetric"])
def test_scipy_written_files_are_read(tmp_path, symmetry):
    M, K = fe_pair(40)
    path = tmp_path / "k.mtx"
    sio.mmwrite(str(path), K, symmetry=symmetry, precision=17)
    assert symmetry in path.read_text().splitlines()[0]
    np.testing.assert_allclose(read_matrix_market(path).toarray(), K.toarray(), rtol=1e-15, atol=0)
    dense = tmp_path / "dense.mtx"
    sio.mmwrite(str(dense), M.toarray(), symmetry=symmetry)  # the "array" format
    assert "array" in dense.read_text().splitlines()[0]
    np.testing.assert_allclose(read_matrix_market(dense).toarray(), M.toarray(), rtol=1e-15)


@pytest.mark.parametrize("text, line, words", [
    ("%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1.0\n3 1 2.0\n", 4, "outside"),
    ("%%MatrixMarket matrix coordinate real general\n% c\n\n2 2 x\n", 4, "size line"),
    ("%%MatrixMarket matrix coordinate real general\n2 2 3\n1 1 1\n2 2 1\n", 4, "ends after 2 of the 3"),
    ("%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 one\n", 3, "ROW COLUMN VALUE"),
    ("%%MatrixMarket matrix coordinate complex general\n1 1 1\n1 1 1 0\n", 1, "complex"),
    ("matrix 2 2\n", 1, "header"),
])
def test_malformed_file_names_the_line(tmp_path, text, line, words):
    path = tmp_path / "bad.mtx"
    path.write_text(text)
    with pytest.raises(ValueError, match=f"^{path}:{line}: .*{words}"):
        read_matrix_market(path)


def test_missing_file_and_bad_arguments(tmp_path):
    with pytest.raises(ValueError, match="^path: cannot open"):
        read_matrix_market(tmp_path / "nope.mtx")
    with pytest.raises(TypeError, match="^path:"):
        read_matrix_market(3)
    with pytest.raises(TypeError, match="^matrix:"):
        write_matrix_market(tmp_path / "x.mtx", "abc")


def test_dof_maps_json_and_csv(tmp_path):
    dofs = {"contact": [123], "hub": [4, 5, 6]}
    for suffix in (".json", ".csv"):
        path = tmp_path / f"dofs{suffix}"
        write_dof_map(path, dofs)
        assert read_dof_map(path) == dofs
    assert json.loads((tmp_path / "dofs.json").read_text())["contact"] == 123
    (tmp_path / "u.json").write_text('{"contact": 7, "hub": [1, 2]}')
    m = read_dof_map(tmp_path / "u.json")
    assert m == {"contact": [7], "hub": [1, 2]}
    np.testing.assert_array_equal(resolve_dofs("hub", m, n=10), [1, 2])
    np.testing.assert_array_equal(resolve_dofs(["contact", 3, "4"], m, n=10), [7, 3, 4])
    with pytest.raises(ValueError, match="^dof: unknown DOF name 'rim'; known names: contact, hub"):
        resolve_dofs("rim", m)
    with pytest.raises(ValueError, match="^dof: DOF index 12 outside 0..9"):
        resolve_dofs(12, m, n=10)
    (tmp_path / "bad.json").write_text('{"contact": -1}')
    with pytest.raises(ValueError, match="non-negative integer"):
        read_dof_map(tmp_path / "bad.json")
    (tmp_path / "bad.csv").write_text("name,dof\nhub,x\n")
    with pytest.raises(ValueError, match=r"bad\.csv:2: "):
        read_dof_map(tmp_path / "bad.csv")
    with pytest.raises(ValueError, match="must end in .json or .csv"):
        read_dof_map(tmp_path / "dofs.txt")
