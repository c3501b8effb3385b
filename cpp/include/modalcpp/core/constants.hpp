#pragma once
// Mathematical constants shared by the library (one definition; C++17 has no std::numbers).
#include <limits>

namespace modalcpp {
/// pi (dimensionless).
inline constexpr double kPi = 3.141592653589793238462643383279502884;
/// 2 pi (dimensionless; rad per cycle: omega = kTwoPi * f_hz).
inline constexpr double kTwoPi = 6.283185307179586476925286766559005768;
/// +infinity (IEEE 754), e.g. an error or a step that has no finite value.
inline constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace modalcpp
