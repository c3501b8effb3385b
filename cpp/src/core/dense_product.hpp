#pragma once
// Internal: dense matrix products for the modal superposition, through BLAS dgemm when the
// build has it (MODALCPP_USE_LAPACK), else Eigen's product. Both give the same result to
// round-off (cpp/tests/modal/test_modal_response.cpp checks one against the other).
#include <Eigen/Core>

namespace modalcpp::detail {

// a * b, or a^T * b with transpose_a.
Eigen::MatrixXd product(const Eigen::Ref<const Eigen::MatrixXd>& a,
                        const Eigen::Ref<const Eigen::MatrixXd>& b, bool transpose_a = false);

}  // namespace modalcpp::detail
