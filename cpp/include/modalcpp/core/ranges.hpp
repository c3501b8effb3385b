#pragma once
/// @file
/// The ranges of validity of the library's physical parameters, checked at construction
/// (check::in_range): outside them InvalidArgument names the parameter, its value and the
/// range. Each range is chosen from what the model is valid for and what double precision
/// represents well, with a margin of an order of magnitude or more around the values met
/// in railway practice (sources below), so that no real wheel, track or irregularity is
/// refused while absurd inputs (a 1e-300 kg wheel, 1e6 m/s, a joint 1e16 m away) are.
///
/// Sources of the typical values: Thompson, "Railway Noise and Vibration" (Elsevier 2009:
/// wheel modes 0.3-10 kHz, modal damping 1e-5..1e-2, track parameters), Knothe & Grassie,
/// Vehicle System Dynamics 22 (1993) 209-262 (track models and parameters), Jenkins et al.,
/// Railway Engineering Journal 3 (1974) 2-16 (dipped joints: 5-30 mrad; P2 track values),
/// Johnson, "Contact Mechanics" (CUP 1985: Hertz theory), EN 13715 (wheel profiles: flange
/// height 28 mm or more), EN 13262 (wheels 330-1250 mm in diameter), the 2007 wheel-rail
/// speed record of 574.8 km/h (159.7 m/s).

namespace modalcpp {

/// An interval [lo, hi] of valid values in `unit` (open at lo, (lo, hi], when lo_open);
/// `what` says what it holds.
struct PhysicalRange {
  double lo;
  double hi;
  const char* unit;
  const char* what;
  bool lo_open = false;
};

namespace ranges {

// ---------------------------------------------------------------- wheel
/// Rigid-body mass of a wheel (kg): a laboratory-scale wheel (a few kg) to a vehicle's
/// whole share on one wheel (a few tonnes; 600 kg in the paper).
inline constexpr PhysicalRange wheel_mass{1.0, 1e5, "kg", "a wheel's rigid-body mass"};
/// Natural frequency of a flexible wheel mode (Hz): radial modes of railway wheels lie at
/// 0.3-10 kHz; the quasi-static Hertz contact is not valid far above 1e4 Hz.
inline constexpr PhysicalRange wheel_frequency{1.0, 1e5, "Hz",
                                               "a flexible wheel mode's natural frequency"};
/// Modal mass of a flexible wheel mode for a unit shape at the contact point (kg): of the
/// order of the rim mass (tens to hundreds of kg); a mode nearly nodal at the contact has
/// a large one (the bound keeps its shape 1/sqrt(m) >= 1e-6).
inline constexpr PhysicalRange wheel_modal_mass{1e-2, 1e12, "kg",
                                                "a wheel mode's modal mass at the contact"};
/// Modal damping ratio (-): 1e-5..1e-2 for wheel and 1e-3..0.5 for track modes; at most
/// critical damping.
inline constexpr PhysicalRange damping_ratio{0.0, 1.0, "", "a modal damping ratio"};
/// Mass-normalised shape of a flexible wheel mode at the contact or load point
/// (m/sqrt(kg)): |phi| <= 10, a modal mass of 1e-2 kg or more.
inline constexpr PhysicalRange wheel_shape{-10.0, 10.0, "m/sqrt(kg)",
                                           "a mass-normalised wheel mode shape"};
/// Residual (static) flexibility of the modes above a wheel's band at the contact point
/// (m/N): ~1e-11..1e-9 for a railway wheel (the Hertz spring's is ~7e-10 at 100 kN);
/// 1e-6 m/N is a spring a thousand times softer than any wheel.
inline constexpr PhysicalRange residual_flexibility{0.0, 1e-6, "m/N",
                                                    "a residual static flexibility"};
/// The same at the load point per unit load (m/N; either sign).
inline constexpr PhysicalRange load_residual_flexibility{
    -1e-6, 1e-6, "m/N", "a residual static flexibility at the load"};

// ---------------------------------------------------------------- contact
/// Hertz constant c_h of f = c_h delta^1.5 (N/m^1.5): 7e10-1.2e11 for steel wheels on
/// steel rails (0.3-0.6 m wheel radius, worn to new rail heads); 1e8 is a polymer tyre,
/// 1e13 stiffer than any pair of engineering materials (Johnson 1985).
inline constexpr PhysicalRange hertz_constant{1e8, 1e13, "N/m^1.5", "a Hertz constant"};

/// Transverse (crown) radius of a rail head (m): 0.3 m for UIC60 and 60E1, 80-13 mm at
/// the gauge corner (EN 13674-1); 100 m is a flat rail head.
inline constexpr PhysicalRange rail_head_radius{0.01, 100.0, "m", "a rail head radius"};

// ---------------------------------------------------------------- track
/// A track mass (kg): the effective rail mass (tens of kg), a half sleeper (100-400 kg),
/// a lumped track mass (~250 kg).
inline constexpr PhysicalRange track_mass{1.0, 1e5, "kg", "a track mass"};
/// A track stiffness (N/m): pads 1e7-2e9, ballast 2e7-3e8 per rail seat, lumped tracks
/// 5e7-5e8 N/m; 1e12 is stiffer than the steel rail itself under a wheel.
inline constexpr PhysicalRange track_stiffness{1e5, 1e12, "N/m", "a track stiffness"};
/// A track damping coefficient (N s/m): 1e4-3e5 for pads and ballast.
inline constexpr PhysicalRange track_damping{0.0, 1e8, "N s/m", "a track damping coefficient"};
/// Natural frequency of a track mode (Hz): from the whole track on the ballast (tens of
/// Hz) to the band's top (a few kHz; pinned-pinned ~1 kHz).
inline constexpr PhysicalRange track_frequency{0.1, 1e5, "Hz",
                                               "a track mode's natural frequency"};
/// Mass-normalised rail mode shape (w in m/sqrt(kg), theta in rad/sqrt(kg)): a rail of
/// 60 kg/m has |w| ~ 0.03 for a mode over a few metres; 1e3 is a modal mass of 1e-6 kg.
inline constexpr PhysicalRange rail_shape{-1e3, 1e3, "per sqrt(kg)",
                                          "a mass-normalised rail mode shape"};
/// Length of a rail finite element (m): 0.1 mm to 10 m.
inline constexpr PhysicalRange element_length{1e-4, 10.0, "m", "a rail element's length"};
/// Young's modulus of a rail (Pa): 2.1e11 for steel; polymers to ceramics.
inline constexpr PhysicalRange youngs_modulus{1e9, 1e12, "Pa", "a Young's modulus"};
/// Shear modulus of a rail (Pa): 8.1e10 for steel.
inline constexpr PhysicalRange shear_modulus{1e8, 1e12, "Pa", "a shear modulus"};
/// Density of a rail (kg/m^3): 7850 for steel.
inline constexpr PhysicalRange density{500.0, 2e4, "kg/m^3", "a density"};
/// Cross-section area of a rail (m^2): 7.69e-3 for UIC60, 3e-3 for light rails.
inline constexpr PhysicalRange rail_area{1e-4, 0.1, "m^2", "a rail's cross-section area"};
/// Second moment of area of a rail (m^4): 3.055e-5 for UIC60.
inline constexpr PhysicalRange second_moment{1e-8, 1e-2, "m^4",
                                             "a rail's second moment of area"};
/// Timoshenko shear coefficient kappa (-): 0.4 for a rail, 5/6 for a rectangle.
inline constexpr PhysicalRange shear_coefficient{0.01, 1.0, "", "a shear coefficient"};
/// Hysteretic loss factor (-): rails 0.01-0.02, pads 0.1-0.3, ballast ~1.
inline constexpr PhysicalRange loss_factor{0.0, 2.0, "", "a loss factor"};
/// Sleeper (support) spacing (m): 0.6-0.65 m for sleepers and slab fastenings.
inline constexpr PhysicalRange sleeper_spacing{0.1, 5.0, "m", "a support spacing"};
/// Sleeper mass per rail seat (kg): a half sleeper, 100-200 kg for concrete.
inline constexpr PhysicalRange sleeper_mass{1.0, 1e4, "kg", "a sleeper mass per rail seat"};

// ---------------------------------------------------------------- excitation
/// |position| of a rail or wheel feature, of the samples of a profile or trajectory and of
/// the wheel at the start (m): 1000 km of line. There double precision spaces positions
/// 1.2e-10 m apart, so every feature keeps its shape (features are evaluated relative to
/// their own position) and a run's x = start + V t resolves it; at 1e16 m the spacing is
/// 2 m and a joint vanishes between two representable positions.
inline constexpr PhysicalRange position{-1e6, 1e6, "m", "a position along the rail"};
/// Wheel (rolling) radius (m): railway wheels are 330-1250 mm in diameter (EN 13262),
/// steam-era driving wheels up to ~2.3 m; 50 mm is a 1:10 scale roller rig.
inline constexpr PhysicalRange wheel_radius{0.05, 2.0, "m", "a wheel radius"};
/// Total dip angle of a dipped joint (rad): 5-30 mrad are studied (Jenkins et al. 1974);
/// the dip's small-slope shape is not valid far beyond 0.1 rad.
inline constexpr PhysicalRange dip_angle{0.0, 0.1, "rad", "a dipped joint's total angle"};
/// Half-length of a dipped joint (m): the rail ends are bent over 0.2-1 m each side.
inline constexpr PhysicalRange dip_half_length{0.01, 10.0, "m",
                                               "a dipped joint's half-length"};
/// |height| of a step in the rail surface (m): misaligned joints step by up to a few mm;
/// a step beyond the flange height (28 mm and more, EN 13715) derails, it does not impact.
inline constexpr PhysicalRange step_height{-0.03, 0.03, "m", "a step's height"};
/// Width of an open rail gap and chord length of a wheel flat (m): from 0.1 mm to the
/// wheel radius R (the upper bound is R, checked with the radius). Joint gaps are 5-20 mm,
/// crossings' flangeways ~50 mm; flats over ~60-100 mm take a wheel out of service. At
/// l = R the wheel drops R (1 - cos 30 deg) = 0.13 R; the chord of a flat can never reach
/// the diameter.
inline constexpr double kMinFeatureLength = 1e-4;
/// |amplitude| of harmonic roughness (m): roughness is um to mm, track geometry up to
/// ~20 mm.
inline constexpr PhysicalRange harmonic_amplitude{-0.1, 0.1, "m", "a harmonic amplitude"};
/// Wavelength of harmonic roughness (m): rail roughness is 1 mm (the contact patch filters
/// shorter) to 10 km; shorter wavelengths serve a time-harmonic excitation V / f at a
/// crawling speed, down to 1e-12 m (the wavenumber stays far from overflow).
inline constexpr PhysicalRange wavelength{1e-12, 1e4, "m", "a wavelength"};
/// |phase| of harmonic roughness (rad): any angle, up to a thousand radians (beyond, the
/// phase would swamp the wave's own argument in double precision).
inline constexpr PhysicalRange phase{-1e3, 1e3, "rad", "a phase"};
/// |height| of a rail profile sample (m): irregularities of the rail surface are um to
/// tens of mm; a metre off the level is no rail surface (a 1000 m spike was accepted).
inline constexpr PhysicalRange profile_height{-1.0, 1.0, "m", "a rail surface height"};
/// |value| of a wheel-centre trajectory sample r (m): within 10 m of the level (five
/// diameters of the largest wheel); beyond, it is no irregularity under a wheel.
inline constexpr PhysicalRange trajectory_value{-10.0, 10.0, "m",
                                                "a wheel-centre trajectory value"};

// ---------------------------------------------------------------- acoustics
/// Density of the air a rail and a wheel radiate into (kg/m^3): 1.204 at 20 C and sea
/// level; 0.1 is the air at 15 km, 10 a dense gas.
inline constexpr PhysicalRange air_density{0.1, 10.0, "kg/m^3", "an air density"};
/// Speed of sound in air (m/s): 343.2 at 20 C (331 at 0 C, 386 at 100 C).
inline constexpr PhysicalRange speed_of_sound{100.0, 2000.0, "m/s", "a speed of sound"};
/// A radiating perimeter, tyre width or wheel radius in the radiation models (m): the
/// rail's perimeter is 0.68 m (UIC60), a tyre 0.135 m wide.
inline constexpr PhysicalRange radiator_size{1e-3, 10.0, "m", "a radiator's size"};
/// A frequency of the acoustic models (Hz): the audible range is 20 Hz-20 kHz; 1 MHz is
/// ultrasound far beyond any rolling or impact noise.
inline constexpr PhysicalRange acoustic_frequency{0.0, 1e6, "Hz", "an acoustic frequency",
                                                  true};
/// Helmholtz number kr of the cylinder model (-): beyond 1e6 the Bessel functions lose
/// their digits, where the efficiency is 1 within about (n / kr)^2 <= 4e-9 (n <= 60).
inline constexpr PhysicalRange helmholtz_number{0.0, 1e6, "", "a Helmholtz number kr", true};

// ---------------------------------------------------------------- impact
/// Static wheel load W (N): 20-250 kN on railway wheels (heavy haul 245 kN); 1 N is a
/// laboratory drop test.
inline constexpr PhysicalRange wheel_load{1.0, 1e6, "N", "a static wheel load"};
/// Rolling speed (m/s): up to the 2007 wheel-rail record of 159.7 m/s (574.8 km/h), with
/// margin; any positive speed below (a quasi-static roll at 1 nm/s is a valid limit).
inline constexpr PhysicalRange speed{0.0, 200.0, "m/s", "a rolling speed", true};

}  // namespace ranges
}  // namespace modalcpp
