#include "modalcpp/modal/initial_conditions.hpp"

#include <Eigen/QR>
#include <sstream>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

TransformMethod transform_method_from_string(const std::string& name) {
  if (name == "mass") return TransformMethod::mass;
  if (name == "least_squares") return TransformMethod::least_squares;
  if (name == "stiffness") return TransformMethod::stiffness;
  check::fail("method", "must be 'mass', 'least_squares' or 'stiffness', got '" + name + "'");
}

std::string to_string(TransformMethod method) {
  switch (method) {
    case TransformMethod::mass: return "mass";
    case TransformMethod::least_squares: return "least_squares";
    case TransformMethod::stiffness: return "stiffness";
  }
  return "unknown";
}

namespace {

[[noreturn]] void refuse_rigid(const Eigen::Array<bool, Eigen::Dynamic, 1>& rigid) {
  std::ostringstream s;
  s << "'stiffness' (Eq. 21) divides by omega^2 and is undefined for rigid-body modes "
       "(omega = 0 at mode index";
  for (Eigen::Index j = 0; j < rigid.size(); ++j) {
    if (rigid[j]) s << " " << j;
  }
  s << "); use method 'mass' (Eq. 25), which equals it for flexible modes";
  check::fail("method", s.str());
}

// Shared by the dense and sparse mode sets (their M and K dense or sparse).
template <class ModeSet>
Eigen::MatrixXd to_modal_impl(const ModeSet& modes, const Eigen::Ref<const Eigen::MatrixXd>& x,
                              TransformMethod method) {
  check::size("x", x.rows(), modes.dof(), "one entry per physical DOF");
  check::finite("x", x);
  const Eigen::MatrixXd& P = modes.shapes();
  switch (method) {
    case TransformMethod::mass:
      return P.transpose() * (modes.mass() * x);
    case TransformMethod::least_squares:
      return P.colPivHouseholderQr().solve(x);
    case TransformMethod::stiffness: {
      if (modes.is_rigid().any()) refuse_rigid(modes.is_rigid());
      Eigen::MatrixXd y = P.transpose() * (modes.stiffness() * x);
      y.array().colwise() /= modes.omega().array().square();
      return y;
    }
  }
  check::fail("method", "unknown transform method");
}

double sparse_weighted(const SparseMatrix& W, const Eigen::Ref<const Eigen::VectorXd>& a,
                       const Eigen::VectorXd& b) {
  check::size("x", a.size(), W.rows(), "one entry per physical DOF");
  check::finite("x", a);
  const Eigen::VectorXd d = a - b;
  return d.dot(W * d);
}

}  // namespace

Eigen::MatrixXd to_modal(const Modes& modes, const Eigen::Ref<const Eigen::MatrixXd>& x,
                         TransformMethod method) {
  return to_modal_impl(modes, x, method);
}

Eigen::MatrixXd to_modal(const SparseModes& modes, const Eigen::Ref<const Eigen::MatrixXd>& x,
                         TransformMethod method) {
  return to_modal_impl(modes, x, method);
}

double mass_distance(const SparseModes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& y) {
  check::size("y", y.size(), modes.count(), "one entry per mode");
  check::finite("y", y);
  return sparse_weighted(modes.mass(), x, modes.shapes() * y);
}

double stiffness_distance(const SparseModes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& y) {
  check::size("y", y.size(), modes.count(), "one entry per mode");
  check::finite("y", y);
  return sparse_weighted(modes.stiffness(), x, modes.shapes() * y);
}

double weighted_distance(const Eigen::Ref<const Eigen::MatrixXd>& W,
                         const Eigen::Ref<const Eigen::VectorXd>& a,
                         const Eigen::Ref<const Eigen::VectorXd>& b) {
  check::square("W", W);
  check::size("a", a.size(), W.rows(), "the size of W");
  check::size("b", b.size(), W.rows(), "the size of W");
  check::finite("W", W);
  check::finite("a", a);
  check::finite("b", b);
  const Eigen::VectorXd d = a - b;
  return d.dot(W * d);
}

double mass_distance(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& y) {
  check::size("y", y.size(), modes.count(), "one entry per mode");
  return weighted_distance(modes.mass(), x, modes.shapes() * y);
}

double stiffness_distance(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& y) {
  check::size("y", y.size(), modes.count(), "one entry per mode");
  return weighted_distance(modes.stiffness(), x, modes.shapes() * y);
}

}  // namespace modalcpp
