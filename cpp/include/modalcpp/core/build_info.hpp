#pragma once
// What this build of modalcpp was compiled with: the library versions behind each numerical
// path, so that a result can be traced to them (Python: modalcpp.build_info()).
#include <string>

namespace modalcpp {

/// What the library was built with (versions, LAPACK, CHOLMOD, MUMPS, the default factorisations).
struct BuildInfo {
  std::string version;           // modalcpp's own (MODALCPP_VERSION)
  std::string sundials_version;  // SUNDIALS whose CVODE is linked, e.g. "6.4.1" or "7.1.1"
  bool sundials_mpi = false;     // that SUNDIALS was built with MPI (Debian's is)
  std::string eigen_version;     // e.g. "3.4.0"
  std::string spectra_version;   // e.g. "1.0.1"
  std::string compiler;          // e.g. "GCC 12.2.0"
  // Built with LAPACK and BLAS (CMake option MODALCPP_USE_LAPACK, on when found).
  bool lapack = false;
  // What solve_modes uses by default: "lapack dsygvd, dstebz+dstein for a band" or "eigen"
  // (Modes::solver() says what ran for one result).
  std::string dense_eigensolver;
  // The modal superposition x = P y through BLAS dgemm (else Eigen's product).
  bool blas = false;
  // The shared library that serves LAPACK's dsygvd at run time, symbolic links resolved,
  // e.g. Debian's alternative .../openblas-pthread/liblapack.so.3 (empty without LAPACK or
  // when it is unknown).
  std::string lapack_library;
  // Built with CHOLMOD (SuiteSparse; CMake option MODALCPP_USE_CHOLMOD, on when found).
  // Such a binary is GPL-bound: CHOLMOD's Supernodal module is GPL-2.0-or-later.
  bool cholmod = false;
  // The linked CHOLMOD's own version (run time), e.g. "3.0.14" (SuiteSparse 5.12); empty
  // without it.
  std::string cholmod_version;
  // What factors K - sigma M for solve_band_modes by default: "cholmod supernodal LL^T"
  // or "eigen simplicial LDL^T" (SparseSolveReport::factorization says what ran).
  std::string sparse_factorization;
  // Built with MUMPS (sequential; CMake option MODALCPP_USE_MUMPS, on when found; licence
  // CeCILL-C), and its version, e.g. "5.5.1" (empty without it).
  bool mumps = false;
  std::string mumps_version;
  // What counts the eigenvalues below a cut-off (the inertia of K - lambda M) for
  // solve_band_modes by default: "mumps multifrontal LDL^T" or "eigen simplicial LDL^T".
  std::string sturm_factorization;
};

/// This build's BuildInfo.
BuildInfo build_info();

}  // namespace modalcpp
