// Docstrings of the core bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_core {

inline constexpr const char* spring_chain = R"doc(Mass and stiffness matrices of a fixed-free chain of masses and springs.

Parameters
----------
masses : ndarray
    Masses (kg).
springs : ndarray
    Spring stiffnesses (N/m).

Returns
-------
tuple
    (M in kg, K in N/m).)doc";

inline constexpr const char* three_dof = R"doc(The paper's 3-DOF example: (M in kg, K in N/m).)doc";

inline constexpr const char* free_free_pair = R"doc(Two free masses joined by a spring.

Parameters
----------
m1 : float
    Mass (kg).
m2 : float
    Mass (kg).
k : float
    Stiffness (N/m).

Returns
-------
tuple
    (M in kg, K in N/m).)doc";

inline constexpr const char* SolverError_class = R"doc(An integration or eigensolver failure (a RuntimeError).

Attributes
----------
flag : str
    The solver's flag (e.g. a CVODE flag name, or "RK4_DIVERGED").
time : float
    The time reached (s).)doc";

}  // namespace modalcpp_bindings::doc_core
