// Piecewise-analytic excitation term: evaluation with a per-cursor piece hint.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "excitation/terms.hpp"

namespace modalcpp {

void ExcitationTerm::append_breakpoints(double /*x_min*/, double /*x_max*/,
                                        std::vector<double>& out) const {
  append_breakpoints(out);
}

namespace excitation_detail {

double Piece::eval(double x, double start, double& slope) const {
  if (kind == Kind::poly) {
    const double t = x - start;
    slope = c1 + t * (2.0 * c2 + 3.0 * c3 * t);
    return c0 + t * (c1 + t * (c2 + t * c3));
  }
  const double u = x - c2;
  const double q = (c1 - u) * (c1 + u);
  const double s = q > 0.0 ? std::sqrt(q) : 0.0;
  slope = s > 0.0 ? u / s : std::copysign(std::numeric_limits<double>::infinity(), u);
  return c0 - s;
}

PiecewiseTerm::PiecewiseTerm(std::vector<double> starts, std::vector<Piece> pieces,
                             std::vector<double> breakpoints, double origin)
    : starts_(std::move(starts)),
      pieces_(std::move(pieces)),
      breakpoints_(std::move(breakpoints)),
      origin_(origin) {
  double slope = 0.0;
  r_begin_ = pieces_.front().eval(starts_.front(), starts_.front(), slope);
  const std::size_t last = pieces_.size() - 1;
  r_end_ = pieces_[last].eval(starts_[last + 1], starts_[last], slope);
}

std::size_t PiecewiseTerm::locate(double x) const {
  const auto end = starts_.begin() + static_cast<std::ptrdiff_t>(pieces_.size());
  const auto it = std::upper_bound(starts_.begin(), end, x);
  return static_cast<std::size_t>(it - starts_.begin()) - 1;
}

double PiecewiseTerm::eval(double x_global, std::size_t& hint, double& slope) const {
  const double x = x_global - origin_;  // exact for origin_ == 0
  const std::size_t n = pieces_.size();
  if (!(x >= starts_[0])) {
    slope = 0.0;
    return r_begin_;
  }
  if (x >= starts_[n]) {
    slope = 0.0;
    return r_end_;
  }
  // Here starts_[0] <= x < starts_[n].
  std::size_t i = hint;
  if (i >= n) {
    i = locate(x);
  } else if (x < starts_[i]) {
    i = (i > 0 && x >= starts_[i - 1]) ? i - 1 : locate(x);
  } else if (x >= starts_[i + 1]) {
    // Forward from the hint (monotone sweeps): gallop (bracket [i + 1, i + 1 + 2^k) by
    // doubling), then bisect inside the bracket. O(log of the distance walked), so a
    // coarse time step that skips many short pieces costs a few probes near the hint
    // rather than a search of the whole table; the piece found is the same (unique).
    std::size_t lo = i + 1;  // starts_[lo] <= x
    std::size_t width = 1;
    std::size_t hi = lo + width;  // first candidate with x < starts_[hi]
    while (hi < n && x >= starts_[hi]) {
      lo = hi;
      width *= 2;
      hi = lo + width;
    }
    if (hi > n) hi = n;  // x < starts_[n] here
    const auto first = starts_.begin() + static_cast<std::ptrdiff_t>(lo);
    const auto last = starts_.begin() + static_cast<std::ptrdiff_t>(hi);
    i = static_cast<std::size_t>(std::upper_bound(first, last, x) - starts_.begin()) - 1;
  }
  hint = i;
  return pieces_[i].eval(x, starts_[i], slope);
}

void PiecewiseTerm::append_breakpoints(std::vector<double>& out) const {
  for (const double b : breakpoints_) out.push_back(origin_ + b);
}

}  // namespace excitation_detail
}  // namespace modalcpp
