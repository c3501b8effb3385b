#include "modal/thick_restart_lanczos.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "core/dense_product.hpp"
#include "core/huge_pages.hpp"
#include "core/lapack.hpp"
#include "modal/shift_invert_lanczos.hpp"  // seeded_vector, thread_cpu_seconds
#include "modalcpp/core/errors.hpp"

namespace modalcpp::detail {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Block = Eigen::Ref<const MatrixXd>;

// A^T B (BLAS dgemm, dgemv for one column, when the build has BLAS).
MatrixXd transposed_product(const Block& A, const Block& B) {
  MatrixXd C(A.cols(), B.cols());
  if (C.size() == 0) return C;
  if (A.rows() == 0) return MatrixXd::Zero(A.cols(), B.cols());
#if defined(MODALCPP_HAVE_LAPACK)
  const int m = static_cast<int>(A.cols()), n = static_cast<int>(B.cols()),
            k = static_cast<int>(A.rows()), lda = static_cast<int>(A.outerStride()),
            ldb = static_cast<int>(B.outerStride()), one_step = 1;
  const double one = 1.0, zero = 0.0;
  if (n == 1) {
    dgemv_("T", &k, &m, &one, A.data(), &lda, B.data(), &one_step, &zero, C.data(), &one_step, 1);
  } else {
    dgemm_("T", "N", &m, &n, &k, &one, A.data(), &lda, B.data(), &ldb, &zero, C.data(), &m, 1, 1);
  }
#else
  C.noalias() = A.transpose() * B;
#endif
  return C;
}

// W -= A C.
void subtract_product(MatrixXd& W, const Block& A, const MatrixXd& C) {
  if (A.cols() == 0 || W.size() == 0) return;
#if defined(MODALCPP_HAVE_LAPACK)
  const int m = static_cast<int>(W.rows()), n = static_cast<int>(W.cols()),
            k = static_cast<int>(A.cols()), lda = static_cast<int>(A.outerStride()),
            ldc = static_cast<int>(C.rows()), one_step = 1;
  const double minus_one = -1.0, one = 1.0;
  if (n == 1) {
    dgemv_("N", &m, &k, &minus_one, A.data(), &lda, C.data(), &one_step, &one, W.data(),
           &one_step, 1);
  } else {
    dgemm_("N", "N", &m, &n, &k, &minus_one, A.data(), &lda, C.data(), &ldc, &one, W.data(), &m,
           1, 1);
  }
#else
  W.noalias() -= A * C;
#endif
}

VectorXd squared_norms(const MatrixXd& W, const MatrixXd& BW) {
  return (W.array() * BW.array()).colwise().sum().transpose();
}

// W -= L (L^T B W) + V (V^T B W): block classical Gram-Schmidt against the locked vectors L
// and the basis V, once more when a column kept less than half of its squared B-norm (DGKS;
// the kept norm estimated by Pythagoras, exact to round-off when it is not small). On return
// BW = B W, C = V^T B W (the coefficients, both passes), norm0 the squared B-norms before.
// True when the second pass ran.
bool orthogonalise(const LanczosOperator& op, const MatrixXd& L, const Block& V, MatrixXd& W,
                   MatrixXd& BW, MatrixXd& C, VectorXd& norm0) {
  op.inner(W, BW);
  norm0 = squared_norms(W, BW);
  C = transposed_product(V, BW);
  subtract_product(W, V, C);
  VectorXd kept = norm0 - C.colwise().squaredNorm().transpose();
  if (L.cols() > 0) {
    const MatrixXd CL = transposed_product(L, BW);
    subtract_product(W, L, CL);
    kept -= CL.colwise().squaredNorm().transpose();
  }
  const bool second = (kept.array() < 0.5 * norm0.array()).any();
  if (second) {
    op.inner(W, BW);
    const MatrixXd C2 = transposed_product(V, BW);
    subtract_product(W, V, C2);
    C += C2;
    if (L.cols() > 0) subtract_product(W, L, transposed_product(L, BW));
  }
  op.inner(W, BW);
  return second;
}

// Column i of W (B-orthogonal to L and V) B-orthogonalised against the columns before it,
// twice (modified Gram-Schmidt), with B W kept alongside; the coefficients added to R.
void orthogonalise_within(MatrixXd& W, MatrixXd& BW, Index i, MatrixXd* R) {
  for (int pass = 0; pass < 2; ++pass) {
    for (Index l = 0; l < i; ++l) {
      const double c = W.col(l).dot(BW.col(i));
      W.col(i) -= c * W.col(l);
      BW.col(i) -= c * BW.col(l);
      if (R != nullptr) (*R)(l, i) += c;
    }
  }
}

// W = Q R: W (B-orthogonal to L and V already) made B-orthonormal in itself, R upper
// triangular. A column left with less than 1e-10 of its B-norm before the Gram-Schmidt
// (norm0, squared) lies in the span of the basis (an invariant subspace): it is replaced by
// a seeded vector B-orthogonal to everything, and R's column there ends above the diagonal.
// Returns the number replaced.
Index normalise(const LanczosOperator& op, const MatrixXd& L, const Block& V, MatrixXd& W,
                MatrixXd& BW, MatrixXd& R, const VectorXd& norm0, std::uint64_t& seed) {
  const Index b = W.cols();
  R = MatrixXd::Zero(b, b);
  Index replaced = 0;
  for (Index i = 0; i < b; ++i) {
    orthogonalise_within(W, BW, i, &R);
    double norm2 = W.col(i).dot(BW.col(i));
    bool fresh = !(norm2 > 1e-20 * norm0[i]);
    const bool was_replaced = fresh;
    for (int tries = 0; fresh && tries < 3; ++tries) {
      R.col(i).tail(b - i).setZero();
      MatrixXd w = seeded_vector(W.rows(), seed++), bw, c;
      VectorXd n0;
      orthogonalise(op, L, V, w, bw, c, n0);
      W.col(i) = w.col(0);
      BW.col(i) = bw.col(0);
      orthogonalise_within(W, BW, i, nullptr);
      norm2 = W.col(i).dot(BW.col(i));
      fresh = !(norm2 > 1e-20 * n0[0]);
      ++replaced;
    }
    if (fresh) {
      throw SolverError("thick_restart_lanczos: no vector B-orthogonal to the basis is left");
    }
    const double norm = std::sqrt(norm2);
    W.col(i) /= norm;
    BW.col(i) /= norm;
    R(i, i) = was_replaced ? 0.0 : norm;
  }
  return replaced;
}

}  // namespace

ThickRestartResult thick_restart_lanczos(const LanczosOperator& op, const MatrixXd& locked,
                                         const VectorXd& start, const ThickRestartSettings& s) {
  const Index n = op.rows();
  const Index room = n - locked.cols();  // the dimension of the space searched
  Index b = std::max<Index>(1, s.block);
  Index m = std::min(s.ncv, room - 1);
  b = std::max<Index>(1, std::min(b, std::min(room - m, m - s.nev)));
  m = std::min(m, room - b);
  const Index nev = std::min(s.nev, m - b);
  if (nev < 1 || m < 2) {
    throw SolverError("thick_restart_lanczos: no room for a basis (n " + std::to_string(n) +
                      ", locked " + std::to_string(locked.cols()) + ", ncv " +
                      std::to_string(s.ncv) + ")");
  }
  ThickRestartResult out;
  std::uint64_t seed = 7919u * (s.seed + 1u);

  MatrixXd V = fresh_matrix(n, m + b);
  MatrixXd H = MatrixXd::Zero(m + b, m + b);
  MatrixXd W(n, b), BW, C, R;
  VectorXd norm0;
  W.col(0) = start;
  // The block's other columns: the start vector times seeded vectors, entry by entry, so
  // that the start block lies where the start vector does (a start vector that leaves a
  // part of the model out leaves it out of the block too, as in single-vector Lanczos).
  for (Index i = 1; i < b; ++i) W.col(i) = start.cwiseProduct(seeded_vector(n, seed++));
  orthogonalise(op, locked, V.leftCols(0), W, BW, C, norm0);
  out.replaced += normalise(op, locked, V.leftCols(0), W, BW, R, norm0, seed);
  V.leftCols(b) = W;
  MatrixXd BV = BW;  // B times the newest block
  Index cols = b;    // basis columns; OP known on the first cols - b

  const double eps23 = std::pow(std::numeric_limits<double>::epsilon(), 2.0 / 3.0);
  Index mm = 0;
  std::vector<Index> order;
  Eigen::SelfAdjointEigenSolver<MatrixXd> es;
  std::vector<bool> done;
  while (true) {
    while (cols <= m) {  // expand by one block
      const Index p = cols - b;
      const MatrixXd X = V.middleCols(p, b);
      const double cpu0 = thread_cpu_seconds();
      op.apply(X, BV, W);
      out.op_cpu += thread_cpu_seconds() - cpu0;
      out.applications += b;
      ++out.blocks;
      if (orthogonalise(op, locked, V.leftCols(cols), W, BW, C, norm0)) ++out.second_passes;
      out.replaced += normalise(op, locked, V.leftCols(cols), W, BW, R, norm0, seed);
      H.block(0, p, cols, b) = C;
      H.block(p, 0, b, cols) = C.transpose();
      H.block(cols, p, b, b) = R;
      H.block(p, cols, b, b) = R.transpose();
      V.middleCols(cols, b) = W;
      BV = BW;
      cols += b;
    }
    mm = cols - b;
    // Rayleigh-Ritz in the basis: H is V^T B OP V.
    const MatrixXd Hm = 0.5 * (H.topLeftCorner(mm, mm) + H.topLeftCorner(mm, mm).transpose());
    es.compute(Hm);
    if (es.info() != Eigen::Success) throw SolverError("thick_restart_lanczos: eigen-solve of H failed");
    const VectorXd& theta = es.eigenvalues();
    order.resize(static_cast<std::size_t>(mm));
    std::iota(order.begin(), order.end(), Index(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](Index a, Index c) { return std::abs(theta[a]) > std::abs(theta[c]); });
    // Residual norms ||OP x - theta x||_B = ||H(residual rows, :) y||.
    const MatrixXd RY = H.block(mm, 0, b, mm) * es.eigenvectors();
    done.assign(static_cast<std::size_t>(nev), false);
    Index nconv = 0;
    for (Index j = 0; j < nev; ++j) {
      const Index q = order[static_cast<std::size_t>(j)];
      done[static_cast<std::size_t>(j)] =
          RY.col(q).norm() <= s.tolerance * std::max(eps23, std::abs(theta[q]));
      nconv += done[static_cast<std::size_t>(j)] ? 1 : 0;
    }
    if (nconv == nev || out.restarts >= s.max_restarts) {
      out.converged = nconv == nev;
      break;
    }
    ++out.restarts;
    // Thick restart: keep the k Ritz vectors of largest |theta| and the residual block.
    // Half of the unwanted room kept (Wu and Simon's choice for a basis about twice nev),
    // but room for at least 6 new blocks: a block Krylov space grows by one degree per
    // block, and too few per cycle stagnate.
    const Index k = std::min(mm - b, std::max(nev, std::min(nev + (mm - nev) / 2, mm - 6 * b)));
    MatrixXd Yk(mm, k);
    for (Index j = 0; j < k; ++j) Yk.col(j) = es.eigenvectors().col(order[static_cast<std::size_t>(j)]);
    constexpr Index panel = 2048;  // rows at a time: V_k = V Y_k in place, BLAS 3
    for (Index r0 = 0; r0 < n; r0 += panel) {
      const Index rows = std::min(panel, n - r0);
      const MatrixXd T = product(V.block(r0, 0, rows, mm), Yk);
      V.block(r0, 0, rows, k) = T;
    }
    V.middleCols(k, b) = V.middleCols(mm, b).eval();
    const MatrixXd coupling = H.block(mm, 0, b, mm) * Yk;  // b x k
    H.setZero();
    for (Index j = 0; j < k; ++j) H(j, j) = theta[order[static_cast<std::size_t>(j)]];
    H.block(k, 0, b, k) = coupling;
    H.block(0, k, k, b) = coupling.transpose();
    cols = k + b;
  }

  std::vector<Index> keep;
  for (Index j = 0; j < nev; ++j)
    if (done[static_cast<std::size_t>(j)]) keep.push_back(order[static_cast<std::size_t>(j)]);
  const Index nk = static_cast<Index>(keep.size());
  MatrixXd Y(mm, nk);
  out.theta.resize(nk);
  for (Index j = 0; j < nk; ++j) {
    Y.col(j) = es.eigenvectors().col(keep[static_cast<std::size_t>(j)]);
    out.theta[j] = es.eigenvalues()[keep[static_cast<std::size_t>(j)]];
  }
  out.vectors = product(V.leftCols(mm), Y);
  return out;
}

}  // namespace modalcpp::detail
