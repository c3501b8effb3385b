#pragma once
// A SUNMatrix holding what a structured Newton solver needs of CVODE's Jacobian instead
// of its n x n entries (internal).
//
// CVODE's direct-solver interface keeps a Jacobian (saved between updates, refreshed by
// the Jacobian function only every so many steps or after a convergence failure), forms
// I - gamma J and calls the linear solver's setup with it; its nonlinear solver relies
// on this to converge in one iteration per step. For the impact models J = J0 + k b c^T
// with J0 fixed, so the Jacobian is known from a few numbers (the contact stiffness k,
// and for a moving modal track the track shapes at the contact point): this matrix stores
// them. Copy and zero act on them; I - gamma J is left to the solver's setup, which reads
// gamma from CVODE. Memory O(size) instead of O(n^2).
#include <sundials/sundials_context.h>
#include <sundials/sundials_matrix.h>

#include <vector>

namespace modalcpp::detail {

// A new matrix of `size` numbers, all zero (nullptr on failure). Free it with
// SUNMatDestroy.
SUNMatrix make_contact_matrix(SUNContext ctx, std::size_t size);

// The numbers of a matrix made by make_contact_matrix.
std::vector<double>& contact_matrix_data(SUNMatrix A);

}  // namespace modalcpp::detail
