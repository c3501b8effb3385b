#include "modalcpp/core/validation.hpp"

#include <cmath>
#include <sstream>

#include "modalcpp/core/ranges.hpp"

namespace modalcpp::check {

void fail(const std::string& name, const std::string& what) {
  throw InvalidArgument(name + ": " + what);
}

void finite(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a) {
  if (!a.allFinite()) {
    fail(name, "contains NaN or infinity; pass finite values only");
  }
}

void finite(const std::string& name, double value) {
  if (!std::isfinite(value)) fail(name, "must be finite, got " + std::to_string(value));
}

void positive(const std::string& name, double value) {
  finite(name, value);
  if (!(value > 0.0)) {
    std::ostringstream s;
    s << "must be positive, got " << value;
    fail(name, s.str());
  }
}

void non_negative(const std::string& name, double value) {
  finite(name, value);
  if (value < 0.0) {
    std::ostringstream s;
    s << "must be non-negative, got " << value;
    fail(name, s.str());
  }
}

void non_negative(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v) {
  finite(name, v);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (v[i] < 0.0) {
      std::ostringstream s;
      s << "must be non-negative, got " << v[i] << " at index " << i;
      fail(name, s.str());
    }
  }
}

namespace {
// A value as people read it (6 significant digits), with all 17 when those would print it
// equal to a bound it is outside of.
std::string format_number(double v, double lo, double hi) {
  auto fmt = [](double x, int digits) {
    std::ostringstream s;
    s.precision(digits);
    s << x;
    return s.str();
  };
  const std::string shortv = fmt(v, 6);
  if ((shortv == fmt(lo, 6) && v != lo) || (shortv == fmt(hi, 6) && v != hi)) return fmt(v, 17);
  return shortv;
}

std::string with_unit(const std::string& number, const char* unit) {
  return (unit == nullptr || *unit == '\0') ? number : number + " " + unit;
}

bool inside(double v, const PhysicalRange& r) {
  return (r.lo_open ? v > r.lo : v >= r.lo) && v <= r.hi;
}

[[noreturn]] void out_of_range(const std::string& name, double value, const PhysicalRange& r,
                               const std::string& where) {
  std::ostringstream s;
  s << "must be in " << (r.lo_open ? "(" : "[") << format_number(r.lo, r.lo, r.hi) << ", "
    << format_number(r.hi, r.lo, r.hi) << "]" << ((r.unit && *r.unit) ? " " : "")
    << (r.unit ? r.unit : "") << " (" << r.what << "), got "
    << with_unit(format_number(value, r.lo, r.hi), r.unit) << where;
  fail(name, s.str());
}
}  // namespace

void in_range(const std::string& name, double value, const PhysicalRange& r) {
  finite(name, value);
  if (!inside(value, r)) out_of_range(name, value, r, "");
}

void in_range(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v,
              const PhysicalRange& r) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!inside(v[i], r)) {
      out_of_range(name, v[i], r, " at index " + std::to_string(i));
    }
  }
}

void square(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a) {
  if (a.rows() != a.cols() || a.rows() == 0) {
    std::ostringstream s;
    s << "must be a non-empty square matrix, got shape (" << a.rows() << ", " << a.cols()
      << ")";
    fail(name, s.str());
  }
}

void symmetric(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a,
               double rtol) {
  const double scale = a.cwiseAbs().maxCoeff();
  const double asym = (a - a.transpose()).cwiseAbs().maxCoeff();
  if (asym > rtol * scale) {
    std::ostringstream s;
    s << "must be symmetric: max |A - A^T| = " << asym << " exceeds " << rtol
      << " * max |A| = " << rtol * scale << "; symmetrise it, e.g. (A + A^T) / 2";
    fail(name, s.str());
  }
}

void size(const std::string& name, Eigen::Index actual, Eigen::Index expected,
          const std::string& expected_what) {
  if (actual != expected) {
    std::ostringstream s;
    s << "has length " << actual << " but must have length " << expected << " ("
      << expected_what << ")";
    fail(name, s.str());
  }
}

void times(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& t) {
  if (t.size() == 0) fail(name, "must be a non-empty 1-D array of times");
  finite(name, t);
}

void increasing(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Index min_size) {
  if (x.size() < min_size) {
    fail(name, "needs at least " + std::to_string(min_size) + " samples, got " +
                   std::to_string(x.size()));
  }
  finite(name, x);
  for (Eigen::Index i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) {
      std::ostringstream s;
      s << "must be strictly increasing, but x[" << i << "] = " << x[i] << " <= x["
        << i - 1 << "] = " << x[i - 1];
      fail(name, s.str());
    }
  }
}

}  // namespace modalcpp::check
