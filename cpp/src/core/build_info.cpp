#include "modalcpp/core/build_info.hpp"

#include <Eigen/Core>
#include <Spectra/Util/Version.h>
#include <sundials/sundials_config.h>

#include <string>

#include "modalcpp/core/version.hpp"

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
  return b;
}

}  // namespace modalcpp
