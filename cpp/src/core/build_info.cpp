#include "modalcpp/core/build_info.hpp"

#include <Eigen/Core>
#include <Spectra/Util/Version.h>
#include <sundials/sundials_config.h>

#include <string>

#include "core/cholmod.hpp"
#include "core/lapack.hpp"
#include "core/mumps.hpp"
#include "modalcpp/core/version.hpp"

#if defined(MODALCPP_HAVE_LAPACK) && defined(__GLIBC__)
#include <dlfcn.h>
#include <stdlib.h>

#include <cstdlib>
#endif

namespace modalcpp {

namespace {
std::string dotted(int a, int b, int c) {
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}
std::string compiler() {
#if defined(__clang__)
  return "Clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " + dotted(__GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  return "unknown";
#endif
}
}  // namespace

BuildInfo build_info() {
  BuildInfo b;
  b.version = MODALCPP_VERSION;
  b.sundials_version = SUNDIALS_VERSION;
#if defined(SUNDIALS_MPI_ENABLED) && SUNDIALS_MPI_ENABLED
  b.sundials_mpi = true;
#endif
  b.eigen_version = dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  b.spectra_version = dotted(SPECTRA_MAJOR_VERSION, SPECTRA_MINOR_VERSION, SPECTRA_PATCH_VERSION);
  b.compiler = compiler();
#if defined(MODALCPP_HAVE_LAPACK)
  b.lapack = true;
  b.blas = true;
  b.dense_eigensolver = "lapack dsygvd, dstebz+dstein or dpotrf + lanczos for a band";
#if defined(__GLIBC__)
  Dl_info where{};
  if (dladdr(reinterpret_cast<void*>(&dsygvd_), &where) != 0 && where.dli_fname != nullptr) {
    // Through the symbolic links (Debian's alternatives) to the file itself.
    char* resolved = realpath(where.dli_fname, nullptr);
    b.lapack_library = resolved != nullptr ? resolved : where.dli_fname;
    std::free(resolved);
  }
#endif
#else
  b.dense_eigensolver = "eigen";
#endif
#if defined(MODALCPP_HAVE_CHOLMOD)
  b.cholmod = true;
  int v[3] = {0, 0, 0};
  cholmod_version(v);
  b.cholmod_version = dotted(v[0], v[1], v[2]);
  b.sparse_factorization = "cholmod supernodal LL^T";
#else
  b.sparse_factorization = "eigen simplicial LDL^T";
#endif
#if defined(MODALCPP_HAVE_MUMPS)
  b.mumps = true;
  b.mumps_version = MUMPS_VERSION;
  b.sturm_factorization = "mumps multifrontal LDL^T";
#else
  b.sturm_factorization = "eigen simplicial LDL^T";
#endif
  return b;
}

}  // namespace modalcpp
