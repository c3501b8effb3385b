"""The wheel/rail impact engine against an independent numpy/scipy reference, closed
forms and the physics trends the literature expects."""


import numpy as np
import pytest

import modalcpp as mc
import reference_impact as ref
from quoted import assert_quoted, rounds_to
from thread_helpers import in_two_threads

REF_TRACK = dict(rail_mass=39.8, pad_stiffness=5.81e8, pad_damping=7.35e4, sleeper_mass=362.0,
                 ballast_stiffness=1.72e8, ballast_damping=2.33e5)


def ref_track_for(track):
    return ref.two_layer_track(track.rail_mass, track.pad_stiffness, track.pad_damping,
                               track.sleeper_mass, track.ballast_stiffness, track.ballast_damping)


@pytest.fixture(scope="module")
def default_runs():
    """The default case (paper Example 3 set-up) with the reference's track values."""
    track = mc.TwoLayerTrack(**REF_TRACK)
    model = mc.ImpactModel(mc.ModalWheel.representative(), track, mc.HertzContact(9.41e10),
                           mc.DippedJoint(0.02, 0.5, 0.6), load=1e5, speed=120 / 3.6)
    rk4 = model.simulate(0.03, dt=1e-6)
    cvode = model.simulate(0.03, method="cvode", rtol=1e-10, output_dt=1e-6)
    reference = ref.simulate(0.03, method="DOP853", rtol=1e-10, track=ref_track_for(track))
    return model, rk4, cvode, reference


@pytest.mark.parametrize("which", ["rk4", "cvode"])
def test_default_case_agrees_with_independent_reference(default_runs, which):
    _, rk4, cvode, reference = default_runs
    res = rk4 if which == "rk4" else cvode
    assert res.peak_force == pytest.approx(reference["peak_force"], rel=1e-3)
    f_ref = np.interp(res.time, reference["time"], reference["force"])
    rms = np.sqrt(np.mean((res.contact_force - f_ref) ** 2))
    assert rms < 5e-3 * reference["peak_force"]
    # much tighter in fact: same model, independent code
    assert abs(res.peak_force / reference["peak_force"] - 1) < 1e-5
    # The README quotes both to 0.1 N (the earlier fit's track values).
    assert_quoted(reference["peak_force"], "289 549.5", "README.md",
                  "gives 289 549.5 N and modalcpp 289 549.5 N (RK4 and CVODE, agreement "
                  "better than 1e-5)")
    assert rounds_to(res.peak_force, "289 549.5"), res.peak_force


def test_rk4_and_cvode_agree_on_default_case(default_runs):
    _, rk4, cvode, _ = default_runs
    assert cvode.peak_force == pytest.approx(rk4.peak_force, rel=1e-6)
    np.testing.assert_allclose(cvode.time, rk4.time, rtol=0, atol=1e-12)
    assert np.abs(cvode.contact_force - rk4.contact_force).max() < 1e-5 * rk4.peak_force
    assert len(rk4.contact_loss_intervals) == 0  # parabolic 20 mrad: no loss of contact
    assert cvode.stats.breakpoint_stops >= 1 and cvode.stats.method == "cvode-bdf"


@pytest.mark.parametrize("track", [
    mc.LumpedTrack(245.0, 1.5e8, 5.51e4),
    mc.TwoLayerTrack(**REF_TRACK),
    mc.TwoLayerTrack(**REF_TRACK).equivalent(),
], ids=["lumped", "two_layer", "equivalent"])
@pytest.mark.parametrize("method", ["rk4", "cvode"])
def test_quiet_start_keeps_the_load(track, method):
    model = mc.ImpactModel(mc.ModalWheel.representative(), track, mc.HertzContact(), mc.Excitation())
    kw = dict(dt=1e-6) if method == "rk4" else dict(rtol=1e-10)
    res = model.simulate(0.1, method=method, **kw)
    assert np.abs(res.contact_force / 1e5 - 1).max() < 1e-9
    # From all-zero modal initial conditions the same model is visibly disturbed: the
    # paper's transform is what makes the start quiet.
    bad = model.simulate(0.01, method=method, initial_condition="zero_modal", **kw)
    assert np.abs(bad.contact_force / 1e5 - 1).max() > 0.01


def test_two_layer_equals_its_equivalent_form():
    t = mc.TwoLayerTrack.uic60_medium()
    f = np.logspace(0, 4, 300)
    np.testing.assert_allclose(t.equivalent().receptance(f), t.receptance(f), rtol=1e-10)


def test_uic60_medium_fits_the_beam_within_2_db():
    f = np.logspace(np.log10(20), np.log10(2000), 200)
    beam = mc.infinite_rail_receptance(f)
    fit = mc.TwoLayerTrack.uic60_medium().receptance(f)
    err_db = 20 * np.log10(np.abs(fit) / np.abs(beam))
    assert np.sqrt(np.mean(err_db**2)) < 2.0


def test_linear_regime_matches_frequency_domain():
    """Tiny harmonic roughness, contact never lost: the steady force amplitude equals
    r / (alpha_wheel + alpha_rail + 1/k_H) at the excitation frequency."""
    wheel, track, contact = mc.ModalWheel.representative(), mc.LumpedTrack(200.0, 1e8, 2e5), mc.HertzContact()
    speed, wavelength, amp = 20.0, 0.1, 1e-7
    f_exc = speed / wavelength
    model = mc.ImpactModel(wheel, track, contact, mc.Excitation.harmonic(amp, wavelength), speed=speed)
    res = model.simulate(0.2, method="cvode", rtol=1e-10, output_dt=1e-5)
    t, f = res.time, res.contact_force - 1e5
    late = t > 0.1  # transients of the lumped track (~ 0.01 s) have decayed
    # least-squares amplitude at f_exc
    basis = np.column_stack([np.sin(2 * np.pi * f_exc * t[late]), np.cos(2 * np.pi * f_exc * t[late])])
    coef = np.linalg.lstsq(basis, f[late], rcond=None)[0]
    amplitude = np.hypot(*coef)
    alpha = wheel.receptance(f_exc)[0] + track.receptance(f_exc)[0] + 1 / contact.linear_stiffness(1e5)
    assert amplitude == pytest.approx(amp / abs(alpha), rel=0.01)


def test_jacobian_matches_finite_differences():
    model = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.1))
    s = model.initial_state() * (1 + 1e-3 * np.sin(np.arange(model.state_size)))
    J = model.jacobian(0.001, s)
    h = 1e-7 * np.maximum(np.abs(s), 1e-6)
    fd = np.column_stack([(model.rhs(0.001, s + h[i] * np.eye(len(s))[i]) -
                           model.rhs(0.001, s - h[i] * np.eye(len(s))[i])) / (2 * h[i])
                          for i in range(len(s))])
    scale = np.abs(J).max(axis=1, keepdims=True) + 1e-300
    assert np.abs((J - fd) / scale).max() < 1e-5


def peak_at(speed_kmh=120.0, angle=0.02, shape="parabolic", t_end=0.03):
    speed = speed_kmh / 3.6
    position = 0.6 * speed / (120 / 3.6)  # the joint is reached after ~18 ms
    model = mc.ImpactModel(excitation=mc.DippedJoint(angle, 0.5, position, shape=shape), speed=speed)
    return model.simulate(max(t_end, position / speed + 0.012), method="cvode", rtol=1e-8)


def test_peak_grows_with_speed_and_angle():
    speeds = [40, 80, 120, 160, 200]
    peaks = [peak_at(speed_kmh=v).peak_force for v in speeds]
    assert all(b > a for a, b in zip(peaks, peaks[1:])), peaks
    angles = [0.005, 0.01, 0.02, 0.03]
    peaks = [peak_at(angle=a).peak_force for a in angles]
    assert all(b > a for a, b in zip(peaks, peaks[1:])), peaks


def test_small_angle_increment_is_proportional_to_2_alpha_v():
    incs = {}
    for angle, v in [(0.002, 60.0), (0.004, 60.0), (0.002, 120.0)]:
        incs[(angle, v)] = peak_at(speed_kmh=v, angle=angle).peak_force - 1e5
    base = incs[(0.002, 60.0)]
    assert incs[(0.004, 60.0)] / base == pytest.approx(2.0, rel=0.15)
    assert incs[(0.002, 120.0)] / base == pytest.approx(2.0, rel=0.25)


def test_contact_loss_on_sharp_v_but_not_on_parabolic_dip():
    # A sharp V entry: the wheel cannot follow the corner arc (V^2/R >> W/m); 40 mrad here,
    # since at 20 mrad the rail springing back keeps contact on this track.
    v = peak_at(shape="straight", speed_kmh=120, angle=0.04)
    assert len(v.contact_loss_intervals) >= 1
    assert v.stats.root_events >= 2 and not v.in_contact.all()
    p = peak_at(shape="parabolic", speed_kmh=120)
    assert len(p.contact_loss_intervals) == 0 and p.in_contact.all()


def test_solver_error_names_the_flag():
    model = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.3))
    with pytest.raises(mc.SolverError, match="CV_TOO_MUCH_WORK") as info:
        model.simulate(0.03, method="cvode", max_num_steps=10)
    assert info.value.flag == "CV_TOO_MUCH_WORK"
    assert 0 < info.value.time < 0.03
    assert "max_num_steps" in str(info.value)


def test_two_models_in_two_threads():
    models = [mc.ImpactModel(excitation=mc.DippedJoint(a, 0.5, 0.3)) for a in (0.01, 0.02)]
    expected = [m.simulate(0.015, dt=2e-6).contact_force for m in models]
    got = in_two_threads(lambda i: models[i].simulate(0.015, dt=2e-6).contact_force)
    for g, e in zip(got, expected):
        np.testing.assert_array_equal(g, e)


def test_spectrum_of_default_case_matches_numpy_rfft(default_runs):
    _, _, cvode, _ = default_runs
    f, a = cvode.spectrum()
    n, dt = cvode.time.size, 1e-6
    np.testing.assert_allclose(f, np.fft.rfftfreq(n, dt), rtol=1e-12)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)  # periodic Hann
    x = cvode.contact_force - cvode.contact_force.mean()
    ref_amp = 2 * np.abs(np.fft.rfft(w * x)) / w.sum()
    # interior bins (DC and Nyquist conventions aside)
    np.testing.assert_allclose(a[1:-1], ref_amp[1:-1], rtol=1e-6, atol=1e-9 * ref_amp.max())


@pytest.mark.parametrize(
    "call, pattern",
    [
        (lambda: mc.ModalWheel(-600, [1000], [100], [0.01]), "^mass:"),
        (lambda: mc.ModalWheel(600, [1000], [-100], [0.01]), "^modal_masses:"),
        (lambda: mc.ModalWheel(600, [1000], [100], [-0.01]), "^damping:"),
        (lambda: mc.LumpedTrack(0.0, 1e8, 1e5), "^mass:"),
        (lambda: mc.LumpedTrack(100.0, -1e8, 1e5), "^stiffness:"),
        (lambda: mc.TwoLayerTrack(40, 5e8, -1, 300, 1e8, 1e5), "^pad_damping:"),
        (lambda: mc.HertzContact(0.0), "^c_h:"),
        (lambda: mc.ImpactModel(speed=0.0), "^speed:"),
        (lambda: mc.ImpactModel(load=-1.0), "^load:"),
        (lambda: mc.ImpactModel(start=np.nan), "^start:"),
        (lambda: mc.ImpactModel().simulate(0.01, dt=0.0), "^dt:"),
        (lambda: mc.ImpactModel().simulate(0.01, dt=0.02), "^dt:"),
        (lambda: mc.ImpactModel().simulate(-1.0), "^t_end:"),
        (lambda: mc.ImpactModel().simulate(0.01, method="cvode", rtol=0.0), "^rtol:"),
        (lambda: mc.ImpactModel().simulate(0.01, method="cvode", atol=[1e-9]), "^atol:"),
        (lambda: mc.ImpactModel().simulate(0.01, method="euler"), "^method:"),
        (lambda: mc.ImpactModel().simulate(0.01, method="cvode", variant="radau"), "^variant:"),
        (lambda: mc.DippedJoint(0.02, 0.5, 0.3, wheel_radius=0.0), "^wheel_radius:"),
    ],
)
def test_bad_input_raises_value_error(call, pattern):
    with pytest.raises(ValueError, match=pattern):
        call()


def test_wrong_component_types_raise_type_error():
    with pytest.raises(TypeError, match="^track:"):
        mc.ImpactModel(track="ballasted")


def test_hertz_force_and_stiffness_vectorised_and_nan_is_not_a_loss_of_contact():
    c = mc.HertzContact(9.41e10)
    d = np.array([-1e-4, 0.0, 2e-5, 1.04e-4])
    np.testing.assert_allclose(c.force(d), 9.41e10 * np.clip(d, 0, None) ** 1.5, rtol=1e-15)
    h = 1e-10
    fd = (c.force(d[2:] + h) - c.force(d[2:] - h)) / (2 * h)
    np.testing.assert_allclose(c.stiffness(d[2:]), fd, rtol=1e-6)
    assert c.stiffness(-1e-4) == 0.0 and isinstance(c.force(1e-4), float)
    assert np.isnan(c.force(float("nan"))) and np.isnan(c.stiffness(float("nan")))
    assert np.isnan(c.force([1e-4, np.nan])[1])
