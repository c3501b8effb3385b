// A term repeated with a fixed period (repeating wheel flats).
#include <cmath>
#include <sstream>
#include <utility>

#include "excitation/terms.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::excitation_detail {

namespace {
// Refuse windows that would list an absurd number of occurrences.
constexpr double kMaxOccurrences = 1e7;
}  // namespace

PeriodicTerm::PeriodicTerm(TermPtr base, double centre, double period)
    : base_(std::move(base)), centre_(centre), period_(period) {
  base_->append_breakpoints(base_breakpoints_);
}

double PeriodicTerm::eval(double x, std::size_t& hint, double& slope) const {
  const double u = x - centre_;
  const double k = std::floor(u / period_ + 0.5);
  return base_->eval(u - k * period_, hint, slope);
}

void PeriodicTerm::append_breakpoints(std::vector<double>& out) const {
  for (const double b : base_breakpoints_) out.push_back(centre_ + b);
}

void PeriodicTerm::append_breakpoints(double x_min, double x_max,
                                      std::vector<double>& out) const {
  if (base_breakpoints_.empty()) return;
  const double count = (x_max - x_min) / period_ * static_cast<double>(base_breakpoints_.size());
  if (count > kMaxOccurrences) {
    std::ostringstream s;
    s << "the window [x_min, x_max] spans " << (x_max - x_min) / period_
      << " periods of a repeating term; ask for at most " << kMaxOccurrences
      << " breakpoints at a time";
    check::fail("x_max", s.str());
  }
  for (const double b_local : base_breakpoints_) {
    const double b = centre_ + b_local;
    const double k_lo = std::ceil((x_min - b) / period_);
    const double k_hi = std::floor((x_max - b) / period_);
    for (double k = k_lo; k <= k_hi; k += 1.0) {
      const double v = b + k * period_;
      if (v >= x_min && v <= x_max) out.push_back(v);
    }
  }
}

}  // namespace modalcpp::excitation_detail
