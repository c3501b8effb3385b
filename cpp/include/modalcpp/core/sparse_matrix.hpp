#pragma once
// The sparse matrix type of modalcpp's large-model paths (FE mass and stiffness matrices).
#include <Eigen/SparseCore>

namespace modalcpp {

// Column-major, int indices: what scipy.sparse.csc_matrix maps to.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

}  // namespace modalcpp
