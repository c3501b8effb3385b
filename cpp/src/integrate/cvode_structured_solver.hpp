#pragma once
// CVODE's linear solver for a system that declares its Newton structure
// (ContactSystem::newton_structure, internal): a SUNLinearSolver around OscillatorNewton
// (oscillators coupled by the contacts) or BlockNewton (oscillators and one small dense
// block), whose matrix is a contact matrix (cvode_contact_matrix.hpp) holding the
// NewtonStructure::data_size() numbers of CVODE's saved Jacobian (written by
// ContactSystem::Run::newton_data). The setup takes gamma from CVODE (the gamma of the
// I - gamma J it is asked to factor).
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <memory>

#include "integrate/block_newton.hpp"
#include "integrate/oscillator_newton.hpp"
#include "modalcpp/integrate/contact_system.hpp"

namespace modalcpp::detail {

struct StructuredNewton {
  void* cvode = nullptr;  // the CVODE memory (for its current gamma)
  std::unique_ptr<OscillatorNewton> oscillators;
  std::unique_ptr<BlockNewton> block;
  // For `structure` (kind oscillators or oscillators_and_block) of an n-state system.
  StructuredNewton(const NewtonStructure& structure, Eigen::Index n);
};

// A new SUNLinearSolver driving `newton` (not owned; it must outlive the solver), nullptr
// on failure. Free it with SUNLinSolFree.
SUNLinearSolver make_structured_solver(SUNContext ctx, StructuredNewton* newton);

}  // namespace modalcpp::detail
