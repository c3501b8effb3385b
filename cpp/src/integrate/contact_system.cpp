// The optional parts of ContactSystem::Run (contact_system.hpp): refused when a driver
// asks for what the system did not declare.
#include "modalcpp/integrate/contact_system.hpp"

#include <limits>

#include "modalcpp/core/errors.hpp"

namespace modalcpp {

double ContactSystem::Run::compression_rate(Eigen::Index, double, const double*) {
  throw SolverError("ContactSystem: compression_rate called on a system without compression "
                    "rates (has_compression_rates() is false)",
                    "NOT_AVAILABLE");
}

void ContactSystem::Run::newton_data(double, const double*, double*) {
  throw SolverError("ContactSystem: newton_data called on a system without a Newton structure",
                    "NOT_AVAILABLE");
}

bool ContactSystem::Run::use_fixed_step(double) { return false; }

void ContactSystem::Run::fixed_step(double, double, double*, double*) {
  throw SolverError("ContactSystem: fixed_step called on a system without one (use_fixed_step "
                    "returned false)",
                    "NOT_AVAILABLE");
}

}  // namespace modalcpp
