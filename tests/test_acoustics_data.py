"""Standard spectra against a second transcription: the CNOSSOS-EU tables as the
NoiseModelling project transcribes them (RailwayCnossosEU_2020.json, typed in here
independently of the library's tables), ISO 3095 against CNOSSOS-EU's class E."""

import numpy as np
import pytest

import modalcpp as mc

ac = mc.acoustics
GRID = np.array([2000, 1600, 1250, 1000, 800, 630, 500, 400, 315, 250, 200, 160, 125, 100, 80,
                 63, 50, 40, 31.5, 25, 20, 16, 12.5, 10, 8, 6.3, 5, 4, 3.15, 2.5, 2, 1.6, 1.25,
                 1, 0.8]) * 1e-3
# NoiseModelling RailwayCnossosEU_2020.json, Track/RailRoughness "3" and "4"
NM_RAIL_E = [17.1] * 8 + [15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2, -5.0, -5.6, -6.2,
                          -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0, -11.6, -12.2, -12.8,
                          -13.4, -14.0, -14.0]
NM_RAIL_M = [35.0, 31.0, 28.0, 25.0, 23.0, 20.0, 17.0, 13.5, 10.5, 9.0, 6.5, 5.5, 5.0, 3.5, 2.0, 0.1,
             -0.2, -0.3, -0.8, -3.0, -5.0, -7.0, -8.0, -9.0, -10.0, -12.0, -13.0, -14.0, -15.0,
             -16.0, -17.0, -18.0, -19.0, -19.0, -19.0]
# ImpactNoise "3" (single joint per 100 m)
NM_IMPACT = [22.0] * 5 + [20.0, 16.0, 15.0, 14.0, 15.0, 14.0, 12.0, 11.0, 10.0, 9.0, 8.0, 6.0, 3.0,
                          2.0, -3.0, -8.0, -13.0, -17.0, -19.0, -22.0, -25.0, -26.0, -32.0, -35.0,
                          -40.0, -43.0, -45.0, -47.0, -49.0, -50.0]
# Vehicle/ContactFilter "6" (50 kN, 920 mm) and "7" (100 kN, 920 mm)
NM_A3_50_920 = [0.0] * 12 + [-0.1, -0.1, -0.3, -0.6, -1.1, -1.3, -3.5, -5.3, -8.0, -12.0, -16.8,
                             -17.7, -18.0, -21.5, -21.8, -22.8, -24.0, -24.5, -25.0, -27.3, -28.1,
                             -28.9, -29.7]
NM_A3_100_920 = [0.0] * 11 + [-0.1, -0.2, -0.3, -0.6, -1.0, -1.8, -3.2, -5.4, -8.7, -12.2, -16.7,
                              -17.7, -17.8, -20.7, -22.1, -22.8, -24.0, -24.5, -24.7, -27.0, -27.8,
                              -28.6, -29.4, -30.2]
# WheelRoughness "3" (cast iron): resampled onto the 35-band grid, more decimals
NM_WHEEL_CI = [2.1684615861341738] * 11 + [2.3670045893225948, 0.614781263900754, 2.610924413363449,
               5.7565285612028694, 8.7784615861341742, 11.110011512915291, 10.95837155865965,
               9.7914593750572188, 7.4916045909735924, 5.148695207491488, 3.0225898933653781,
               1.28616199715323, 0.167997434442427, -0.702413370803574, -1.167439464293351,
               -1.02041103167661, 0.271557355244967, 0.238403459692385, 1.321311142906995] + \
              [3.0971084574824519] * 5


def test_rail_roughness_classes_match_the_second_transcription():
    for cls, ref in (("E", NM_RAIL_E), ("M", NM_RAIL_M)):
        t = ac.cnossos_rail_roughness(cls)
        np.testing.assert_allclose(t.wavelength, GRID, rtol=1e-12)
        np.testing.assert_array_equal(t.level_db, ref)
        assert "2021/1226" in t.source


def test_iso3095_limit_is_class_e_over_its_range():
    lam, lev = ac.iso3095_limit()
    assert lam[0] == pytest.approx(0.4) and lam[-1] == pytest.approx(3.15e-3) and lam.size == 22
    e = ac.cnossos_rail_roughness("E")
    sel = (e.wavelength <= 0.4 + 1e-12) & (e.wavelength >= 3.15e-3 - 1e-12)
    np.testing.assert_array_equal(lev, e.level_db[sel])
    assert lev[lam.tolist().index(0.1)] == 4.9 and lev[-1] == -11.0


def test_contact_filter_and_impact_tables_match_the_second_transcription():
    np.testing.assert_array_equal(ac.cnossos_contact_filter(0.92, 50e3).level_db, NM_A3_50_920)
    np.testing.assert_array_equal(ac.cnossos_contact_filter(0.92, 100e3).level_db, NM_A3_100_920)
    np.testing.assert_array_equal(ac.cnossos_impact_roughness().level_db, NM_IMPACT)
    three = ac.cnossos_impact_roughness(3.0).level_db
    np.testing.assert_allclose(three - np.array(NM_IMPACT), 10 * np.log10(3.0), atol=1e-12)


def test_wheel_roughness_matches_the_resampled_transcription_to_its_rounding():
    t = ac.cnossos_wheel_roughness("cast_iron")
    assert t.wavelength.size == 32 and t.wavelength[0] == pytest.approx(1.0)
    # the library's grid uses the Directive's 120, 12 and 3.2 mm labels; map them
    nominal = np.where(np.isclose(t.wavelength, 0.12), 0.125, t.wavelength)
    nominal = np.where(np.isclose(nominal, 0.012), 0.0125, nominal)
    nominal = np.where(np.isclose(nominal, 0.0032), 0.00315, nominal)
    nominal = np.where(np.isclose(nominal, 0.0012), 0.00125, nominal)
    for lam, lev in zip(nominal, t.level_db):
        k = int(np.argmin(np.abs(GRID - lam)))
        assert abs(GRID[k] - lam) < 1e-9
        assert lev == pytest.approx(NM_WHEEL_CI[k], abs=0.05)


def test_unknown_table_entries_are_refused():
    with pytest.raises(ValueError, match="^roughness_class:"):
        ac.cnossos_rail_roughness("X")
    with pytest.raises(ValueError, match="^brake:"):
        ac.cnossos_wheel_roughness("wood")
    with pytest.raises(ValueError, match="^load: no Table G-2 column"):
        ac.cnossos_contact_filter(0.92, 75e3)
    with pytest.raises(ValueError, match="^load:"):
        ac.cnossos_contact_filter(0.92, -1.0)
