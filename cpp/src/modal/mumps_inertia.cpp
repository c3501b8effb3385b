#include "modal/mumps_inertia.hpp"

#include "core/mumps.hpp"  // MODALCPP_HAVE_MUMPS for this source (CMake)
#include "modalcpp/core/errors.hpp"

#if defined(MODALCPP_HAVE_MUMPS)
#include <algorithm>
#include <mutex>
#endif

namespace modalcpp::detail {

#if defined(MODALCPP_HAVE_MUMPS)

namespace {

std::mutex& mumps_mutex() {
  static std::mutex m;  // MUMPS's instance table is global (see the header)
  return m;
}

// MUMPS's control arrays are 1-based in its documentation.
int& icntl(DMUMPS_STRUC_C& id, int k) { return id.icntl[k - 1]; }
int infog(const DMUMPS_STRUC_C& id, int k) { return id.infog[k - 1]; }

void call(DMUMPS_STRUC_C& id, int job) {
  id.job = job;
  const std::lock_guard<std::mutex> lock(mumps_mutex());
  dmumps_c(&id);
}

[[noreturn]] void fail(const char* what, const DMUMPS_STRUC_C& id) {
  throw SolverError(std::string("solve_band_modes: MUMPS ") + what + " failed (INFOG(1) = " +
                        std::to_string(infog(id, 1)) + ", INFOG(2) = " +
                        std::to_string(infog(id, 2)) +
                        (infog(id, 1) == -9 || infog(id, 1) == -13 ? ": out of memory" : "") +
                        "); pass sturm_factorization=\"simplicial\" to count with Eigen's LDL^T",
                    "MUMPS");
}

// The lower triangle of A as 1-based coordinates (column-major order).
void lower_triangle(const SparseMatrix& A, std::vector<int>* irn, std::vector<int>* jcn,
                    std::vector<double>& values) {
  if (irn != nullptr) {
    irn->clear();
    jcn->clear();
  }
  values.clear();
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      if (it.row() < j) continue;
      if (irn != nullptr) {
        irn->push_back(static_cast<int>(it.row()) + 1);
        jcn->push_back(static_cast<int>(j) + 1);
      }
      values.push_back(it.value());
    }
  }
}

}  // namespace

struct MumpsInertia::Instance {
  DMUMPS_STRUC_C id{};
};

MumpsInertia::MumpsInertia(const SparseMatrix& pattern) : id_(std::make_unique<Instance>()) {
  DMUMPS_STRUC_C& id = id_->id;
  id.comm_fortran = -987654;  // MUMPS's "USE_COMM_WORLD" (the sequential stub ignores it)
  id.par = 1;                 // the host works
  id.sym = 2;                 // general symmetric: LDL^T with 1x1 and 2x2 pivots
  call(id, -1);               // initialise
  if (infog(id, 1) < 0) fail("initialisation", id);
  icntl(id, 1) = -1;  // no error, diagnostic, global or statistics output
  icntl(id, 2) = -1;
  icntl(id, 3) = -1;
  icntl(id, 4) = 0;
  icntl(id, 24) = 1;  // null pivot detection (singular K - lambda M: move lambda)
  icntl(id, 31) = 1;  // factors discarded: only the inertia is used
  lower_triangle(pattern, &irn_, &jcn_, values_);
  id.n = static_cast<int>(pattern.rows());
  id.nnz = static_cast<MUMPS_INT8>(irn_.size());
  id.irn = irn_.data();
  id.jcn = jcn_.data();
  id.a = values_.data();
  call(id, 1);  // analysis: ordering and symbolic factorisation
  if (infog(id, 1) < 0) {
    const DMUMPS_STRUC_C copy = id;
    call(id, -2);
    fail("analysis", copy);
  }
}

MumpsInertia::~MumpsInertia() { call(id_->id, -2); }

MumpsInertia::Count MumpsInertia::count(const SparseMatrix& A, double null_threshold) {
  DMUMPS_STRUC_C& id = id_->id;
  std::vector<int> irn, jcn;
  lower_triangle(A, &irn, &jcn, values_);
  if (irn != irn_ || jcn != jcn_) {
    throw SolverError("internal: the pattern of K - lambda M differs from the analysed one");
  }
  id.a = values_.data();
  id.cntl[2] = null_threshold;  // CNTL(3)
  for (int tries = 0;; ++tries) {
    call(id, 2);  // numerical factorisation
    // Workspace estimates too small (-8, -9: more relaxation) are retried with more room.
    if ((infog(id, 1) == -8 || infog(id, 1) == -9) && tries < 4) {
      icntl(id, 14) = std::max(2 * icntl(id, 14), 40);
      continue;
    }
    break;
  }
  Count c;
  if (infog(id, 1) == -10) {  // numerically singular (MUMPS's own test)
    c.singular = true;
    return c;
  }
  if (infog(id, 1) < 0) fail("factorisation", id);
  c.negative = infog(id, 12);
  c.singular = infog(id, 28) > 0;
  return c;
}

bool mumps_available() { return true; }
std::string mumps_version() { return MUMPS_VERSION; }

#else

struct MumpsInertia::Instance {};
MumpsInertia::MumpsInertia(const SparseMatrix&) {
  throw SolverError("internal: MUMPS requested in a build without it");
}
MumpsInertia::~MumpsInertia() = default;
MumpsInertia::Count MumpsInertia::count(const SparseMatrix&, double) { return {}; }
bool mumps_available() { return false; }
std::string mumps_version() { return ""; }

#endif

}  // namespace modalcpp::detail
