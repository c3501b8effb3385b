#include "modal/shift_invert_lanczos.hpp"

#include <time.h>  // clock_gettime (POSIX)

namespace modalcpp::detail {

Eigen::VectorXd seeded_vector(Eigen::Index n, std::uint64_t seed) {
  std::uint64_t s = 0x9E3779B97F4A7C15ull * (seed + 1);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    v[i] = static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0) - 0.5;
  }
  return v;
}

void fix_sign(Eigen::Ref<Eigen::VectorXd> v) {
  const double largest = v.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::abs(v[i]) >= largest * (1.0 - 1e-9)) {
      if (v[i] < 0.0) v = -v;
      return;
    }
  }
}

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double thread_cpu_seconds() {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0) return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
#endif
  return 0.0;
}

}  // namespace modalcpp::detail
