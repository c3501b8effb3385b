"""The linear wheel/rail model, the hybrid round trip (harmonic roughness -> time-domain
run -> equivalent roughness back at its level; the linear model's force against the run's),
the sound power against an independent numpy evaluation of the same formulas, the trends
in coarse form, and bad input."""

import numpy as np
import pytest

import modalcpp as mc

ac = mc.acoustics
V = 100 / 3.6


def default_model(excitation=None, **kw):
    return mc.ImpactModel(excitation=excitation, speed=kw.pop("speed", V), **kw)


def test_linear_response_is_the_sum_of_the_parts():
    model = default_model()
    f = np.array([50.0, 300.0, 1150.0, 3000.0])
    lin = ac.linear_response(model, f)
    np.testing.assert_allclose(lin.wheel, model.wheel.receptance(f), rtol=1e-12)
    np.testing.assert_allclose(lin.rail, model.track.receptance(f), rtol=1e-10)
    np.testing.assert_allclose(lin.contact, 1 / model.contact.linear_stiffness(model.load))
    np.testing.assert_allclose(lin.total, lin.wheel + lin.rail + lin.contact, rtol=1e-15)
    np.testing.assert_allclose(lin.force, -1 / lin.total, rtol=1e-15)
    np.testing.assert_allclose(lin.wheel_modes.sum(axis=1), lin.wheel, rtol=1e-10)
    w = 2 * np.pi * f
    np.testing.assert_allclose(lin.rail_velocity, 1j * w * lin.rail * lin.force, rtol=1e-14)


def harmonic_run(wavelength, periods_after=None):
    exc = mc.Excitation.harmonic(1e-6, wavelength)
    model = default_model(exc)
    period = wavelength / V
    start = 0.12
    n = int(np.ceil(0.2 / period))
    t_end = start + n * period
    dt = 5e-6
    res = model.simulate(t_end, dt=dt, output_dt=dt)
    return model, res, start


@pytest.mark.parametrize("wavelength", [0.02, 0.05, 0.20])
def test_round_trip_equivalent_roughness_and_linear_force(wavelength):
    model, res, start = harmonic_run(wavelength)
    assert res.contact_loss_intervals.shape == (0, 2)
    eq = ac.equivalent_roughness(res, model, start_time=start)
    method = res.equivalent_roughness(model, start_time=start)  # the result's method: the same
    np.testing.assert_array_equal(method.level_db, eq.level_db)
    k = int(np.argmin(np.abs(np.log(eq.wavelength / wavelength))))
    target = 20 * np.log10(1 / np.sqrt(2))
    err_r = eq.level_db[k] - target
    # the linear model's force against the run's, in the roughness's frequency band
    f0 = V / wavelength
    t = np.asarray(res.time)
    sel = t >= start - 1e-12
    lv = ac.band_levels(np.asarray(res.contact_force)[sel], 1 / 5e-6)
    j = int(np.argmin(np.abs(np.log(lv.centre_hz / f0))))
    lin = ac.linear_response(model, [f0])
    linear_db = 10 * np.log10(np.abs(lin.force[0] * 1e-6) ** 2 / 2)
    err_f = lv.level_db[j] - linear_db
    print(f"\nlambda {wavelength} m: equivalent roughness {eq.level_db[k]:.3f} dB "
          f"(target {target:.3f}, error {err_r:+.3f}); force {lv.level_db[j]:.2f} dB re 1 N "
          f"against linear {linear_db:.2f} (error {err_f:+.3f})")
    assert abs(err_r) < 0.5
    assert abs(err_f) < 0.5


def test_sound_power_is_the_formula_evaluated_independently():
    model = default_model()
    lam, lev = ac.cnossos_rail_roughness("E")
    bands = ac.third_octave_bands(500, 500)
    sp = ac.rolling_noise(model, lam, lev, bands=bands, contact_filter=None)
    # independent: 64 log-spaced lines in the band, flat roughness density in wavenumber
    b_lo, b_hi = bands.lower_hz[0], bands.upper_hz[0]
    e = np.linspace(np.log(b_lo), np.log(b_hi), 65)
    fa, fb = np.exp(e[:-1]), np.exp(e[1:])
    f = np.sqrt(fa * fb)
    nu = f / V
    k_lam = 1 / np.asarray(lam)
    order = np.argsort(k_lam)
    kc = k_lam[order]
    lv = np.asarray(lev)[order]
    edges = np.sqrt(kc[:-1] * kc[1:])
    lo = np.r_[kc[0] / 2 ** (1 / 6), edges]
    hi = np.r_[edges, kc[-1] * 2 ** (1 / 6)]
    band = np.searchsorted(hi, nu, side="right")
    dens = 1e-12 * 10 ** (lv[band] / 10) / (hi[band] - lo[band])
    lin = ac.linear_response(model, f)
    fms = np.abs(lin.force) ** 2 * dens / V * (fb - fa)
    w = 2 * np.pi * f
    vr2 = np.abs(1j * w * lin.rail) ** 2 * fms
    rho, c = ac.AIR_DENSITY, ac.SPEED_OF_SOUND
    sig = ac.rail_radiation_ratio(f, 0.68)
    dr = ac.decay_rate(mc.RailProperties.uic60(), f, theory="euler_bernoulli")
    w_rail = np.sum(rho * c * sig * 0.68 * vr2 * 8.685889638 / dr)
    assert sp.rail[0] == pytest.approx(w_rail, rel=1e-9)
    kr = w / c * 0.46
    nd = [1] + list(range(2, 14))
    ww = sum(ac.cylinder_radiation_efficiency(kr, n) * 0.5 * np.abs(1j * w * lin.wheel_modes[:, m]) ** 2 * fms
             for m, n in enumerate(nd))
    assert sp.wheel[0] == pytest.approx(rho * c * 2 * np.pi * 0.46 * 0.135 * ww.sum(), rel=1e-9)
    assert sp.total_db[0] == pytest.approx(10 * np.log10((sp.rail[0] + sp.wheel[0]) / 1e-12))


def test_impact_noise_default_case_runs_and_is_consistent():
    model = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.6))
    res = model.simulate(0.04, dt=5e-6, output_dt=5e-6)
    sp = ac.impact_noise(res, model, f_min_hz=50, f_max_hz=10000, per_length=100.0)
    a = ac.a_weighting(sp.bands.nominal_hz)
    assert sp.total_dba == pytest.approx(10 * np.log10(np.sum((sp.rail + sp.wheel) * 10 ** (a / 10)) / 1e-12))
    eq = ac.equivalent_roughness(res, model, per_length=100.0)
    eq_rec = ac.equivalent_roughness(res, model)
    # per_length spreads the record's energy over 100 m instead of V T
    record = res.time.size * 5e-6          # N samples of dt each
    np.testing.assert_allclose(eq.level_db - eq_rec.level_db,
                               10 * np.log10(model.speed * record / 100.0), atol=1e-9)


def test_bad_input():
    model = default_model(mc.Excitation.harmonic(1e-6, 0.05))
    res = model.simulate(0.01, dt=5e-6, output_dt=5e-6)
    with pytest.raises(ValueError, match="^bands: .* beyond the Nyquist"):
        ac.band_levels(np.ones(100), 1000.0, bands=ac.third_octave_bands(400, 800))
    with pytest.raises(ValueError, match="^bands: .* below the record's resolution"):
        ac.band_levels(np.ones(100), 1000.0, bands=ac.third_octave_bands(5, 100))
    with pytest.raises(ValueError, match="^bands: .*outside the result's range"):
        ac.impact_noise(res, model, bands=ac.third_octave_bands(20, 100))
    with pytest.raises(ValueError, match="^bands: .*outside the result's range"):
        ac.impact_noise(res, model, bands=ac.third_octave_bands(100000, 125000))
    cv = model.simulate(0.01, method="cvode", rtol=1e-6)   # every internal step: not uniform
    with pytest.raises(ValueError, match="^result: must be a uniform grid"):
        ac.equivalent_roughness(cv, model)
    with pytest.raises(ValueError, match="^x: must be a uniform grid"):
        ac.roughness_levels([0, 1, 3, 4, 5], [0, 1, 0, 1, 0])
    with pytest.raises(ValueError, match="^wheel_radius:"):
        ac.hertz_patch(-0.46, 0.3, 1e5)
    with pytest.raises(ValueError, match="^load:"):
        ac.hertz_patch(0.46, 0.3, -1e5)
    with pytest.raises(ValueError, match="^load:"):
        ac.contact_filter([0.01], 0.46, -5.0)
    with pytest.raises(ValueError, match="^wheel_radius:"):
        ac.contact_filter([0.01], -0.46, 5e4)
    with pytest.raises(ValueError, match="^wavelengths: .* beyond the Nyquist"):
        x = np.arange(1001) * 1e-3
        ac.roughness_levels(x, np.sin(x), [0.1, 0.0021])
    with pytest.raises(ValueError, match="^wavelengths: .* longer than the record"):
        x = np.arange(1001) * 1e-3
        ac.roughness_levels(x, np.sin(x), [2.0, 0.1])
    with pytest.raises(ValueError, match="^origin: the EN 15461 positions"):
        mc.DiscreteSupportTrack(bays=70, elements_per_bay=4).decay_rate([100.0], origin=10.0)
    with pytest.raises(ValueError, match="^track: has 20 bays"):
        mc.DiscreteSupportTrack(bays=20, elements_per_bay=4).decay_rate([100.0])


def test_loss_of_contact_is_refused_unless_accepted():
    model = mc.ImpactModel(excitation=mc.WheelFlat(0.05, 0.3), speed=120 / 3.6)
    res = model.simulate(0.03, dt=5e-6, output_dt=5e-6)
    assert res.contact_loss_intervals.shape[0] > 0
    with pytest.raises(ValueError, match="^result: the wheel lost contact .* linear model .* does not hold"):
        ac.equivalent_roughness(res, model)
    with pytest.raises(ValueError, match="^result: the wheel lost contact"):
        ac.impact_noise(res, model)
    eq = ac.equivalent_roughness(res, model, accept_loss_of_contact=True)
    assert np.isfinite(eq.level_db).all()


def test_results_pickle():
    import pickle
    model = default_model()
    lam, lev = ac.cnossos_rail_roughness("E")
    sp = ac.rolling_noise(model, lam, lev, f_min_hz=500, f_max_hz=1000)
    for obj in (sp, sp.bands, ac.hertz_patch(), ac.linear_response(model, [100.0, 200.0]),
                mc._core.iso3095_limit(), ac.iso3095_limit(),
                ac.roughness_levels(np.arange(1000) * 1e-3, np.sin(np.arange(1000) * 0.3))):
        back = pickle.loads(pickle.dumps(obj))
        for name in ("total_db", "centre_hz", "a", "total", "level_db"):
            if hasattr(obj, name):
                np.testing.assert_array_equal(getattr(back, name), getattr(obj, name))
