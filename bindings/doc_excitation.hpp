// Docstrings of the excitation bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_excitation {

inline constexpr const char* Excitation_init = R"doc(A level rail (r = 0), or a copy of ``other``.

Parameters
----------
other : Excitation
    The excitation to copy.)doc";

inline constexpr const char* Excitation_from_trajectory = R"doc(A trajectory r(x) given by samples, held at its end values.

Parameters
----------
x : ndarray
    Increasing rolling distances (m).
r : ndarray
    Trajectory (m).
interpolation : str
    'linear' or 'cubic'.
kink_tolerance : float
    Slope change (rad) that makes a sample a breakpoint.)doc";

inline constexpr const char* Excitation_from_rail_profile = R"doc(The trajectory of a rigid wheel over a rail surface z(x): the upper envelope of circles.

Parameters
----------
x : ndarray
    Increasing positions (m).
z : ndarray
    Rail surface (m, positive up).
wheel_radius : float
    Wheel radius (m).)doc";

inline constexpr const char* Excitation_harmonic = R"doc(Smooth roughness r = amplitude sin(2 pi x / wavelength + phase).

Parameters
----------
amplitude : float
    Amplitude (m).
wavelength : float
    Wavelength (m).
phase : float
    Phase (rad).)doc";

inline constexpr const char* Excitation_dipped_joint = R"doc(A dipped rail joint (parabolic or straight rail ends).

Parameters
----------
total_angle : float
    Total dip angle (rad).
half_length : float
    Length of each bent end (m).
position : float
    Joint position (m).
shape : str
    'parabolic' or 'straight'.
wheel_radius : float
    Wheel radius (m).)doc";

inline constexpr const char* Excitation_dipped_joint_surface = R"doc(The rail surface z(x) of a dipped joint.

Parameters
----------
total_angle : float
    Total dip angle (rad).
half_length : float
    Length of each bent end (m).
position : float
    Joint position (m).
shape : str
    'parabolic' or 'straight'.
x : ndarray
    Positions (m).

Returns
-------
ndarray
    z (m, positive up).)doc";

inline constexpr const char* Excitation_step_joint = R"doc(A step of the rail surface.

Parameters
----------
height : float
    Step height (m), > 0 up.
position : float
    Step position (m).
wheel_radius : float
    Wheel radius (m).)doc";

inline constexpr const char* Excitation_gap_joint = R"doc(An open gap, too deep to touch.

Parameters
----------
width : float
    Gap width (m).
position : float
    Gap centre (m).
wheel_radius : float
    Wheel radius (m).)doc";

inline constexpr const char* Excitation_wheel_flat = R"doc(A wheel flat, new (chord) or rounded, once or once per revolution.

Parameters
----------
length : float
    Chord length (m).
position : float
    Rolling distance where it meets the rail (m).
rounded : bool
    A worn flat.
wheel_radius : float
    Wheel radius (m).
repeat : bool
    Once per wheel revolution.)doc";

inline constexpr const char* Excitation_r_array = R"doc(The trajectory r at rolling distances x.

Parameters
----------
x : ndarray
    Rolling distances (m).

Returns
-------
ndarray
    r (m).)doc";

inline constexpr const char* Excitation_slope_array = R"doc(The slope dr/dx at rolling distances x.

Parameters
----------
x : ndarray
    Rolling distances (m).

Returns
-------
ndarray
    Slope (dimensionless).)doc";

inline constexpr const char* Excitation_breakpoints_all = R"doc(Sorted positions of kinks and jumps (m).)doc";

inline constexpr const char* Excitation_breakpoints_between = R"doc(Breakpoints with every occurrence of periodic terms in [x_min, x_max].

Parameters
----------
x_min : float
    Rolling distance (m).
x_max : float
    Rolling distance (m).

Returns
-------
list of float
    Positions (m).)doc";

inline constexpr const char* Excitation_is_level = R"doc(Whether the excitation is a level rail (r = 0 everywhere).)doc";

inline constexpr const char* roughness_profile = R"doc(A random rail surface with a given one-third-octave spectrum (random-phase sum, seeded).

Parameters
----------
wavelengths : ndarray
    Band centre wavelengths (m).
levels_db : ndarray
    Band levels (dB re 1 um).
length : float
    Profile length (m).
dx : float
    Sample spacing (m).
seed : int
    Random seed.

Returns
-------
tuple
    (x in m, z in m).)doc";

inline constexpr const char* Excitation_class = R"doc(The wheel-centre trajectory r(x) (m) with its slope and breakpoints (C++ object).)doc";

}  // namespace modalcpp_bindings::doc_excitation
