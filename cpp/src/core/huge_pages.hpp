#pragma once
// Internal: large fresh matrices backed by transparent huge pages where the kernel offers
// them on request (Linux, transparent_hugepage = madvise, Debian's default), as numpy does
// for its arrays: an 80 MB result otherwise costs 20 000 page faults, as much time as the
// BLAS product that fills it.
#include <Eigen/Core>

namespace modalcpp::detail {

// An uninitialised rows x cols matrix; advised to use huge pages when it is large (>= 4 MB).
Eigen::MatrixXd fresh_matrix(Eigen::Index rows, Eigen::Index cols);

}  // namespace modalcpp::detail
