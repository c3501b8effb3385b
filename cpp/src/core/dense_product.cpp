#include "core/dense_product.hpp"

#include "core/huge_pages.hpp"
#include "core/lapack.hpp"
#include "modalcpp/core/errors.hpp"

namespace modalcpp::detail {

Eigen::MatrixXd product(const Eigen::Ref<const Eigen::MatrixXd>& a,
                        const Eigen::Ref<const Eigen::MatrixXd>& b, bool transpose_a) {
  const Eigen::Index rows = transpose_a ? a.cols() : a.rows();
  const Eigen::Index inner = transpose_a ? a.rows() : a.cols();
  if (inner != b.rows()) throw InvalidArgument("product: inner dimensions disagree");
  Eigen::MatrixXd c = fresh_matrix(rows, b.cols());
#if defined(MODALCPP_HAVE_LAPACK)
  if (rows > 0 && b.cols() > 0 && inner > 0) {
    const int m = static_cast<int>(rows), n = static_cast<int>(b.cols()),
              k = static_cast<int>(inner);
    const int lda = static_cast<int>(a.outerStride()), ldb = static_cast<int>(b.outerStride());
    const double one = 1.0, zero = 0.0;
    dgemm_(transpose_a ? "T" : "N", "N", &m, &n, &k, &one, a.data(), &lda, b.data(), &ldb, &zero,
           c.data(), &m, 1, 1);
    return c;
  }
#endif
  if (transpose_a) {
    c.noalias() = a.transpose() * b;
  } else {
    c.noalias() = a * b;
  }
  return c;
}

}  // namespace modalcpp::detail
