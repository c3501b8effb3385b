#pragma once
// Physical -> modal initial conditions with a (possibly truncated) mode set, and the
// distances the paper minimises.
#include <Eigen/Core>
#include <string>

#include "modalcpp/modal/modes.hpp"
#include "modalcpp/modal/sparse_modes.hpp"

namespace modalcpp {

/// The initial-condition transforms: mass (the paper's P^T M x), least squares, stiffness.
enum class TransformMethod {
  mass,           // y = P^T M x (paper Eq. 12 and 25): minimises the M- and K-weighted distances
  least_squares,  // y = (P^T P)^-1 P^T x: unweighted fit (Code_Aster's PROJ_VECT_BASE)
  stiffness,      // y = [omega^2]^-1 P^T K x (paper Eq. 21); undefined for rigid modes
};

TransformMethod transform_method_from_string(const std::string& name);  ///< "mass", ...
/// The transform's name.
std::string to_string(TransformMethod method);

/// x: (n) or (n, k) physical vectors (displacements or velocities); returns (m) or (m, k).
Eigen::MatrixXd to_modal(const Modes& modes, const Eigen::Ref<const Eigen::MatrixXd>& x,
                         TransformMethod method = TransformMethod::mass);

/// (a - b)^T W (a - b) for a square W (e.g. M: paper Eq. 10, or K: Eq. 19).
double weighted_distance(const Eigen::Ref<const Eigen::MatrixXd>& W,
                         const Eigen::Ref<const Eigen::VectorXd>& a,
                         const Eigen::Ref<const Eigen::VectorXd>& b);

/// The distance between x and its modal representation P y, weighted by M or K.
double mass_distance(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& y);
/// The K-weighted distance between x (m) and P y.
double stiffness_distance(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& y);

/// The same for a band of modes of a sparse model (M, K sparse; P dense (n, m)):
/// mass: P^T (M x); least_squares: (P^T P)^-1 P^T x; stiffness: omega^-2 P^T K x (refused
/// when the band holds rigid modes).
Eigen::MatrixXd to_modal(const SparseModes& modes, const Eigen::Ref<const Eigen::MatrixXd>& x,
                         TransformMethod method = TransformMethod::mass);
/// The M-weighted distance between x (m) and P y for sparse modes.
double mass_distance(const SparseModes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& y);
/// The K-weighted distance between x (m) and P y for sparse modes.
double stiffness_distance(const SparseModes& modes, const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& y);

}  // namespace modalcpp
