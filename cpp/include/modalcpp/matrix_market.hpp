#pragma once
// Matrix Market files (https://math.nist.gov/MatrixMarket/formats.html) as written by
// scipy.io.mmwrite and exported by FE codes, and named-DOF maps.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "modalcpp/sparse_modes.hpp"

namespace modalcpp {

// "%%MatrixMarket matrix coordinate real|integer|pattern general|symmetric" (and the
// dense "array" format). Symmetric storage is expanded to both triangles; duplicate
// entries are summed (the FE assembly convention). InvalidArgument naming the file and
// the line for a malformed file ("path:LINE: what was wrong").
SparseMatrix read_matrix_market(const std::string& path);
// Writes "coordinate real", symmetric (lower triangle) when `symmetric` and the matrix is
// exactly symmetric, general otherwise; 17 significant digits (round trip exact).
void write_matrix_market(const std::string& path, const SparseMatrix& matrix,
                         bool symmetric = true);

// Named DOFs: name -> DOF indices (0-based). CSV with a header line "name,dof" and one
// row per (name, index); a name may repeat (a group, e.g. the hub nodes).
using DofMap = std::map<std::string, std::vector<Eigen::Index>>;
DofMap read_dof_map_csv(const std::string& path);
void write_dof_map_csv(const std::string& path, const DofMap& dofs);

}  // namespace modalcpp
