#pragma once
// CVODE's hot serial N_Vector operations compiled with the library (internal).
//
// On the default 30-state impact model CVODE spends about a third of each step in vector
// operations of 30 elements (its Nordsieck predictor alone makes q(q+1)/2 N_VLinearSum
// calls per step), and the distribution's libsundials_nvecserial runs them through its
// generic dispatch, profiler hooks and unvectorised loops. use_library_vector_ops
// replaces the operations CVODE calls in its steps (linear sum, scale, constant,
// products, weighted norms and the fused linear combination / scale-add) in the vector's
// own ops table: CVODE clones its work vectors from the one it is given, so they inherit
// them. Each operation performs the same floating-point operations in the same order as
// SUNDIALS' serial vector with its default (unfused) operations, so a CVODE run gives the
// same numbers bit for bit either way (tested); only the overhead goes.
#include <nvector/nvector_serial.h>

namespace modalcpp::detail {

void use_library_vector_ops(N_Vector v);

}  // namespace modalcpp::detail
