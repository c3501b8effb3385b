#include "modalcpp/core/examples.hpp"

#include "modalcpp/core/validation.hpp"

namespace modalcpp::examples {

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> spring_chain(const Eigen::VectorXd& masses,
                                                         const Eigen::VectorXd& springs) {
  const Eigen::Index n = masses.size();
  if (n == 0) check::fail("masses", "must not be empty");
  for (Eigen::Index i = 0; i < n; ++i) check::positive("masses", masses[i]);
  if (springs.size() != n && springs.size() != n + 1) {
    check::fail("springs", "must have n (right end free) or n + 1 (both ends fixed) entries "
                           "for n = " + std::to_string(n) + " masses");
  }
  check::non_negative("springs", springs);
  Eigen::MatrixXd M = masses.asDiagonal();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  K(0, 0) += springs[0];
  for (Eigen::Index i = 1; i < n; ++i) {
    const double k = springs[i];
    K(i - 1, i - 1) += k;
    K(i, i) += k;
    K(i - 1, i) -= k;
    K(i, i - 1) -= k;
  }
  if (springs.size() == n + 1) K(n - 1, n - 1) += springs[n];
  return {M, K};
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> three_dof() {
  return spring_chain(Eigen::Vector3d(1.0, 2.0, 1.0), Eigen::Vector4d(1.0, 2.0, 2.0, 1.0));
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> free_free_pair(double m1, double m2, double k) {
  check::positive("k", k);
  Eigen::VectorXd springs(2);
  springs << 0.0, k;
  // spring_chain's first spring is to the wall; zero makes the pair free-free.
  return spring_chain(Eigen::Vector2d(m1, m2), springs);
}

}  // namespace modalcpp::examples
