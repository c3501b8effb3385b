// Placeholder: filled in by the modal_track work.
#include "bindings.hpp"

namespace modalcpp_bindings {

void register_modal_track(pybind11::module_& m) { (void)m; }

}  // namespace modalcpp_bindings
