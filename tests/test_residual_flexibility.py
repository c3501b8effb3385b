"""Residual flexibility (issue 14): the static flexibility of the modes above the band at
the contact point, in series with the Hertz spring. Checked against scipy written
differently: brentq for the series equation, a saddle-point sparse solve for the FE
wheel's inertia-relief flexibility, spsolve for the track's static flexibility."""

import pathlib

import numpy as np
import pytest
import scipy.optimize as so
import scipy.sparse as sp
import scipy.sparse.linalg as sla

import modalcpp as mc
from modalcpp.fe_wheel import FeWheel, load_fe_model
from modalcpp.quiet_start import quiet_start_comparison
from quoted import rounds_to, table_row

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
def track():
    return mc.DiscreteSupportTrack(bays=20, elements_per_bay=12)


@pytest.mark.parametrize("c", [1e-12, 1e-10, 3e-10, 1e-8])
@pytest.mark.parametrize("u", [1e-8, 5e-5, 1.3e-4, 6e-4])
def test_series_force_matches_brentq(c, u):
    h = mc.HertzContact()
    f, delta = h.series_force(u, c)

    def g(x):
        d = u - c * x
        return x - h.c_h * max(d, 0.0) ** 1.5

    ref = so.brentq(g, 0.0, u / c, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
    assert f == pytest.approx(ref, rel=1e-13)
    assert delta == pytest.approx(u - c * f, rel=1e-13)
    k = h.series_stiffness(delta, c)
    kh = h.stiffness(delta)
    assert k == pytest.approx(kh / (1 + kh * c), rel=1e-14)
    assert h.series_force(-1e-5, c) == (0.0, -1e-5)
    assert h.series_force(u, 0.0) == (h.force(u), u)
    with pytest.raises(ValueError, match="^c"):
        h.series_force(u, -1.0)


def test_fe_wheel_residual_against_a_saddle_point_solve(model, wheel):
    M, K, dofs = model
    c, hub = dofs["contact"][0], dofs["hub"]
    n = M.shape[0]
    P = wheel.shapes
    R = P[:, wheel.is_rigid]
    # Inertia-relief flexibility: [[K, M R], [R^T M, 0]] [x; a] = [e_c - M R R^T e_c; 0].
    MR = M @ R
    A = sp.bmat([[K, sp.csc_matrix(MR)], [sp.csc_matrix(MR.T), None]], format="csc")
    e = np.zeros(n)
    e[c] = 1.0
    rhs = np.r_[e - MR @ R[c], np.zeros(R.shape[1])]
    x = sla.spsolve(A, rhs)[:n]
    phi = P[c]
    psi = P[hub].mean(axis=0)
    flex = ~wheel.is_rigid
    w2 = wheel.omega[flex] ** 2
    r_cc, r_cl = wheel.residual_flexibility, wheel.load_residual_flexibility
    assert wheel.static_flexibility == pytest.approx(x[c], rel=1e-8)
    assert r_cc == pytest.approx(x[c] - np.sum(phi[flex] ** 2 / w2), rel=1e-7)
    assert r_cl == pytest.approx(x[hub].mean() - np.sum(phi[flex] * psi[flex] / w2),
                                 rel=1e-6, abs=1e-9 * x[c])
    # The 9.9 um of the 26.4 um contact deflection that the 5 kHz band misses.
    assert W * (r_cc - r_cl) == pytest.approx(9.89e-6, rel=0.01)
    mw = wheel.modal_wheel()
    assert wheel.include_residual is True
    assert mw.residual_flexibility == r_cc and mw.load_residual_flexibility == r_cl
    # The receptance includes r_cc (a real constant on the modal sum).
    off = mc.ModalWheel.from_fe(M, K, c, load_dofs=hub, include_residual=False)
    assert not off.has_residual_flexibility
    f = np.array([50.0, 800.0, 3000.0])
    np.testing.assert_allclose(mw.receptance(f) - off.receptance(f), r_cc, rtol=1e-9)
    on = mc.ModalWheel.from_fe(M, K, c, load_dofs=hub)
    assert on.residual_flexibility == r_cc
    with pytest.raises(TypeError, match="^include_residual"):
        FeWheel(M, K, c, hub, include_residual=1)
    # The FE model's values do not depend on the switch.
    band_only = FeWheel(M, K, c, hub, include_residual=False)
    assert band_only.include_residual is False
    assert (band_only.residual_flexibility, band_only.load_residual_flexibility) == (r_cc, r_cl)
    assert not band_only.modal_wheel().has_residual_flexibility


def test_fe_wheel_mass_quiet_start_goal(wheel):
    """The issue's goal: the paper's P^T M transform of the FE wheel's static state (hub
    load) disturbs the level-rail force by < 0.5 kN (14.6 kN without the residual)."""
    rows = {r.method: r for r in quiet_start_comparison(wheel, load=W, t_end=0.02)}
    assert rows["mass"].max_force_error < 500.0
    assert abs(rows["mass"].initial_compression_error) < 1e-12
    assert rows["modal_equilibrium"].max_force_error < 1e-6 * W


def test_fe_wheel_in_the_impact_model_rk4_and_cvode(wheel):
    mw = wheel.modal_wheel()
    im = mc.ImpactModel(mw, excitation=mc.DippedJoint(0.02, 0.5, 0.6), speed=120 / 3.6)
    assert im.has_residual_flexibility
    assert im.series_flexibility() == mw.residual_flexibility
    rk4 = im.simulate(0.03, "rk4", dt=1e-6)
    cv = im.simulate(0.03, "cvode", rtol=1e-9)
    assert cv.peak_force == pytest.approx(rk4.peak_force, rel=1e-5)
    quiet = mc.ImpactModel(mw).simulate(0.005, "rk4", dt=2e-6)
    assert np.abs(quiet.contact_force - W).max() < 1e-9 * W


def test_modal_track_static_receptance_goal(track):
    """The issue's goal: the modal track's static receptance within 0.05 % of the FE
    model's anywhere along a bay (0.8 % short without the residual)."""
    on = track.modal_track(5000.0)
    off = track.modal_track(5000.0, include_residual=False)
    # The FE model's flexibility: the same modes and residual band without the rail, whose
    # element-interior correction makes the contact see the continuous beam instead
    # (tests/test_mesh_free_contact.py checks that one against the beam).
    fe_only = mc.ModalTrack(on.omega, on.damping, on.rail_shapes, on.element_length,
                            on.shear_parameter, on.excitation_origin, on.end_margin,
                            on.residual_band)
    K = track.stiffness.tocsc()
    x0 = 5 * track.spacing
    xs = x0 + track.spacing * np.linspace(0.0, 1.0, 25)
    err_on, err_off = [], []
    for x in xs:
        n = track.load_vector(x)
        fe = n @ sla.spsolve(K, n)
        assert track.static_flexibility(x) == pytest.approx(fe, rel=1e-10)
        err_on.append(abs(fe_only.receptance(0.0, x=x)[0].real / fe - 1))
        err_off.append(abs(off.receptance(0.0, x=x)[0].real / fe - 1))
        assert fe_only.residual_at(x) == pytest.approx(fe - off.receptance(0.0, x=x)[0].real,
                                                       rel=1e-9)
    assert max(err_on) < 5e-4
    assert min(err_off) > 3e-3
    assert off.residual_at(x0) == 0.0


def test_modal_track_level_rail_quiet_start_with_residual(track):
    mt = track.modal_track(3000.0)
    im = mc.ImpactModel(mc.ModalWheel.representative(), mt, load=W, speed=30.0)
    assert im.has_residual_flexibility
    s0 = im.initial_state()
    assert im.compression(0.0, s0) == pytest.approx(im.static_compression, rel=1e-12)
    res = im.simulate(0.002, "rk4", dt=2e-6)
    # The rail starts at its FE static deflection (residual included).
    assert res.rail_displacement[0] == pytest.approx(track.static_flexibility(
        mt.excitation_origin) * W, rel=1e-9)


def test_residual_off_is_the_band_only_track(track):
    a = track.modal_track(3000.0, include_residual=False)
    b = mc.ModalTrack(a.omega, a.damping, a.rail_shapes, a.element_length, a.shear_parameter,
                      a.excitation_origin, a.end_margin)
    e = mc.DippedJoint(0.02, 0.5, 0.6)
    ra = mc.ImpactModel(track=a, excitation=e).simulate(0.004, "rk4", dt=2e-6)
    rb = mc.ImpactModel(track=b, excitation=e).simulate(0.004, "rk4", dt=2e-6)
    np.testing.assert_array_equal(ra.contact_force, rb.contact_force)
    assert not mc.ImpactModel(track=a).has_residual_flexibility
    with pytest.raises(ValueError, match="^residual_band"):
        mc.ModalTrack(a.omega, a.damping, a.rail_shapes, a.element_length, a.shear_parameter,
                      a.excitation_origin, a.end_margin, np.zeros((4, 4)))
    with pytest.raises(TypeError, match="^include_residual"):
        track.modal_track(3000.0, include_residual="yes")


def test_modal_wheel_from_modes_with_residual():
    rep = mc.ModalWheel.representative()
    assert not rep.has_residual_flexibility
    w = mc.ModalWheel.from_modes(rep.omega, rep.contact_shapes, rep.damping,
                                 residual_flexibility=1e-10)
    assert w.residual_flexibility == 1e-10 and w.load_residual_flexibility == 1e-10
    assert w.residual_displacement(W, 2 * W) == pytest.approx(-1e-10 * W)
    w2 = rep.with_residual_flexibility(2e-10, 0.5e-10)
    assert (w2.residual_flexibility, w2.load_residual_flexibility) == (2e-10, 0.5e-10)
    with pytest.raises(ValueError, match="^contact"):
        rep.with_residual_flexibility(-1e-10)


def test_fe_wheel_pickles_with_its_option(model):
    import pickle

    M, K, dofs = model
    for flag in (True, False):
        w = FeWheel(M, K, "contact", "hub", dofs=dofs, include_residual=flag)
        w2 = pickle.loads(pickle.dumps(w))
        assert w2.include_residual == flag
        assert w2.residual_flexibility == w.residual_flexibility
        a, b = w.modal_wheel(), w2.modal_wheel()
        np.testing.assert_array_equal(a.omega, b.omega)
        assert a.residual_flexibility == b.residual_flexibility
        assert a.load_residual_flexibility == b.load_residual_flexibility


def _band_only(mt: mc.ModalTrack) -> mc.ModalTrack:
    """The same modes without the residual band (test_residual_off_is_the_band_only_track:
    bit for bit the track modal_track(include_residual=False) gives)."""
    return mc.ModalTrack(mt.omega, mt.damping, mt.rail_shapes, mt.element_length,
                         mt.shear_parameter, mt.excitation_origin, mt.end_margin)


@pytest.mark.slow
def test_the_large_models_table_of_dipped_joint_peaks(model):
    """docs/large_models.md, "What it changes": every RK4 peak (1 us) of the default dipped
    joint in the table, without and with the residual flexibility, and the change, to the
    quoted digits (the default 48-element track and the old 12-element mesh)."""
    M, K, dofs = model
    case = mc.ImpactCase()
    fe = {inc: mc.ModalWheel.from_fe(M, K, dofs["contact"][0], load_dofs=dofs["hub"],
                                     include_residual=inc) for inc in (False, True)}
    rep = mc.ModalWheel.representative()
    tracks = {}
    for epb in (48, 12):
        with_residual = mc.DiscreteSupportTrack(elements_per_bay=epb).modal_track(5000.0)
        tracks[epb] = {True: with_residual, False: _band_only(with_residual)}

    def peak(wheel, track=None):
        m = mc.ImpactModel(wheel, track, excitation=case.excitation(), speed=case.speed)
        return m.simulate(case.duration(), "rk4", dt=1e-6, output_dt=1e-6).peak_force

    rows = {
        "FE wheel, default dipped joint (20 mrad, 120 km/h), two-layer track, RK4 peak":
            lambda inc: peak(fe[inc]),
        "FE wheel, the same on the default discrete modal track":
            lambda inc: peak(fe[inc], tracks[48][inc]),
        "FE wheel, the same on the old 12-element mesh":
            lambda inc: peak(fe[inc], tracks[12][inc]),
        "representative wheel, default dipped joint, default discrete modal track "
        "(48 el./bay), RK4 peak": lambda inc: peak(rep, tracks[48][inc]),
        "the same on the old 12-element mesh": lambda inc: peak(rep, tracks[12][inc]),
    }
    for label, run in rows.items():
        without, with_, change = table_row("large_models.md", label)
        a, b = run(False), run(True)
        assert rounds_to(a / 1e3, without.removesuffix(" kN")), (label, a, without)
        assert rounds_to(b / 1e3, with_.removesuffix(" kN")), (label, b, with_)
        percent = change.replace("*", "").split(" %")[0]
        assert rounds_to(100 * (b / a - 1), percent), (label, 100 * (b / a - 1), change)
