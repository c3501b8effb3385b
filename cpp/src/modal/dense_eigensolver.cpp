#include "modal/dense_eigensolver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/huge_pages.hpp"
#include "core/lapack.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::detail {

void throw_mass_not_positive_definite() {
  check::fail("M", "must be positive definite (its Cholesky factorisation failed); "
                   "check for zero or negative masses");
}

DenseSpectrum eigen_full_spectrum(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K) {
  // Eigen's generalized solver does not report a failed Cholesky factorisation of M.
  if (Eigen::LLT<Eigen::MatrixXd>(M).info() != Eigen::Success) throw_mass_not_positive_definite();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M,
                                                                   Eigen::ComputeEigenvectors);
  if (solver.info() != Eigen::Success) {
    throw SolverError("solve_modes: the generalized eigen-solver did not converge",
                      "EIGEN_NO_CONVERGENCE");
  }
  DenseSpectrum s;
  s.lambda = solver.eigenvalues();
  s.vectors = solver.eigenvectors();
  s.lowest = s.lambda[0];
  s.largest = s.lambda[s.lambda.size() - 1];
  s.solver = "eigen";
  return s;
}

#if defined(MODALCPP_HAVE_LAPACK)

namespace {

[[noreturn]] void lapack_failure(const char* routine, int info) {
  throw SolverError(std::string("solve_modes: LAPACK ") + routine + " failed (info = " +
                        std::to_string(info) + ")",
                    "LAPACK_NO_CONVERGENCE");
}

// Eigenvalues il..iu (1-based) of the tridiagonal (d, e) by bisection, or those in
// (vl, vu] with range 'V'; ordered by split block, as dstein wants.
struct Bisection {
  std::vector<double> w;
  std::vector<int> iblock, isplit;
  int found = 0;
};

Bisection bisect(char range, int n, const double* d, const double* e, double vl, double vu,
                 int il, int iu) {
  // The most accurate setting (as dsyevx with ABSTOL = 2 * DLAMCH('S')).
  const double abstol = 2.0 * DBL_MIN;
  Bisection b;
  b.w.resize(static_cast<std::size_t>(n));
  b.iblock.resize(static_cast<std::size_t>(n));
  b.isplit.resize(static_cast<std::size_t>(n));
  std::vector<double> work(4 * static_cast<std::size_t>(n));
  std::vector<int> iwork(3 * static_cast<std::size_t>(n));
  int nsplit = 0, info = 0;
  const char order = 'B';
  dstebz_(&range, &order, &n, &vl, &vu, &il, &iu, &abstol, d, e, &b.found, &nsplit, b.w.data(),
          b.iblock.data(), b.isplit.data(), work.data(), iwork.data(), &info, 1, 1);
  if (info != 0) lapack_failure("dstebz", info);
  return b;
}

int as_int(Eigen::Index n) { return static_cast<int>(n); }

}  // namespace

// dsygvd's workspace is 1 + 6n + 2n^2 doubles, counted in a 32-bit INTEGER.
constexpr Eigen::Index lapack_max_dof = 32000;

bool lapack_available(Eigen::Index n) { return n >= 1 && n <= lapack_max_dof; }

std::string lapack_unavailable_reason(Eigen::Index n) {
  return "LAPACK's 32-bit workspace sizes hold at most " + std::to_string(lapack_max_dof) +
         " DOFs, got " + std::to_string(n) + "; use DenseSolver::automatic or eigen";
}

DenseSpectrum lapack_full_spectrum(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K) {
  const int n = as_int(M.rows());
  // Overwritten: A by the vectors, B by the Cholesky factor of M.
  Eigen::MatrixXd A = fresh_matrix(n, n), B = fresh_matrix(n, n);
  A = K;
  B = M;
  Eigen::VectorXd w(n);
  const int itype = 1;
  int info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0.0;
  dsygvd_(&itype, "V", "L", &n, A.data(), &n, B.data(), &n, w.data(), &work_query, &lwork,
          &iwork_query, &liwork, &info, 1, 1);
  if (info != 0) lapack_failure("dsygvd (workspace query)", info);
  lwork = static_cast<int>(work_query);
  liwork = iwork_query;
  Eigen::MatrixXd work = fresh_matrix(lwork, 1);  // 2 n^2 doubles: as large as A
  std::vector<int> iwork(static_cast<std::size_t>(liwork));
  dsygvd_(&itype, "V", "L", &n, A.data(), &n, B.data(), &n, w.data(), work.data(), &lwork,
          iwork.data(), &liwork, &info, 1, 1);
  if (info > n) throw_mass_not_positive_definite();  // the leading minor info - n of M
  if (info != 0) lapack_failure("dsygvd", info);
  DenseSpectrum s;
  s.lowest = w[0];
  s.largest = w[n - 1];
  s.lambda = std::move(w);
  s.vectors = std::move(A);
  s.solver = "lapack dsygvd";
  return s;
}

DenseSpectrum lapack_band(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const Band& band) {
  const int n = as_int(M.rows());
  int info = 0;
  Eigen::MatrixXd B = fresh_matrix(n, n);  // -> L, M = L L^T
  B = M;
  dpotrf_("L", &n, B.data(), &n, &info, 1);
  if (info > 0) throw_mass_not_positive_definite();
  if (info != 0) lapack_failure("dpotrf", info);
  Eigen::MatrixXd A = fresh_matrix(n, n);  // -> C = L^-1 K L^-T -> Q T Q^T (reflectors)
  A = K;
  const int itype = 1;
  dsygst_(&itype, "L", &n, A.data(), &n, B.data(), &n, &info, 1);
  if (info != 0) lapack_failure("dsygst", info);
  std::vector<double> d(static_cast<std::size_t>(n)), e(static_cast<std::size_t>(std::max(n - 1, 1))),
      tau(static_cast<std::size_t>(std::max(n - 1, 1)));
  int lwork = -1;
  double work_query = 0.0;
  dsytrd_("L", &n, A.data(), &n, d.data(), e.data(), tau.data(), &work_query, &lwork, &info, 1);
  lwork = std::max(1, static_cast<int>(work_query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dsytrd_("L", &n, A.data(), &n, d.data(), e.data(), tau.data(), work.data(), &lwork, &info, 1);
  if (info != 0) lapack_failure("dsytrd", info);

  DenseSpectrum s;
  s.lowest = bisect('I', n, d.data(), e.data(), 0.0, 0.0, 1, 1).w[0];
  s.largest = bisect('I', n, d.data(), e.data(), 0.0, 0.0, n, n).w[0];
  Bisection b;
  if (band.count) {
    b = bisect('I', n, d.data(), e.data(), 0.0, 0.0, 1, as_int(*band.count));
  } else {
    // Every eigenvalue solve_modes may keep: lambda <= max_omega^2, or rigid
    // (lambda <= rigid_tolerance * max |lambda|); solve_modes then applies its exact test.
    const double scale = std::max(std::abs(s.lowest), std::abs(s.largest));
    const double upper = std::max(band.max_omega * band.max_omega, band.rigid_tolerance * scale);
    const double vu = upper * (1.0 + 1e-9) + DBL_MIN;
    const double vl = s.lowest - std::max(1.0, 2.0 * scale);  // below the whole spectrum
    b = bisect('V', n, d.data(), e.data(), vl, vu, 0, 0);
  }
  s.solver = "lapack dstebz+dstein";
  if (b.found == 0) return s;

  // Eigenvectors of T by inverse iteration.
  const int m = b.found;
  Eigen::MatrixXd Z(n, m);
  {
    std::vector<double> work5(5 * static_cast<std::size_t>(n));
    std::vector<int> iwork(static_cast<std::size_t>(n)), ifail(static_cast<std::size_t>(m));
    dstein_(&n, d.data(), e.data(), &m, b.w.data(), b.iblock.data(), b.isplit.data(), Z.data(),
            &n, work5.data(), iwork.data(), ifail.data(), &info);
    if (info != 0) lapack_failure("dstein", info);
  }
  // Back to the pencil: X = L^-T Q Z.
  lwork = -1;
  dormtr_("L", "L", "N", &n, &m, A.data(), &n, tau.data(), Z.data(), &n, &work_query, &lwork,
          &info, 1, 1, 1);
  lwork = std::max(1, static_cast<int>(work_query));
  work.assign(static_cast<std::size_t>(lwork), 0.0);
  dormtr_("L", "L", "N", &n, &m, A.data(), &n, tau.data(), Z.data(), &n, work.data(), &lwork,
          &info, 1, 1, 1);
  if (info != 0) lapack_failure("dormtr", info);
  const double one = 1.0;
  dtrsm_("L", "L", "T", "N", &n, &m, &one, B.data(), &n, Z.data(), &n, 1, 1, 1, 1);

  // dstebz orders by split block: sort ascending.
  std::vector<int> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
    return b.w[static_cast<std::size_t>(i)] < b.w[static_cast<std::size_t>(j)];
  });
  s.lambda.resize(m);
  s.vectors.resize(n, m);
  for (int k = 0; k < m; ++k) {
    const int j = order[static_cast<std::size_t>(k)];
    s.lambda[k] = b.w[static_cast<std::size_t>(j)];
    s.vectors.col(k) = Z.col(j);
  }
  return s;
}

#else  // no LAPACK in this build

bool lapack_available(Eigen::Index) { return false; }

std::string lapack_unavailable_reason(Eigen::Index) {
  return "LAPACK is not in this build (MODALCPP_USE_LAPACK=OFF or LAPACK not found); use "
         "DenseSolver::automatic or eigen";
}

DenseSpectrum lapack_full_spectrum(const Eigen::MatrixXd&, const Eigen::MatrixXd&) {
  check::fail("solver", lapack_unavailable_reason(0));
}

DenseSpectrum lapack_band(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const Band&) {
  return lapack_full_spectrum(M, K);
}

#endif

}  // namespace modalcpp::detail
