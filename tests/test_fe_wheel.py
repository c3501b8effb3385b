"""The FE wheel: the shipped disc-wheel MODEL, its band of modes against scipy, the static
deformation under the hub load, and the quiet start by transform (issue 5)."""

import filecmp
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import scipy
import scipy.sparse as sp  # noqa: E402
import scipy.sparse.linalg as sla  # noqa: E402

import modalcpp as mc  # noqa: E402
from modalcpp.fe_wheel import METHODS, FeWheel, load_fe_model  # noqa: E402
from quoted import assert_quoted, at_most, document, rounds_to, table_row  # noqa: E402
from modalcpp.quiet_start import (  # noqa: E402
    comparison_table,
    quiet_start_comparison,
    quiet_start_figure,
)

ROOT = pathlib.Path(__file__).parents[1]
MODEL = ROOT / "examples" / "models" / "disc_wheel"
W = 1e5


@pytest.fixture(scope="module")
def model():
    return load_fe_model(MODEL)


@pytest.fixture(scope="module")
def wheel(model):
    M, K, dofs = model
    return FeWheel(M, K, dofs["contact"][0], dofs["hub"], max_frequency_hz=5000.0, damping=1e-3)


@pytest.fixture(scope="module")
def reference(model):
    """scipy's shift-invert Lanczos (ARPACK) on the same matrices: the lowest 24 modes."""
    M, K, _ = model
    w2, P = sla.eigsh(K, k=24, M=M, sigma=-1e4, which="LM")
    order = np.argsort(w2)
    return w2[order], P[:, order]


def test_shipped_model_is_as_documented_and_regenerates_identically(model, tmp_path):
    M, K, dofs = model
    assert M.shape == K.shape == (4096, 4096)
    assert abs(M - M.T).max() == 0.0 and abs(K - K.T).max() == 0.0
    assert set(dofs) == {"contact", "hub"}
    assert len(dofs["contact"]) == 1 and len(dofs["hub"]) == 128
    # total mass (both directions carry it) of the 128-sided polygonal web (25 mm) and
    # rim (130 mm): about 92 kg + 165 kg
    polygon = 64 * np.sin(2 * np.pi / 128)  # area of the 128-gon / r^2
    assert M.sum() / 2 == pytest.approx(7850 * polygon * ((0.4**2 - 0.1**2) * 0.025
                                                         + (0.46**2 - 0.4**2) * 0.13), rel=1e-12)
    subprocess.run([sys.executable, str(MODEL.parent / "make_disc_wheel.py"), str(tmp_path)],
                   check=True, capture_output=True)
    for f in ("mass.mtx", "stiffness.mtx", "dofs.json", "dofs.csv"):
        assert filecmp.cmp(tmp_path / f, MODEL / f, shallow=False), f


def test_band_matches_scipy_eigsh(wheel, reference):
    w2, _ = reference
    f_ref = np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi)
    assert wheel.mode_count == np.sum(f_ref <= 5000.0) == 18
    assert wheel.sturm_count == 18
    assert int(wheel.is_rigid.sum()) == 3
    flexible = ~wheel.is_rigid
    # ARPACK converges the Ritz values to ~1e-12 relative here; 1e-9 leaves margin.
    np.testing.assert_allclose(wheel.frequency_hz[flexible], f_ref[3:18], rtol=1e-9)
    # In-plane radial modes of the MODEL lie within 1-5 kHz; n-diameter pairs degenerate.
    assert 1000 < wheel.frequency_hz[3] < wheel.frequency_hz[-1] < 5000
    np.testing.assert_allclose(wheel.frequency_hz[3], wheel.frequency_hz[4], rtol=1e-9)
    P = wheel.shapes
    M = load_fe_model(MODEL)[0]
    np.testing.assert_allclose(P.T @ (M @ P), np.eye(18), atol=1e-9)


def test_static_deformation_solves_k_x_f_relative_to_the_rigid_motion(model, wheel, reference):
    M, K, dofs = model
    sol = wheel.solve_static(W)
    x = np.array(sol.displacement)
    F = wheel.load_vector(W)
    assert F.sum() == pytest.approx(0.0, abs=1e-9 * W)
    assert np.linalg.norm(K @ x - F) <= 1e-10 * np.linalg.norm(F)
    assert sol.residual <= 1e-10
    # Independent: the saddle-point system [[K, M R], [R^T M, 0]] with scipy's rigid modes.
    R = reference[1][:, :3]
    MR = sp.csc_matrix(M @ R)
    A = sp.bmat([[K, MR], [MR.T, None]], format="csc")
    z = sla.spsolve(A, np.concatenate([F, np.zeros(3)]))
    np.testing.assert_allclose(x, z[:-3], rtol=0, atol=1e-8 * np.abs(z[:-3]).max())
    assert np.abs(R.T @ (M @ x)).max() <= 1e-10 * np.sqrt(M.sum() / 2) * np.abs(x).max()
    # The contact point moves up relative to the hub (the wheel is squeezed).
    assert x[dofs["contact"][0]] < np.mean(x[dofs["hub"]])


def test_ptm_of_the_static_deformation_is_the_modal_static_deformation(model, wheel):
    M, _, dofs = model
    x = wheel.static_deformation(W)
    y = wheel.shapes.T @ (M @ x)
    expected = wheel.modal_wheel().static_deformation_modal(W)
    np.testing.assert_allclose(y, expected, rtol=0, atol=1e-8 * np.abs(expected).max())
    X0 = wheel.static_state(1e-3, W)
    assert X0[dofs["contact"][0]] == pytest.approx(1e-3, abs=1e-15)
    np.testing.assert_allclose(wheel.initial_modal("mass", 1e-3, W), wheel.shapes.T @ (M @ X0),
                               rtol=1e-12, atol=1e-18)
    ls = np.linalg.lstsq(wheel.shapes, X0, rcond=None)[0]
    np.testing.assert_allclose(wheel.initial_modal("least_squares", 1e-3, W), ls,
                               rtol=1e-8, atol=1e-12 * np.abs(ls).max())


def test_quiet_start_comparison_on_the_shipped_model(model):
    # Without the residual flexibility (the band's modes only): what P^T M misses.
    M, K, dofs = model
    wheel = FeWheel(M, K, dofs["contact"][0], dofs["hub"], max_frequency_hz=5000.0,
                    damping=1e-3, include_residual=False)
    rows = {r.method: r for r in quiet_start_comparison(wheel, load=W, t_end=0.03)}
    assert list(rows) == list(METHODS)
    assert rows["modal_equilibrium"].max_force_error < 1e-6 * W
    assert abs(rows["rigid_only"].initial_compression_error) < 1e-15
    # The paper's P^T M beats the rigid-only simplification and the unweighted fit...
    assert rows["mass"].max_force_error < rows["least_squares"].max_force_error
    assert rows["mass"].max_force_error < rows["rigid_only"].max_force_error
    # ...and what is left is the static deformation the 5 kHz band cannot represent at the
    # contact point: delta(0) - delta0 = X_el(c) - (P P^T M X_el)(c).
    x = wheel.static_deformation(W)
    c = dofs["contact"][0]
    missing = (wheel.shapes @ (wheel.shapes.T @ (M @ x)))[c] - x[c]
    assert rows["mass"].initial_compression_error == pytest.approx(missing, rel=1e-8)
    assert missing > 1e-6
    table = comparison_table(list(rows.values()))
    assert table.count("\n") == 5 and "rigid_only" in table
    # docs/fe_wheel.md's table (RK4, dt = 2 us, 30 ms), every cell to its quoted digits;
    # the exact start's cells are round-off, quoted as an order of magnitude.
    assert "RK4, dt = 2 us, 30 ms" in document("fe_wheel.md")
    for method, label in (("mass", "mass (P^T M)"), ("least_squares", "least_squares"),
                          ("rigid_only", "rigid_only"), ("modal_equilibrium", "modal_equilibrium")):
        r = rows[method]
        got = (r.initial_compression_error * 1e6, r.max_force_error / 1e3, r.rms_force_error / 1e3)
        for value, text in zip(got, table_row("fe_wheel.md", label)):
            if method == "modal_equilibrium":
                assert abs(value) < 10 * abs(float(text)) + 1e-300, (method, value, text)
            else:
                assert rounds_to(value, text), (method, value, text)
    # ...and the README's sentence on the same three starts.
    assert_quoted(rows["mass"].max_force_error / 1e3, "14.6", "README.md",
                  "gives 14.6 kN of force disturbance on a level rail with the band's modes "
                  "alone, against 17.8 kN for the unweighted least-squares fit and 22.5 kN")
    assert rounds_to(rows["least_squares"].max_force_error / 1e3, "17.8")
    assert rounds_to(rows["rigid_only"].max_force_error / 1e3, "22.5")


def test_from_fe_runs_in_the_impact_model_with_rk4_and_cvode(model):
    M, K, dofs = model
    wheel = mc.ModalWheel.from_fe(M, K, dofs["contact"][0], load_dofs=dofs["hub"])
    assert wheel.mode_count == 18 and not wheel.load_at_contact
    im = mc.ImpactModel(wheel, excitation=mc.DippedJoint(0.02, 0.5, 0.6), speed=120 / 3.6)
    rk4 = im.simulate(0.03, "rk4", dt=1e-6, output_dt=1e-6)
    cv = im.simulate(0.03, "cvode", rtol=1e-9, output_dt=1e-6)
    # docs/large_models.md: the FE wheel over the default dipped joint on the two-layer
    # track, RK4 peak 238.15 kN with the residual flexibility, 242.34 kN without; RK4 (1 us)
    # and CVODE (rtol 1e-9) agree to 3e-8 on these peaks (2.8e-8 here, on the 1 us grid).
    row = table_row("large_models.md", "FE wheel, default dipped joint (20 mrad, 120 km/h), "
                                       "two-layer track, RK4 peak")
    assert rounds_to(rk4.peak_force / 1e3, row[1].removesuffix(" kN")), (rk4.peak_force, row)
    assert "agree to 3e-8 on these peaks with the residual on" in document("large_models.md")
    assert at_most(abs(cv.peak_force / rk4.peak_force - 1), "3e-8")
    band_only = mc.ImpactModel(mc.ModalWheel.from_fe(M, K, dofs["contact"][0],
                                                     load_dofs=dofs["hub"], include_residual=False),
                               excitation=mc.DippedJoint(0.02, 0.5, 0.6), speed=120 / 3.6)
    assert rounds_to(band_only.simulate(0.03, "rk4", dt=1e-6).peak_force / 1e3,
                     row[0].removesuffix(" kN"))
    # Level-rail quiet start (the default paper_transform): the force stays at W.
    quiet = mc.ImpactModel(wheel).simulate(0.005, "rk4", dt=2e-6)
    assert np.abs(quiet.contact_force - W).max() < 1e-6 * W


def test_from_fe_takes_dof_names_and_equals_the_fe_wheels_modal_wheel(model, wheel):
    M, K, dofs = model
    named = mc.ModalWheel.from_fe(M, K, "contact", load_dofs="hub", dofs=dofs)
    np.testing.assert_array_equal(named.omega, wheel.modal_wheel().omega)
    np.testing.assert_array_equal(named.load_shapes, wheel.modal_wheel().load_shapes)
    with pytest.raises(ValueError, match="^contact_dof"):
        mc.ModalWheel.from_fe(M, K, "no such dof", dofs=dofs)


def test_from_fe_with_dense_arrays_matches_from_modes():
    # A free-free chain (kg, N/m), contact at the last mass and the load at the first.
    m = np.array([150.0, 100, 100, 100, 150])
    k = np.array([2e9, 1.5e9, 1.5e9, 2e9])
    K = np.zeros((5, 5))
    for i, ki in enumerate(k):
        K[i:i + 2, i:i + 2] += ki * np.array([[1, -1], [-1, 1]])
    M = np.diag(m)
    full = mc.solve_modes(M, K)
    f_max = float(full.omega[3] + full.omega[4]) / (4 * np.pi)  # between modes 4 and 5
    got = mc.ModalWheel.from_fe(M, K, 4, load_dofs=0, max_frequency_hz=f_max, damping=2e-3)
    modes = mc.solve_modes(M, K, count=4)
    np.testing.assert_allclose(got.omega, modes.omega, rtol=1e-9, atol=1e-9)
    # shapes up to sign: compare |phi| and the sign-free product phi psi
    np.testing.assert_allclose(np.abs(got.contact_shapes), np.abs(modes.shapes[4]), rtol=1e-8)
    np.testing.assert_allclose(got.contact_shapes * got.load_shapes,
                               modes.shapes[4] * modes.shapes[0], rtol=1e-8)
    np.testing.assert_allclose(got.damping, 2e-3)


def test_figure(wheel, tmp_path):
    rows = quiet_start_comparison(wheel, t_end=0.002)
    path = quiet_start_figure(rows, tmp_path / "q.png", title="test")
    assert path.stat().st_size > 1000


def test_bad_input(model, wheel):
    M, K, dofs = model
    c = dofs["contact"][0]
    with pytest.raises(ValueError, match="^contact_dof:"):
        FeWheel(M, K, 10**6, dofs["hub"])
    with pytest.raises(ValueError, match="^load_dofs:"):
        FeWheel(M, K, c, dofs["hub"][:5])  # off-centre: does not balance on the rotation
    with pytest.raises(ValueError, match="^load_dofs:"):
        FeWheel(M, K, c, [1, 1])
    with pytest.raises(ValueError, match="^load_weights:"):
        FeWheel(M, K, c, dofs["hub"][:2], load_weights=[0.5, 0.6])
    with pytest.raises(ValueError, match="^max_frequency_hz:"):
        FeWheel(M, K, c, dofs["hub"], max_frequency_hz=-1.0)
    with pytest.raises(ValueError, match="^damping:"):
        FeWheel(M, K, c, dofs["hub"], damping=[1e-3, 1e-3])
    with pytest.raises(ValueError, match="^M:"):
        FeWheel(np.ones((3, 4)), K, c)
    with pytest.raises(ValueError, match="^K:"):
        FeWheel(M, np.eye(3), c)
    with pytest.raises(ValueError, match="^load_dofs: unknown DOF name 'hub'"):
        FeWheel(M, K, c, "hub")  # a name needs a DOF map (dofs=...)
    with pytest.raises(ValueError, match="^contact_dof: unknown DOF name 'rim'"):
        FeWheel(M, K, "rim", dofs={"hub": [0]})
    with pytest.raises(TypeError, match="^load_dofs:"):
        FeWheel(M, K, c, object())
    with pytest.raises(TypeError, match="^load_dof: renamed to load_dofs"):
        FeWheel(M, K, c, load_dof=dofs["hub"])
    with pytest.raises(TypeError, match="^residual_flexibility: renamed to include_residual"):
        FeWheel(M, K, c, dofs["hub"], residual_flexibility=False)
    with pytest.raises(TypeError, match="^max_omega: give either max_omega or max_frequency_hz"):
        FeWheel(M, K, c, dofs["hub"], max_frequency_hz=5000.0, max_omega=3e4)
    with pytest.raises(TypeError, match="^contact_dof:"):
        FeWheel(M, K, 1.5)
    with pytest.raises(ValueError, match="^method:"):
        wheel.initial_modal("nope", 1e-3, W)
    with pytest.raises(ValueError, match="^folder:"):
        load_fe_model(MODEL / "missing")


def test_named_dofs_select_the_same_wheel(model, wheel):
    M, K, dofs = model
    named = FeWheel(M, K, "contact", "hub", dofs=dofs)
    assert named.contact_dof == wheel.contact_dof
    assert named.load_dofs == wheel.load_dofs
    np.testing.assert_array_equal(named.frequency_hz, wheel.frequency_hz)
    # the CSV map beside the JSON one names the same DOFs
    from modalcpp.fe_io import read_dof_map
    assert read_dof_map(MODEL / "dofs.csv") == dofs
