// Harmonic roughness r = A sin(2 pi x / lambda + phase).
#include <cmath>

#include "excitation/terms.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/excitation/excitation.hpp"

namespace modalcpp {
namespace excitation_detail {

HarmonicTerm::HarmonicTerm(double amplitude, double wavelength, double phase)
    : amplitude_(amplitude), wavenumber_(2.0 * kPi / wavelength), phase_(phase) {}

double HarmonicTerm::eval(double x, std::size_t& /*hint*/, double& slope) const {
  const double a = wavenumber_ * x + phase_;
  slope = amplitude_ * wavenumber_ * std::cos(a);
  return amplitude_ * std::sin(a);
}

void HarmonicTerm::append_breakpoints(std::vector<double>& /*out*/) const {}

}  // namespace excitation_detail

Excitation Excitation::harmonic(double amplitude, double wavelength, double phase) {
  check::in_range("amplitude", amplitude, ranges::harmonic_amplitude);
  check::in_range("wavelength", wavelength, ranges::wavelength);
  check::in_range("phase", phase, ranges::phase);
  Excitation e;
  e.terms_.push_back(
      std::make_shared<const excitation_detail::HarmonicTerm>(amplitude, wavelength, phase));
  return e;
}

}  // namespace modalcpp
