#pragma once
// Internal: one shift-invert Lanczos run of the sparse band-mode solver: the thick-restart
// block Lanczos (thick_restart_lanczos.hpp) on OP = (K - sigma M)^-1 M in the M-inner
// product, its solves by the factor of K - sigma M (shifted_factor.hpp), deflated against
// the modes already found. The Ritz values theta = 1 / (lambda - sigma) of largest
// magnitude are the lambda (rad^2/s^2) nearest to sigma.
#include <Eigen/Core>

#include "modal/shift_invert_lanczos.hpp"
#include "modal/shifted_factor.hpp"

namespace modalcpp::detail {

// The nev eigenpairs nearest to factor.sigma() (lambda ascending, M-orthonormal vectors,
// M-orthogonal to the M-orthonormal columns of `deflate`) from a basis of ncv vectors and
// the Krylov space of `start` (block Lanczos with `block` vectors per step: the others
// seeded); only converged pairs are returned, and `note` says what the run did.
LanczosResult run_lanczos(const ShiftedFactor& factor, const SparseMatrix& M,
                          const Eigen::MatrixXd& deflate, Eigen::Index nev, Eigen::Index ncv,
                          const Eigen::VectorXd& start, int max_restarts, double tolerance,
                          Eigen::Index block, std::uint64_t seed);

}  // namespace modalcpp::detail
