// Eigen's partial-pivoting LU as a CVODE dense linear solver (see cvode_dense_lu.hpp).
#include "integrate/cvode_dense_lu.hpp"

#include <Eigen/LU>
#include <cmath>
#include <new>  // std::bad_alloc
#include <sunmatrix/sunmatrix_dense.h>

#include "integrate/sundials_compat.hpp"

namespace modalcpp::detail {
namespace {

struct EigenLu {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd rhs;  // for x and b sharing their storage
  explicit EigenLu(Eigen::Index n) : lu(n), rhs(n) {}
};

EigenLu* content(SUNLinearSolver S) { return static_cast<EigenLu*>(S->content); }

SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int setup(SUNLinearSolver S, SUNMatrix A) {
  const Eigen::Index n = static_cast<Eigen::Index>(SM_ROWS_D(A));
  EigenLu& c = *content(S);
  c.lu.compute(Eigen::Map<const Eigen::MatrixXd>(SM_DATA_D(A), n, n));  // column-major
  // A zero or non-finite pivot: singular (or overflowed) Newton matrix. Recoverable, as
  // SUNDIALS' own dense solver reports it: CVODE retries with a smaller step.
  const auto& u = c.lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(std::abs(u[i]) > 0.0) || !std::isfinite(u[i])) return sundials::ls_fail_recoverable;
  return sundials::ls_success;
}

int solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype) {
  const Eigen::Index n = static_cast<Eigen::Index>(SM_ROWS_D(A));
  EigenLu& c = *content(S);
  Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), n);
  const Eigen::Map<const Eigen::VectorXd> bv(N_VGetArrayPointer(b), n);
  if (xv.data() == bv.data()) {
    c.rhs = bv;
    xv = c.lu.solve(c.rhs);
  } else {
    xv = c.lu.solve(bv);
  }
  return sundials::ls_success;
}

int free_solver(SUNLinearSolver S) {
  if (!S) return sundials::ls_success;
  delete content(S);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return sundials::ls_success;
}

}  // namespace

SUNLinearSolver make_eigen_dense_solver(SUNContext ctx, long n) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  try {
    S->content = new EigenLu(static_cast<Eigen::Index>(n));
  } catch (const std::bad_alloc&) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  S->ops->gettype = type;
  S->ops->getid = id;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->free = free_solver;
  return S;
}

}  // namespace modalcpp::detail
