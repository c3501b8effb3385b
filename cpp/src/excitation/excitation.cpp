// Excitation: a sum of immutable terms; evaluation, cursors and breakpoints.
#include "modalcpp/excitation/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "excitation/terms.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

Excitation::Excitation() = default;

Excitation Excitation::operator+(const Excitation& other) const {
  Excitation sum = *this;
  sum.terms_.insert(sum.terms_.end(), other.terms_.begin(), other.terms_.end());
  return sum;
}

Excitation::Cursor Excitation::make_cursor() const {
  return Cursor{std::vector<std::size_t>(terms_.size(), ExcitationTerm::no_hint)};
}

double Excitation::evaluate(double x, Cursor& cursor, double& slope_out) const {
  if (cursor.hint.size() != terms_.size()) {
    std::ostringstream s;
    s << "holds " << cursor.hint.size() << " hints but this excitation has "
      << terms_.size() << " terms; create it with make_cursor() of this excitation";
    check::fail("cursor", s.str());
  }
  if (!std::isfinite(x)) check::finite("x", x);
  double r = 0.0, slope = 0.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    double s = 0.0;
    r += terms_[i]->eval(x, cursor.hint[i], s);
    slope += s;
  }
  slope_out = slope;
  return r;
}

double Excitation::r(double x) const {
  if (!std::isfinite(x)) check::finite("x", x);
  double r = 0.0;
  for (const auto& term : terms_) {
    std::size_t hint = ExcitationTerm::no_hint;
    double s = 0.0;
    r += term->eval(x, hint, s);
  }
  return r;
}

double Excitation::slope(double x) const {
  if (!std::isfinite(x)) check::finite("x", x);
  double slope = 0.0;
  for (const auto& term : terms_) {
    std::size_t hint = ExcitationTerm::no_hint;
    double s = 0.0;
    term->eval(x, hint, s);
    slope += s;
  }
  return slope;
}

Eigen::VectorXd Excitation::r(const Eigen::VectorXd& x) const {
  check::finite("x", x);
  Cursor cursor = make_cursor();
  Eigen::VectorXd out(x.size());
  double s = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) out[i] = evaluate(x[i], cursor, s);
  return out;
}

Eigen::VectorXd Excitation::slope(const Eigen::VectorXd& x) const {
  check::finite("x", x);
  Cursor cursor = make_cursor();
  Eigen::VectorXd out(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) evaluate(x[i], cursor, out[i]);
  return out;
}

namespace {
std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}
}  // namespace

std::vector<double> Excitation::breakpoints(double x_min, double x_max) const {
  check::finite("x_min", x_min);
  check::finite("x_max", x_max);
  if (x_max < x_min) {
    std::ostringstream s;
    s << "must be >= x_min, got x_max = " << x_max << " < x_min = " << x_min;
    check::fail("x_max", s.str());
  }
  std::vector<double> out;
  for (const auto& term : terms_) term->append_breakpoints(x_min, x_max, out);
  return sorted_unique(std::move(out));
}

std::vector<double> Excitation::breakpoints() const {
  std::vector<double> out;
  for (const auto& term : terms_) term->append_breakpoints(out);
  return sorted_unique(std::move(out));
}

}  // namespace modalcpp
