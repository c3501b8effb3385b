#pragma once
// Internal: Sturm counts of the sparse band-mode solver by MUMPS's multifrontal LDL^T of the
// indefinite K - lambda M (builds with MUMPS only, MODALCPP_HAVE_MUMPS; see core/mumps.hpp).
// MUMPS factors a symmetric indefinite matrix with 1x1 and 2x2 pivots chosen by threshold
// partial pivoting inside dense frontal matrices (BLAS 3), delaying a pivot that fails the
// test to the parent front, all by congruence transformations; the number of negative
// eigenvalues of D (INFOG(12)) is then the number of eigenvalues of K phi = lambda M phi
// below lambda (Sylvester's law of inertia). Amestoy, Duff, L'Excellent and Koster, "A fully
// asynchronous multifrontal solver using distributed dynamic scheduling", SIAM J. Matrix
// Anal. Appl. 23 (2001) 15-41; Duff and Reid, "The multifrontal solution of indefinite
// sparse symmetric linear equations", ACM TOMS 9 (1983) 302-325.
//
// One MumpsInertia per solve: the analysis (ordering, symbolic factorisation) of the fixed
// pattern of K - lambda M is done once and every count refactors with new values; the
// factors are discarded as they are formed (ICNTL(31) = 1: only the inertia is wanted).
// MUMPS keeps a table of its instances in global Fortran state, so the calls into MUMPS of
// all threads are serialised by one mutex (the results do not depend on it).
#include <memory>
#include <string>
#include <vector>

#include "modalcpp/core/sparse_matrix.hpp"

namespace modalcpp::detail {

class MumpsInertia {
 public:
  // Analyses the pattern of `pattern` (symmetric, both triangles stored; the lower read).
  explicit MumpsInertia(const SparseMatrix& pattern);
  ~MumpsInertia();
  MumpsInertia(const MumpsInertia&) = delete;
  MumpsInertia& operator=(const MumpsInertia&) = delete;

  struct Count {
    Eigen::Index negative = 0;  // negative pivots (eigenvalues of D)
    bool singular = false;      // a null pivot: |pivot row| <= null_threshold (absolute)
  };
  // Factors A (the analysed pattern, or a subset of it) and counts its negative pivots; a
  // pivot whose row, in the scaled matrix, has an infinity norm below null_threshold times
  // the matrix's makes A (numerically) singular.
  Count count(const SparseMatrix& A, double null_threshold);

 private:
  struct Instance;
  std::unique_ptr<Instance> id_;
  std::vector<int> irn_, jcn_;  // the lower triangle's entries, 1-based
  std::vector<double> values_;
};

// True when this build has MUMPS (MODALCPP_HAVE_MUMPS); its version ("" without).
bool mumps_available();
std::string mumps_version();

}  // namespace modalcpp::detail
