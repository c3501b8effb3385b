// Docstrings of the acoustics bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_acoustics {

inline constexpr const char* Bands_index = R"doc(Band numbers n (0: the 1 kHz band).)doc";

inline constexpr const char* Bands_centre_hz = R"doc(Exact centre frequencies (Hz).)doc";

inline constexpr const char* Bands_lower_hz = R"doc(Lower band edges (Hz).)doc";

inline constexpr const char* Bands_upper_hz = R"doc(Upper band edges (Hz).)doc";

inline constexpr const char* Bands_nominal_hz = R"doc(Nominal centre frequencies (Hz).)doc";

inline constexpr const char* Bands_fraction = R"doc(Bands per octave (1 or 3).)doc";

inline constexpr const char* Bands_size = R"doc(The number of bands.)doc";

inline constexpr const char* third_octave_bands = R"doc(One-third-octave bands (IEC 61260-1) covering a range.

Parameters
----------
f_min_hz : float
    Lowest centre (Hz).
f_max_hz : float
    Highest centre (Hz).

Returns
-------
Bands
    The bands.)doc";

inline constexpr const char* octave_bands = R"doc(Octave bands (IEC 61260-1) covering a range.

Parameters
----------
f_min_hz : float
    Lowest centre (Hz).
f_max_hz : float
    Highest centre (Hz).

Returns
-------
Bands
    The bands.)doc";

inline constexpr const char* bands_from_centres = R"doc(Bands with edges at the geometric means of given centres.

Parameters
----------
centres : ndarray
    Centre frequencies (Hz).

Returns
-------
Bands
    The bands.)doc";

inline constexpr const char* nominal_third_octave = R"doc(The nominal one-third-octave centre of band n.

Parameters
----------
n : int
    Band index.

Returns
-------
float
    Frequency (Hz).)doc";

inline constexpr const char* a_weighting_db = R"doc(The A-weighting (IEC 61672-1).

Parameters
----------
f_hz : ndarray
    Frequencies (Hz).

Returns
-------
ndarray
    Weighting (dB).)doc";

inline constexpr const char* band_sum = R"doc(Sum a line spectrum into bands.

Parameters
----------
f_hz : ndarray
    Line frequencies (Hz).
power : ndarray
    Power per line (any unit).
bands : Bands
    The bands.

Returns
-------
ndarray
    Power per band (the same unit).)doc";

inline constexpr const char* band_mean_squares = R"doc(Mean squares of a signal per band.

Parameters
----------
x : ndarray
    Samples (the signal's unit, e.g. N or m).
fs_hz : float
    Sampling rate (Hz).
bands : Bands
    The bands.

Returns
-------
ndarray
    Mean squares (the unit squared).)doc";

inline constexpr const char* line_spectrum = R"doc(The one-sided mean-square line spectrum of a signal.

Parameters
----------
x : ndarray
    Samples (the signal's unit, e.g. N or m).
fs_hz : float
    Sampling rate (Hz).

Returns
-------
tuple
    (frequencies in Hz, mean squares).)doc";

inline constexpr const char* levels_db = R"doc(Levels 10 log10(mean_square / reference^2).

Parameters
----------
mean_square : ndarray
    Mean squares.
reference : float
    Reference (the quantity's unit).

Returns
-------
ndarray
    Levels (dB).)doc";

inline constexpr const char* RoughnessSpectrum_wavelength = R"doc(Band centre wavelengths (m).)doc";

inline constexpr const char* RoughnessSpectrum_nominal_wavelength = R"doc(Nominal band wavelengths (m).)doc";

inline constexpr const char* RoughnessSpectrum_shortest = R"doc(Shortest resolved wavelength (m).)doc";

inline constexpr const char* RoughnessSpectrum_longest = R"doc(Longest resolved wavelength (m).)doc";

inline constexpr const char* RoughnessSpectrum_level_db = R"doc(Band levels (dB re 1 um).)doc";

inline constexpr const char* roughness_levels = R"doc(One-third-octave roughness levels of a measured profile (EN 15610).

Parameters
----------
x : ndarray
    Positions (m).
z : ndarray
    Heights (m).
wavelengths : ndarray
    Band centre wavelengths (m); empty: all resolved.

Returns
-------
RoughnessSpectrum
    The spectrum.)doc";

inline constexpr const char* WavelengthTable_wavelength = R"doc(Wavelengths (m).)doc";

inline constexpr const char* WavelengthTable_level_db = R"doc(Levels (dB re 1 um, or dB for a filter).)doc";

inline constexpr const char* WavelengthTable_source = R"doc(Where the table comes from.)doc";

inline constexpr const char* iso3095_limit = R"doc(The ISO 3095:2013 rail roughness limit spectrum (dB re 1 um).)doc";

inline constexpr const char* cnossos_rail_roughness = R"doc(A CNOSSOS-EU rail roughness spectrum (Directive (EU) 2015/996).

Parameters
----------
roughness_class : str
    'E' or 'M'.

Returns
-------
WavelengthTable
    Levels (dB re 1 um).)doc";

inline constexpr const char* cnossos_wheel_roughness = R"doc(A CNOSSOS-EU wheel roughness spectrum.

Parameters
----------
brake : str
    'cast_iron', 'composite' or 'disc'.

Returns
-------
WavelengthTable
    Levels (dB re 1 um).)doc";

inline constexpr const char* cnossos_contact_filter = R"doc(The CNOSSOS-EU contact filter.

Parameters
----------
wheel_diameter : float
    Wheel diameter (m).
load : float
    Wheel load (N).

Returns
-------
WavelengthTable
    Filter (dB).)doc";

inline constexpr const char* cnossos_impact_roughness = R"doc(The CNOSSOS-EU impact roughness of rail joints.

Parameters
----------
joints_per_100m : float
    Joint density (per 100 m).

Returns
-------
WavelengthTable
    Levels (dB re 1 um).)doc";

inline constexpr const char* contact_filter_db = R"doc(The contact filter of a Hertz patch.

Parameters
----------
wavelengths : ndarray
    Wavelengths (m).
a : float
    Patch semi-axis along the rail (m).
model : str
    'ford_thompson' or 'remington'.
bands : bool
    Band-averaged instead of narrowband.

Returns
-------
ndarray
    Filter (dB).)doc";

inline constexpr const char* cylinder_radiation_efficiency = R"doc(The radiation efficiency of a cylinder harmonic.

Parameters
----------
kr : ndarray
    Helmholtz number k r (dimensionless).
n : int
    Circumferential order.

Returns
-------
ndarray
    Efficiency (dimensionless).)doc";

inline constexpr const char* rail_radiation_ratio = R"doc(The rail's radiation ratio.

Parameters
----------
f_hz : ndarray
    Frequencies (Hz).
perimeter : float
    Rail perimeter (m).
density : float
    Air density (kg/m^3).
speed_of_sound : float
    Speed of sound (m/s).

Returns
-------
ndarray
    Ratio (dimensionless).)doc";

inline constexpr const char* LinearResponse_frequency_hz = R"doc(Frequencies (Hz).)doc";

inline constexpr const char* LinearResponse_wheel = R"doc(Wheel receptance (m/N).)doc";

inline constexpr const char* LinearResponse_rail = R"doc(Rail receptance (m/N).)doc";

inline constexpr const char* LinearResponse_contact = R"doc(Contact receptance 1 / k_H (m/N).)doc";

inline constexpr const char* LinearResponse_total = R"doc(Total receptance (m/N).)doc";

inline constexpr const char* LinearResponse_force = R"doc(Contact force per unit roughness (N/m).)doc";

inline constexpr const char* LinearResponse_wheel_velocity = R"doc(Wheel velocity per unit roughness (1/s).)doc";

inline constexpr const char* LinearResponse_rail_velocity = R"doc(Rail velocity per unit roughness (1/s).)doc";

inline constexpr const char* LinearResponse_wheel_modes = R"doc(The wheel's modal receptances (m/N), frequencies x modes.)doc";

inline constexpr const char* linear_response = R"doc(The linear frequency-domain model at the static load, per unit roughness.

Parameters
----------
model : ImpactModel
    The model.
f_hz : ndarray
    Frequencies (Hz).

Returns
-------
LinearResponse
    Receptances (m/N), force (N/m), velocities (1/s).)doc";

inline constexpr const char* equivalent_roughness = R"doc(The roughness spectrum that would give a run's contact-force spectrum in the linear model.

Parameters
----------
model : ImpactModel
    The model.
result : ImpactResult
    The run.
per_length : float
    Spread the event over this length (m); 0: the record's mean.
start_time : float
    Start of the analysed record (s).
accept_loss_of_contact : bool
    Accept a run that loses contact.

Returns
-------
RoughnessSpectrum
    Levels (dB re 1 um).)doc";

inline constexpr const char* SoundPower_bands = R"doc(The frequency bands.)doc";

inline constexpr const char* SoundPower_rail = R"doc(Rail sound power per band (W).)doc";

inline constexpr const char* SoundPower_wheel = R"doc(Wheel sound power per band (W).)doc";

inline constexpr const char* SoundPower_rail_db = R"doc(Rail sound power level (dB re 1e-12 W).)doc";

inline constexpr const char* SoundPower_wheel_db = R"doc(Wheel sound power level (dB re 1e-12 W).)doc";

inline constexpr const char* SoundPower_total_db = R"doc(Total sound power level (dB re 1e-12 W).)doc";

inline constexpr const char* SoundPower_rail_total_dba = R"doc(A-weighted rail total (dB(A) re 1e-12 W).)doc";

inline constexpr const char* SoundPower_wheel_total_dba = R"doc(A-weighted wheel total (dB(A) re 1e-12 W).)doc";

inline constexpr const char* SoundPower_total_dba = R"doc(A-weighted total (dB(A) re 1e-12 W).)doc";

inline constexpr const char* SoundPower_force_db = R"doc(Contact force level per band (dB re 1 N).)doc";

inline constexpr const char* SoundPower_rail_velocity_db = R"doc(Rail velocity level at the contact per band (dB re 1e-9 m/s).)doc";

inline constexpr const char* rolling_noise = R"doc(Rolling noise of a model for a roughness spectrum.

Parameters
----------
model : ImpactModel
    The model.
wavelengths : ndarray
    Band centre wavelengths (m).
levels_db : ndarray
    Roughness levels (dB re 1 um).
bands : Bands
    The frequency bands.
density : float
    Air density (kg/m^3).
speed_of_sound : float
    Speed of sound (m/s).
rail_perimeter : float
    Radiating rail perimeter (m).
wheel_radius : float
    Wheel radius (m).
tyre_width : float
    Tyre width (m).
nodal_diameters : ndarray
    Each wheel mode's nodal diameters.
rail : RailProperties
    The rail of the decay rate.
support : SupportProperties
    Its support.
theory : str
    'euler_bernoulli' or 'timoshenko'.
decay_rate_db_per_m : ndarray
    Decay rate per band (dB/m); empty: computed.
contact_filter : str or None
    'ford_thompson', 'remington' or None.
filter_a : float
    Patch semi-axis of the filter (m).

Returns
-------
SoundPower
    Sound power (W, dB re 1e-12 W).)doc";

inline constexpr const char* impact_noise = R"doc(Impact noise: sound power driven by a run's contact-force spectrum.

Parameters
----------
model : ImpactModel
    The model.
result : ImpactResult
    The run.
bands : Bands
    The frequency bands.
density : float
    Air density (kg/m^3).
speed_of_sound : float
    Speed of sound (m/s).
rail_perimeter : float
    Radiating rail perimeter (m).
wheel_radius : float
    Wheel radius (m).
tyre_width : float
    Tyre width (m).
nodal_diameters : ndarray
    Each wheel mode's nodal diameters.
rail : RailProperties
    The rail of the decay rate.
support : SupportProperties
    Its support.
theory : str
    'euler_bernoulli' or 'timoshenko'.
decay_rate_db_per_m : ndarray
    Decay rate per band (dB/m); empty: computed.
per_length : float
    Spread the event over this length (m); 0: the record's mean.
start_time : float
    Start of the analysed record (s).
accept_loss_of_contact : bool
    Accept a run that loses contact.

Returns
-------
SoundPower
    Sound power (W, dB re 1e-12 W).)doc";

inline constexpr const char* Bands_class = R"doc(Frequency bands: centres, edges and nominal centres (Hz).)doc";

inline constexpr const char* RoughnessSpectrum_class = R"doc(A one-third-octave roughness spectrum (m, dB re 1 um).)doc";

inline constexpr const char* WavelengthTable_class = R"doc(A table of levels per wavelength (m, dB) with its source.)doc";

inline constexpr const char* LinearResponse_class = R"doc(The linear frequency-domain model per unit roughness (m/N, N/m, 1/s).)doc";

inline constexpr const char* SoundPower_class = R"doc(Rail and wheel sound power per band (W, dB re 1e-12 W).)doc";

}  // namespace modalcpp_bindings::doc_acoustics
