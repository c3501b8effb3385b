#pragma once
// The outgoing-wave square root of the rail's wave exponents (internal to track/).
#include <complex>

namespace modalcpp::detail {

/// sqrt with Re >= 0 and, on the branch cut (Re == 0, undamped waves), Im >= 0, so that
/// lambda = -sqrt(mu) = -i k (k > 0) is the outgoing wave e^{i (w t - k x)} for x > 0.
inline std::complex<double> outgoing_sqrt(std::complex<double> mu) {
  std::complex<double> r = std::sqrt(mu);
  if (std::real(r) == 0.0 && std::imag(r) < 0.0) r = -r;
  return r;
}

}  // namespace modalcpp::detail
