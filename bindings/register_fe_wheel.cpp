// Placeholder: filled in by the fe_wheel work.
#include "bindings.hpp"

namespace modalcpp_bindings {

void register_fe_wheel(pybind11::module_& m) { (void)m; }

}  // namespace modalcpp_bindings
