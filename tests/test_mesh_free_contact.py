"""The moving contact on the discrete track sees the continuous beam, not the mesh (issue 25).

Independent truth: the static Timoshenko element is exact at its nodes for consistent loads
(Tong 1969), so a numpy assembly (tests/test_discrete_track.py's, written out from Friedman
and Kosmatka's formulas) on a mesh that has a NODE at the load point gives the continuous
beam's point flexibility there exactly; modalcpp's corrected flexibility on a coarser mesh,
with the load inside an element, must equal it to round-off. Dynamics: the contact force on
a level rail on two meshes has the same lines at every harmonic of V/d; without the
correction it does not (the test can fail).
"""

import numpy as np
import pytest

from modalcpp.impact import ImpactModel
from modalcpp.track import DiscreteSupportTrack, ModalTrack

from test_discrete_track import load_vector, numpy_track


def _numpy_static_flexibility(bays, epb, x):
    M, Kr, Kp, Kb, phi, L = numpy_track(bays, epb)
    K = Kr + Kp + Kb
    nodes = bays * epb + 1
    f = load_vector(x, K.shape[0], nodes, L, phi)
    return float(f @ np.linalg.solve(K, f))


@pytest.mark.parametrize("xi", [1 / 3, 2 / 3])
def test_beam_flexibility_inside_an_element_is_a_nodal_solve_of_a_finer_mesh(xi):
    bays, epb = 6, 4
    t = DiscreteSupportTrack(bays=bays, elements_per_bay=epb)
    le = 0.6 / epb
    for e in (9, 10, 13):  # inside elements of bays 2 and 3
        x = (e + xi) * le
        exact = _numpy_static_flexibility(bays, 3 * epb, x)  # a node of the finer mesh at x
        coarse = _numpy_static_flexibility(bays, epb, x)     # the FE model: ripples
        assert t.beam_static_flexibility(x) == pytest.approx(exact, rel=1e-9)
        assert abs(t.static_flexibility(x) / exact - 1) > 1e-3
        assert t.static_flexibility(x) == pytest.approx(coarse, rel=1e-9)


def test_modal_track_static_receptance_is_the_beams_on_every_mesh():
    xs = 3 * 0.6 + 0.6 * np.linspace(0.0, 1.0, 61)
    ref = DiscreteSupportTrack(bays=12, elements_per_bay=48)
    beam = np.array([ref.beam_static_flexibility(x) for x in xs])
    for epb in (6, 12):
        mt = DiscreteSupportTrack(bays=12, elements_per_bay=epb).modal_track(2000.0)
        h0 = np.array([mt.receptance(0.0, x=x)[0].real for x in xs])
        assert np.max(np.abs(h0 / beam - 1)) < 5e-5  # the 0.005 %
        assert mt.has_interior_inertia and mt.rail is not None


def _band_only(t: ModalTrack) -> ModalTrack:
    return ModalTrack(t.omega, t.damping, t.rail_shapes, t.element_length, t.shear_parameter,
                      t.excitation_origin, t.end_margin, t.residual_band)


def _harmonics(track, speed, t_end=0.06):
    res = ImpactModel(track=track, speed=speed).simulate(t_end, method="rk4", dt=2e-6,
                                                         output_dt=1e-5)
    f, a = res.spectrum()
    fd = speed / 0.6
    n = np.arange(1, int(3000.0 / fd) + 1)
    idx = np.rint(n * fd / (f[1] - f[0])).astype(int)
    return a[idx]


@pytest.fixture(scope="module")
def meshes():
    return {epb: DiscreteSupportTrack(bays=16, elements_per_bay=epb).modal_track(3000.0)
            for epb in (12, 24)}


@pytest.mark.parametrize("speed", [40.0, 30.0])
def test_level_rail_lines_do_not_depend_on_the_mesh(meshes, speed):
    a12, a24 = (_harmonics(meshes[e], speed) for e in (12, 24))
    sleeper = a24[0]
    assert sleeper > 500.0
    assert np.max(np.abs(a12 - a24)) < 0.01 * sleeper
    # Without the element-interior correction the coarse mesh's line at V / le stands out.
    b12 = _harmonics(_band_only(meshes[12]), speed)
    assert np.max(np.abs(b12 - a24)) > 0.05 * sleeper


def _bogie(track, method, **kw):
    import modalcpp as mc
    w = mc.ModalWheel.representative()
    res = ImpactModel([w, w], track, mc.HertzContact(), mc.Excitation(), [1e5, 1e5], 40.0,
                      0.0, [0.0, 2.5]).simulate(0.01, method=method, output_dt=1e-5, **kw)
    return np.asarray(res.contact_force)


def test_every_path_sees_the_correction(meshes):
    """One wheel and two, RK4 (the factored modal step) and CVODE (Jacobian, roots, quiet
    start): the corrected coarse mesh agrees with the finer one much better than the
    uncorrected one does, and the two integrators agree with each other."""
    c12, c24 = meshes[12], meshes[24]
    one = {e: ImpactModel(track=meshes[e], speed=40.0) for e in (12, 24)}
    r12 = one[12].simulate(0.01, method="rk4", dt=2e-6, output_dt=1e-5).contact_force
    r24 = one[24].simulate(0.01, method="rk4", dt=2e-6, output_dt=1e-5).contact_force
    v12 = one[12].simulate(0.01, method="cvode", rtol=1e-8, output_dt=1e-5).contact_force
    b12 = ImpactModel(track=_band_only(c12), speed=40.0).simulate(
        0.01, method="rk4", dt=2e-6, output_dt=1e-5).contact_force
    off = np.max(np.abs(b12 - r24))
    assert off > 100.0
    assert np.max(np.abs(r12 - r24)) < 0.2 * off
    assert np.max(np.abs(v12 - r12)) < 1e-3 * off
    m12 = _bogie(c12, "rk4", dt=2e-6)
    m24 = _bogie(c24, "rk4", dt=2e-6)
    mv12 = _bogie(c12, "cvode", rtol=1e-8)
    mb12 = _bogie(_band_only(c12), "rk4", dt=2e-6)
    moff = np.max(np.abs(mb12 - m24))
    assert moff > 100.0
    assert np.max(np.abs(m12 - m24)) < 0.2 * moff
    assert np.max(np.abs(mv12 - m12)) < 1e-3 * moff
