// The structured Newton solvers as a CVODE linear solver (cvode_structured_solver.hpp).
#include "integrate/cvode_structured_solver.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>

#include <cmath>

#include "integrate/cvode_contact_matrix.hpp"
#include "integrate/sundials_compat.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::detail {

namespace {

StructuredNewton* newton_of(SUNLinearSolver S) { return static_cast<StructuredNewton*>(S->content); }

SUNLinearSolver_Type solver_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID solver_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int setup(SUNLinearSolver S, SUNMatrix A) {
  StructuredNewton& sn = *newton_of(S);
  sunrealtype gamma = 0.0;
  if (CVodeGetCurrentGamma(sn.cvode, &gamma) != CV_SUCCESS || !(gamma > 0.0) ||
      !std::isfinite(gamma))
    return sundials::ls_fail_unrecoverable;
  const double* data = contact_matrix_data(A).data();
  const bool ok = sn.block ? sn.block->setup(gamma, data[0]) : sn.oscillators->setup(gamma, data);
  return ok ? sundials::ls_success : sundials::ls_fail_recoverable;
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  StructuredNewton& sn = *newton_of(S);
  if (sn.block) {
    sn.block->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  } else {
    sn.oscillators->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  }
  return sundials::ls_success;
}

int free_solver(SUNLinearSolver S) {
  SUNLinSolFreeEmpty(S);
  return sundials::ls_success;
}

}  // namespace

StructuredNewton::StructuredNewton(const NewtonStructure& structure, Eigen::Index n) {
  if (structure.kind == NewtonStructure::Kind::oscillators) {
    oscillators = std::make_unique<OscillatorNewton>(structure, n);
    return;
  }
  // oscillators_and_block: [y (nw), yd (nw), block], one contact.
  const Eigen::Index nw = static_cast<Eigen::Index>(structure.oscillators.size());
  if (structure.contacts.size() != 1 || structure.contacts[0].shapes.size() != nw ||
      2 * nw + structure.block_a.rows() != n)
    check::fail("newton_structure", "oscillators_and_block needs one contact, its shapes on "
                                    "every oscillator and the block after their velocities");
  Eigen::VectorXd w2(nw), cw(nw);
  for (Eigen::Index i = 0; i < nw; ++i) {
    const Oscillator& o = structure.oscillators[static_cast<std::size_t>(i)];
    if (o.displacement != i || o.velocity != nw + i)
      check::fail("newton_structure", "oscillators_and_block: oscillator " + std::to_string(i) +
                                          " must be the states (i, nw + i)");
    w2[i] = o.omega2;
    cw[i] = o.two_zeta_omega;
  }
  TrackStateSpace blk{structure.block_a, structure.block_b, structure.block_c.transpose()};
  block = std::make_unique<BlockNewton>(structure.contacts[0].shapes, w2, cw, blk);
}

SUNLinearSolver make_structured_solver(SUNContext ctx, StructuredNewton* newton) {
  SUNLinearSolver LS = SUNLinSolNewEmpty(ctx);
  if (!LS) return nullptr;
  LS->content = newton;
  LS->ops->gettype = solver_type;
  LS->ops->getid = solver_id;
  LS->ops->setup = setup;
  LS->ops->solve = solve;
  LS->ops->free = free_solver;
  return LS;
}

}  // namespace modalcpp::detail
