"""python -m modalcpp modes: band of modes of Matrix Market files, NPZ and receptance."""

import subprocess
import sys

import numpy as np
import pytest

import scipy.linalg as sla
import scipy.sparse as sp

from modalcpp.__main__ import main  # noqa: E402
from modalcpp.fe_io import write_dof_map, write_matrix_market  # noqa: E402


@pytest.fixture
def model(tmp_path):
    """A fixed-free consistent-mass bar of 120 elements (k = 1e6 N/m, 0.1 kg each)."""
    n = 120
    k, m = 1e6, 0.1
    K = sp.diags([np.full(n - 1, -k), np.full(n, 2 * k), np.full(n - 1, -k)], [-1, 0, 1]).tolil()
    M = sp.diags([np.full(n - 1, m / 6), np.full(n, 2 * m / 3), np.full(n - 1, m / 6)], [-1, 0, 1]).tolil()
    K[n - 1, n - 1] = k
    M[n - 1, n - 1] = m / 3
    write_matrix_market(tmp_path / "M.mtx", M.tocsc())
    write_matrix_market(tmp_path / "K.mtx", K.tocsc())
    write_dof_map(tmp_path / "dofs.json", {"tip": n - 1, "middle": n // 2})
    lam = sla.eigh(K.toarray(), M.toarray(), eigvals_only=True)
    return tmp_path, np.sqrt(lam) / (2 * np.pi)


def test_modes_command_prints_band_and_writes_npz_and_receptance(model, capsys):
    d, f_ref = model
    f_max = 0.5 * (f_ref[7] + f_ref[8])
    out = d / "out"
    assert main(["modes", str(d / "M.mtx"), str(d / "K.mtx"), "--max-frequency-hz", str(f_max),
                 "--dofs", str(d / "dofs.json"), "--dof", "tip", "--damping", "0.01",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "Sturm count 8" in text and "solver log:" in text and "attempt 1" in text
    with np.load(out / "modes.npz") as npz:
        data = dict(npz)
    assert set(data) == {"omega", "frequency_hz", "shapes", "is_rigid", "residuals"}
    np.testing.assert_allclose(data["frequency_hz"], f_ref[:8], rtol=1e-9)
    assert data["shapes"].shape == (120, 8) and data["residuals"].max() < 1e-9
    rec = np.loadtxt(out / "receptance.csv", delimiter=",", skiprows=1)
    f, mag = rec[:, 0], rec[:, 1]
    # Resonance peaks of the tip receptance at the natural frequencies.
    peak = f[np.argmax(mag)]
    assert np.min(np.abs(peak - f_ref[:8]) / f_ref[:8]) < 0.02
    # matplotlib is a test dependency: the figure must be there
    assert (out / "receptance.png").stat().st_size > 1000


def test_modes_command_count_and_index_dof(model, capsys):
    d, f_ref = model
    assert main(["modes", str(d / "M.mtx"), str(d / "K.mtx"), "--count", "5", "--dof", "3",
                 "--out", str(d / "o2")]) == 0
    with np.load(d / "o2" / "modes.npz") as npz:
        np.testing.assert_allclose(npz["frequency_hz"], f_ref[:5], rtol=1e-9)


def test_modes_command_errors_are_one_line(model):
    d, _ = model
    proc = subprocess.run([sys.executable, "-m", "modalcpp", "modes", str(d / "M.mtx"),
                           str(d / "K.mtx"), "--count", "3", "--dofs", str(d / "dofs.json"),
                           "--dof", "hub", "--out", str(d / "o3")], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "--dof: unknown DOF name 'hub'" in proc.stderr and "Traceback" not in proc.stderr
    (d / "bad.mtx").write_text("%%MatrixMarket matrix coordinate real general\n2 2 1\n5 1 1\n")
    proc = subprocess.run([sys.executable, "-m", "modalcpp", "modes", str(d / "bad.mtx"),
                           str(d / "K.mtx"), "--count", "3"], capture_output=True, text=True)
    assert proc.returncode == 2 and "bad.mtx:3:" in proc.stderr
