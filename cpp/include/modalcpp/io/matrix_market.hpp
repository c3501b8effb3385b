#pragma once
// Matrix Market files (https://math.nist.gov/MatrixMarket/formats.html) as written by
// scipy.io.mmwrite and exported by FE codes.
#include <string>

#include "modalcpp/core/sparse_matrix.hpp"

namespace modalcpp {

/// "%%MatrixMarket matrix coordinate real|integer|pattern general|symmetric" (and the
/// dense "array" format). Symmetric storage is expanded to both triangles; duplicate
/// entries are summed (the FE assembly convention). InvalidArgument naming the file and
/// the line for a malformed file ("path:LINE: what was wrong").
SparseMatrix read_matrix_market(const std::string& path);
/// Writes "coordinate real", symmetric (lower triangle) when `symmetric` and the matrix is
/// exactly symmetric, general otherwise; 17 significant digits (round trip exact).
void write_matrix_market(const std::string& path, const SparseMatrix& matrix,
                         bool symmetric = true);

}  // namespace modalcpp
