// Reads an FE model from Matrix Market files with the installed modalcpp, solves its band
// of modes up to 5 kHz by shift-invert Lanczos (checked by a Sturm count), builds a modal
// wheel loaded at the hub and checks that the quiet start holds the load on a level rail.
//   fe_wheel_band_modes DIR   (DIR holds mass.mtx, stiffness.mtx and dofs.csv with the
//                              named DOFs "contact" and "hub")
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <modalcpp/modalcpp.hpp>

int main(int argc, char** argv) try {
  const std::string dir = argc > 1 ? argv[1] : "examples/models/disc_wheel";
  const modalcpp::SparseMatrix M = modalcpp::read_matrix_market(dir + "/mass.mtx");
  const modalcpp::SparseMatrix K = modalcpp::read_matrix_market(dir + "/stiffness.mtx");
  const modalcpp::DofMap dofs = modalcpp::read_dof_map_csv(dir + "/dofs.csv");
  std::printf("modalcpp %s: %ld DOFs, %ld stored entries in K\n", modalcpp::version(),
              static_cast<long>(K.rows()), static_cast<long>(K.nonZeros()));

  const double two_pi = 6.283185307179586;
  modalcpp::SparseModeOptions band;
  band.max_omega = two_pi * 5000.0;
  const modalcpp::SparseModes modes = modalcpp::solve_band_modes(M, K, band);
  const modalcpp::SparseSolveReport& r = modes.report();
  std::printf("%ld modes up to 5 kHz (Sturm count %ld, %d attempt(s)); max residual %.1e,"
              " max |P^T M P - I| %.1e\n",
              static_cast<long>(modes.count()), static_cast<long>(r.sturm_count), r.attempts,
              r.max_residual, r.max_orthogonality_error);
  for (Eigen::Index k = 0; k < modes.count(); ++k)
    std::printf("  mode %2ld  %9.2f Hz%s\n", static_cast<long>(k), modes.frequency_hz()[k],
                modes.is_rigid()[k] ? "  (rigid)" : "");

  // Contact and load (the hub DOFs share the axle load equally) shapes.
  const Eigen::Index contact = dofs.at("contact").at(0);
  const std::vector<Eigen::Index>& hub = dofs.at("hub");
  Eigen::VectorXd psi = Eigen::VectorXd::Zero(modes.count());
  for (Eigen::Index d : hub) psi += modes.shapes().row(d).transpose() / double(hub.size());
  const Eigen::VectorXd phi = modes.shapes().row(contact).transpose();
  const Eigen::VectorXd zeta = Eigen::VectorXd::Constant(modes.count(), 1e-3);
  const modalcpp::ModalWheel wheel = modalcpp::ModalWheel::from_modes(modes.omega(), phi, zeta, psi);

  const modalcpp::ImpactModel model(wheel, modalcpp::TwoLayerTrack::uic60_medium(),
                                    modalcpp::HertzContact(), modalcpp::Excitation(), 1e5,
                                    120.0 / 3.6);
  modalcpp::Rk4Options o;
  o.dt = 2e-6;
  const modalcpp::ImpactResult quiet = model.simulate_rk4(0.01, o);
  o.initial_condition = modalcpp::InitialCondition::rigid_only;
  const modalcpp::ImpactResult rigid = model.simulate_rk4(0.01, o);
  const double dq = (quiet.contact_force.array() - 1e5).abs().maxCoeff();
  const double dr = (rigid.contact_force.array() - 1e5).abs().maxCoeff();
  std::printf("level rail, 10 ms: max |f_c - W| = %.3g N (quiet start, P^T M of the static"
              " deformation), %.3g N (rigid mode only)\n", dq, dr);
  const bool ok = modes.count() == r.sturm_count && r.max_orthogonality_error < 1e-8 &&
                  dq < 1e-3 * 1e5 && dr > dq;
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "fe_wheel_band_modes: %s\n", e.what());
  return 2;
}
