// Solves the modes of the paper's 3-dof system with the installed modalcpp and prints
// them, then the first-mode approximation of Example 1 at a few times.
#include <cmath>
#include <cstdio>
#include <modalcpp/modalcpp.hpp>

int main() {
  const auto [M, K] = modalcpp::examples::three_dof();
  const modalcpp::Modes modes = modalcpp::solve_modes(M, K);
  std::printf("modalcpp %s: %ld modes of the 3-dof chain\n", modalcpp::version(),
              static_cast<long>(modes.count()));
  for (Eigen::Index j = 0; j < modes.count(); ++j) {
    const Eigen::VectorXd p = modes.shapes().col(j);
    std::printf("  omega_%ld = %.6f rad/s   shape = [% .6f % .6f % .6f]\n",
                static_cast<long>(j + 1), modes.omega()[j], p[0], p[1], p[2]);
  }
  const double orthonormality =
      (modes.shapes().transpose() * M * modes.shapes() - Eigen::MatrixXd::Identity(3, 3))
          .cwiseAbs()
          .maxCoeff();
  std::printf("  max |P^T M P - I| = %.2e\n", orthonormality);

  // Example 1 with the first mode only: Ydot0 = P^T M Xdot0 (Eq. 12).
  modalcpp::ModeSelection first;
  first.count = 1;
  const modalcpp::Modes one = modalcpp::solve_modes(M, K, first);
  Eigen::VectorXd t(4);
  t << 0.0, 1.0, 2.0, 5.0;
  const modalcpp::History h = modalcpp::free_response(
      one, t, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::VectorXd::Zero(1));
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    std::printf("  t = %.1f s: x = [% .5f % .5f % .5f] m (1 mode)\n", t[k],
                h.displacement(0, k), h.displacement(1, k), h.displacement(2, k));
  }
  const bool ok = std::abs(modes.omega()[0] - 0.66) < 5e-3 && orthonormality < 1e-12;
  return ok ? 0 : 1;
}
