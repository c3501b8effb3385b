// Placeholder: filled in by the sparse work.
#include "bindings.hpp"

namespace modalcpp_bindings {

void register_sparse(pybind11::module_& m) { (void)m; }

}  // namespace modalcpp_bindings
