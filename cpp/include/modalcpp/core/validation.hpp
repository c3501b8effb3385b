#pragma once
// Argument checks shared by the library. Each throws InvalidArgument with a message
// that starts with the argument's name.
#include <Eigen/Core>
#include <string>

#include "modalcpp/core/errors.hpp"

namespace modalcpp {
struct PhysicalRange;  // modalcpp/core/ranges.hpp
}  // namespace modalcpp

namespace modalcpp::check {

[[noreturn]] void fail(const std::string& name, const std::string& what);

/// InvalidArgument naming name unless every entry of a is finite.
void finite(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a);
/// InvalidArgument naming name unless value is finite.
void finite(const std::string& name, double value);
void positive(const std::string& name, double value);      ///< > 0 and finite
void non_negative(const std::string& name, double value);  ///< >= 0 and finite
/// InvalidArgument naming name unless every entry of v is >= 0 and finite.
void non_negative(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v);
/// InvalidArgument naming name unless a is square.
void square(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a);
/// Symmetric to a relative tolerance: max|A - A^T| <= rtol * max|A|.
void symmetric(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a,
               double rtol = 1e-10);
/// InvalidArgument naming name unless actual == expected (expected_what names the expected size).
void size(const std::string& name, Eigen::Index actual, Eigen::Index expected,
          const std::string& expected_what);
/// Inside the closed range [r.lo, r.hi] and finite, else InvalidArgument
///   "<name>: must be in [lo, hi] <unit> (<what>), got <value> <unit>".
void in_range(const std::string& name, double value, const PhysicalRange& r);
/// Every entry inside r (the message names the first one outside and its index).
void in_range(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v,
              const PhysicalRange& r);
/// 1-D array of finite values, non-empty.
void times(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& t);
/// Strictly increasing, finite, at least `min_size` samples.
void increasing(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Index min_size = 2);

}  // namespace modalcpp::check
