// Docstrings of the io bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_io {

inline constexpr const char* read_matrix_market = R"doc(Read a real sparse matrix from a Matrix Market file.

Parameters
----------
path : str
    File path.

Returns
-------
scipy.sparse matrix
    The matrix.)doc";

inline constexpr const char* write_matrix_market = R"doc(Write a sparse matrix to a Matrix Market file.

Parameters
----------
path : str
    File path.
matrix : sparse matrix
    The matrix.
symmetric : bool
    Write the lower triangle of a symmetric matrix.)doc";

inline constexpr const char* read_dof_map_csv = R"doc(Read a DOF map (name, index) from a CSV file.

Parameters
----------
path : str
    File path.

Returns
-------
dict
    Names to indices.)doc";

inline constexpr const char* write_dof_map_csv = R"doc(Write a DOF map (name, index) to a CSV file.

Parameters
----------
path : str
    File path.
dofs : dict
    Names to indices.)doc";

}  // namespace modalcpp_bindings::doc_io
