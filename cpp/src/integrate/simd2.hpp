#pragma once
// Internal to modalcpp: two doubles at a time where the compiler offers vector extensions
// (GCC, Clang: SSE2 on x86-64, NEON on AArch64, scalar code elsewhere); plain loops
// otherwise. Element-wise IEEE arithmetic either way, so both give the same numbers.
// Used by the factored RK4 steps (factored_rk4_step.hpp, factored_modal_rk4_step.hpp).
#include <cstring>

namespace modalcpp::detail {

#if defined(__GNUC__) && !defined(MODALCPP_NO_VECTOR_EXTENSIONS)
#define MODALCPP_V2D 1
typedef double v2d __attribute__((vector_size(16)));
inline v2d load2(const double* p) {
  v2d r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void store2(double* p, v2d v) { std::memcpy(p, &v, sizeof v); }
inline v2d splat2(double x) { return v2d{x, x}; }
#endif

}  // namespace modalcpp::detail
