// Docstrings of the contact bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_contact {

inline constexpr const char* HertzContact_init = R"doc(The Hertz spring f = c_h delta^1.5 (paper Eq. 29), or a copy of ``other``.

Parameters
----------
c_h : float
    Hertz constant (N/m^1.5), > 0.
other : HertzContact
    The contact to copy.)doc";

inline constexpr const char* HertzContact_c_h = R"doc(The Hertz constant (N/m^1.5).)doc";

inline constexpr const char* HertzContact_force_array = R"doc(Contact forces at compressions delta: 0 for delta <= 0.

Parameters
----------
delta : ndarray
    Compressions (m).

Returns
-------
ndarray
    Forces (N).)doc";

inline constexpr const char* HertzContact_stiffness_array = R"doc(Tangent stiffnesses 1.5 c_h sqrt(delta).

Parameters
----------
delta : ndarray
    Compressions (m).

Returns
-------
ndarray
    Stiffnesses (N/m).)doc";

inline constexpr const char* HertzContact_series_force_scalar = R"doc(The Hertz spring in series with a flexibility c: f solving f = c_h (u - c f)^1.5, and delta = u - c f.

Parameters
----------
u : float
    Free compression (m).
c : float
    Series flexibility (m/N), >= 0.

Returns
-------
tuple
    (f in N, delta in m).)doc";

inline constexpr const char* HertzContact_series_stiffness_scalar = R"doc(df/du of the series spring: k / (1 + k c).

Parameters
----------
delta : float
    Hertz compression (m).
c : float
    Series flexibility (m/N).

Returns
-------
float
    Stiffness (N/m).)doc";

inline constexpr const char* HertzContact_static_compression = R"doc(The static compression (W / c_h)^(2/3).

Parameters
----------
load : float
    Static load W (N).

Returns
-------
float
    Compression (m).)doc";

inline constexpr const char* HertzContact_linear_stiffness = R"doc(The linearised stiffness 1.5 c_h^(2/3) W^(1/3).

Parameters
----------
load : float
    Static load W (N).

Returns
-------
float
    Stiffness (N/m).)doc";

inline constexpr const char* HertzPatch_a = R"doc(Semi-axis of the contact ellipse along the rail (m).)doc";

inline constexpr const char* HertzPatch_b = R"doc(Semi-axis of the contact ellipse across the rail (m).)doc";

inline constexpr const char* HertzPatch_approach = R"doc(The mutual approach of the bodies (m).)doc";

inline constexpr const char* HertzPatch_max_pressure = R"doc(The peak contact pressure (Pa).)doc";

inline constexpr const char* HertzPatch_c_h = R"doc(The Hertz constant of the patch (N/m^1.5).)doc";

inline constexpr const char* hertz_patch = R"doc(The Hertzian contact ellipse of a wheel on a rail (K.L. Johnson, Contact Mechanics, 1985, ch. 4).

Parameters
----------
wheel_radius : float
    Wheel rolling radius (m).
rail_radius : float
    Rail-head transverse radius (m).
load : float
    Normal load (N).
youngs_modulus : float
    Young's modulus (Pa).
poisson_ratio : float
    Poisson's ratio (dimensionless).
wheel_transverse_radius : float
    Wheel transverse radius (m); infinite for a cylinder.

Returns
-------
HertzPatch
    Semi-axes (m), approach (m), peak pressure (Pa), c_h (N/m^1.5).)doc";

inline constexpr const char* HertzContact_class = R"doc(The Hertzian contact spring f = c_h delta^1.5 (paper Eq. 29; C++ object).)doc";

inline constexpr const char* HertzPatch_class = R"doc(A Hertzian contact ellipse: semi-axes a, b (m), approach (m), peak pressure (Pa), c_h (N/m^1.5).)doc";

}  // namespace modalcpp_bindings::doc_contact
