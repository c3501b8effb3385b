// The exact circle envelope of Excitation::from_rail_profile against a brute-force
// evaluation of h(x) = max_xi [z(xi) + sqrt(R^2 - (x - xi)^2)], r = R - h.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "modalcpp/excitation/excitation.hpp"

using modalcpp::Excitation;

namespace {

struct Brute {
  double r;      // R - h
  double slope;  // dr/dx at the maximiser
};

// Brute force over every segment of the profile, extended level by `ext` at both ends.
// On one segment f(xi) = z(xi) + sqrt(R^2 - (x - xi)^2) is concave, so its maximum is
// at the stationary point xi = x + R sin(theta) clamped to the segment and to
// [x - R, x + R]. O(n) per x: a reference, not an algorithm.
Brute brute_force(const std::vector<double>& xs, const std::vector<double>& zs, double R,
                  double x, double ext = 10.0) {
  std::vector<double> X, Z;
  X.push_back(xs.front() - ext);
  Z.push_back(zs.front());
  X.insert(X.end(), xs.begin(), xs.end());
  Z.insert(Z.end(), zs.begin(), zs.end());
  X.push_back(xs.back() + ext);
  Z.push_back(zs.back());
  double best = -1e300, best_xi = 0.0;
  for (std::size_t k = 0; k + 1 < X.size(); ++k) {
    const double lo = std::max(X[k], x - R), hi = std::min(X[k + 1], x + R);
    if (lo > hi) continue;
    const double dx = X[k + 1] - X[k], dz = Z[k + 1] - Z[k];
    const double sin_t = dz / std::hypot(dx, dz);
    const double xi = std::min(std::max(x + R * sin_t, lo), hi);
    const double zi = Z[k] + dz * (xi - X[k]) / dx;
    const double u = x - xi;
    const double f = zi + std::sqrt(std::max(0.0, R * R - u * u));
    if (f > best) {
      best = f;
      best_xi = xi;
    }
  }
  const double u = x - best_xi;
  return {R - best, u / std::sqrt(R * R - u * u)};
}

double distance_to_nearest(const std::vector<double>& sorted, double x) {
  double d = 1e300;
  auto it = std::lower_bound(sorted.begin(), sorted.end(), x);
  if (it != sorted.end()) d = std::min(d, *it - x);
  if (it != sorted.begin()) d = std::min(d, x - *(it - 1));
  return d;
}

Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Random profile: spacings spread over three decades, heights from gentle roughness to
// steep steps comparable to R (so that the wheel bridges, lands and pivots).
void random_profile(std::mt19937& rng, int n, double scale_z, std::vector<double>& xs,
                    std::vector<double>& zs) {
  std::uniform_real_distribution<double> logdx(std::log(1e-3), std::log(0.3));
  std::normal_distribution<double> dz(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  xs.assign(1, -1.0);
  zs.assign(1, 0.0);
  for (int i = 1; i < n; ++i) {
    xs.push_back(xs.back() + std::exp(logdx(rng)));
    const double jump = uni(rng) < 0.1 ? 10.0 : 1.0;
    zs.push_back(zs.back() + scale_z * jump * dz(rng));
  }
  // Within the range of a rail surface height (|z| <= 1 m, core/ranges.hpp): the random
  // walk scaled down where it strays beyond 0.9 m (the envelope's exactness does not
  // depend on the scale).
  double zmax = 0.0;
  for (const double z : zs) zmax = std::max(zmax, std::fabs(z));
  if (zmax > 0.9) {
    for (double& z : zs) z *= 0.9 / zmax;
  }
}

}  // namespace

TEST(ExcitationEnvelope, BruteForceReferenceAgreesWithDenseSampling) {
  // The reference itself: dense sampling of xi in the max formula approaches it from
  // below (never above), within the sampling step times the local slope.
  const double R = 0.46;
  std::mt19937 rng(42);
  std::vector<double> xs, zs;
  random_profile(rng, 50, 3e-3, xs, zs);
  auto z_at = [&](double xi) {
    if (xi <= xs.front()) return zs.front();
    if (xi >= xs.back()) return zs.back();
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), xi) - xs.begin()) - 1;
    return zs[k] + (zs[k + 1] - zs[k]) * (xi - xs[k]) / (xs[k + 1] - xs[k]);
  };
  std::uniform_real_distribution<double> ux(xs.front() - 0.5, xs.back() + 0.5);
  for (int i = 0; i < 20; ++i) {
    const double x = ux(rng);
    const int m = 200000;
    double dense = -1e300;
    for (int j = 0; j <= m; ++j) {
      const double u = R * (2.0 * j / m - 1.0);
      dense = std::max(dense, z_at(x + u) + std::sqrt(std::max(0.0, R * R - u * u)));
    }
    const double exact = R - brute_force(xs, zs, R, x).r;
    EXPECT_LE(dense, exact + 1e-15);
    EXPECT_GT(dense, exact - 1e-6);
  }
}

TEST(ExcitationEnvelope, MatchesBruteForceOnRandomProfiles) {
  const double R = 0.46;
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<double> xs, zs;
    const double scale_z = trial % 3 == 0 ? 1e-4 : (trial % 3 == 1 ? 3e-3 : 3e-2);
    random_profile(rng, 60 + 20 * trial, scale_z, xs, zs);
    const Excitation e = Excitation::from_rail_profile(to_eigen(xs), to_eigen(zs), R);
    const std::vector<double> bps = e.breakpoints();
    std::uniform_real_distribution<double> ux(xs.front() - 1.0, xs.back() + 1.0);
    double max_err = 0.0, max_slope_err = 0.0;
    for (int i = 0; i < 3000; ++i) {
      const double x = ux(rng);
      const Brute b = brute_force(xs, zs, R, x);
      max_err = std::max(max_err, std::fabs(e.r(x) - b.r));
      // The slope is unique away from kinks (where two contacts tie).
      if (distance_to_nearest(bps, x) > 1e-6) {
        max_slope_err = std::max(max_slope_err, std::fabs(e.slope(x) - b.slope) /
                                                    (1.0 + std::fabs(b.slope)));
      }
    }
    EXPECT_LT(max_err, 1e-12) << "trial " << trial;
    EXPECT_LT(max_slope_err, 1e-9) << "trial " << trial;
    // Every reported breakpoint is a real kink: the brute-force slope jumps across it.
    for (const double b : bps) {
      const double sl = brute_force(xs, zs, R, b - 1e-7).slope;
      const double sr = brute_force(xs, zs, R, b + 1e-7).slope;
      EXPECT_GT(std::fabs(sr - sl), 1e-9) << "trial " << trial << " breakpoint " << b;
    }
  }
}

TEST(ExcitationEnvelope, SlopeIsContinuousExceptAtBreakpoints) {
  // Scan the envelope of a random profile finely: wherever the slope changes by much
  // more than its curvature allows between neighbouring samples, a breakpoint must lie
  // in between.
  const double R = 0.46;
  std::mt19937 rng(7);
  std::vector<double> xs, zs;
  random_profile(rng, 80, 3e-3, xs, zs);
  const Excitation e = Excitation::from_rail_profile(to_eigen(xs), to_eigen(zs), R);
  const std::vector<double> bps = e.breakpoints();
  ASSERT_FALSE(bps.empty());
  const int n = 400000;
  const double x0 = xs.front() - 1.0, x1 = xs.back() + 1.0, dx = (x1 - x0) / n;
  Excitation::Cursor c = e.make_cursor();
  double s_prev = 0.0;
  e.evaluate(x0, c, s_prev);
  int jumps = 0;
  for (int i = 1; i <= n; ++i) {
    const double x = x0 + i * dx;
    double s = 0.0;
    e.evaluate(x, c, s);
    // Arcs of radius R change slope by at most about dx / R (1 + s^2)^1.5.
    const double allowed = 10.0 * dx / R * std::pow(1.0 + s * s, 1.5) + 1e-12;
    if (std::fabs(s - s_prev) > allowed) {
      ++jumps;
      const auto it = std::lower_bound(bps.begin(), bps.end(), x - dx);
      EXPECT_TRUE(it != bps.end() && *it <= x) << "slope jump without breakpoint near " << x;
    }
    s_prev = s;
  }
  EXPECT_GT(jumps, 0);
}

TEST(ExcitationEnvelope, ConvexPolygonHasNoBreakpointsConcaveHasOnePerVertex) {
  const double R = 0.46;
  // A hump sampled as a polygon: every interior corner convex, every join there
  // tangential. Its ends rise from the level extension (concave corners): two kinks,
  // where the level line h = R meets the first (last) segment's offset line.
  std::vector<double> xs, zs;
  for (int i = 0; i <= 200; ++i) {
    const double x = -0.5 + 0.005 * i;
    xs.push_back(x);
    zs.push_back(0.002 * (1.0 - 4.0 * x * x));
  }
  const Excitation hump = Excitation::from_rail_profile(to_eigen(xs), to_eigen(zs), R);
  const std::vector<double> hb = hump.breakpoints();
  ASSERT_EQ(hb.size(), 2u);
  {
    const double dx = xs[1] - xs[0], dz = zs[1] - zs[0], len = std::hypot(dx, dz);
    const double s = dz / len, c = dx / len, t = dz / dx;
    const double x_kink = xs[0] - R * s + R * (1.0 - c) / t;  // R c + t (x - xa) = R
    EXPECT_NEAR(hb[0], x_kink, 1e-12);
    EXPECT_NEAR(hb[1], -x_kink, 1e-12);
  }
  EXPECT_NEAR(hump.r(0.0), -0.002, 1e-15);  // the top is a vertex; z + R above it
  // A gentle valley (curvature radius 1/(2 * 0.05) = 10 m > R): the wheel touches every
  // segment; the offset lines meet at one kink per interior vertex, slope jump = the
  // profile's slope change there.
  std::vector<double> zv;
  for (const double x : xs) zv.push_back(0.05 * x * x);
  const Excitation valley = Excitation::from_rail_profile(to_eigen(xs), to_eigen(zv), R);
  const std::vector<double> bps = valley.breakpoints();
  // 199 interior vertices; the ends, where the valley meets the level extension, are
  // convex corners (tangential arcs), not breakpoints.
  EXPECT_EQ(bps.size(), 199u);
  for (std::size_t i = 0; i < bps.size(); i += 37) {
    const double sl = valley.slope(bps[i] - 1e-9), sr = valley.slope(bps[i] + 1e-9);
    EXPECT_GT(std::fabs(sr - sl), 1e-5);
  }
}

TEST(ExcitationEnvelope, LevelProfileAndHeldEnds) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  const Eigen::VectorXd z = Eigen::VectorXd::Constant(5, 0.003);
  const Excitation e = Excitation::from_rail_profile(x, z, 0.46);
  for (const double xq : {-100.0, -0.3, 0.0, 0.4, 1.0, 2.0, 1e3}) {
    EXPECT_NEAR(e.r(xq), -0.003, 1e-16);
    EXPECT_EQ(e.slope(xq), 0.0);
  }
  EXPECT_TRUE(e.breakpoints().empty());
  // Different end heights: held at R - (z_end + R) = -z_end far away.
  Eigen::VectorXd z2 = z;
  z2[4] = 0.01;
  const Excitation e2 = Excitation::from_rail_profile(x, z2, 0.46);
  EXPECT_NEAR(e2.r(-5.0), -0.003, 1e-16);
  EXPECT_NEAR(e2.r(50.0), -0.01, 1e-16);
  EXPECT_EQ(e2.slope(50.0), 0.0);
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void time_profile(const char* name, const std::vector<double>& xs,
                  const std::vector<double>& zs, double R) {
  const Eigen::VectorXd x = to_eigen(xs), z = to_eigen(zs);
  const auto t0 = std::chrono::steady_clock::now();
  const Excitation e = Excitation::from_rail_profile(x, z, R);
  const double t = seconds_since(t0);
  std::printf("[ timing   ] %-44s n = %zu: %.4f s, %zu breakpoints\n", name, xs.size(), t,
              e.breakpoints().size());
  // (The time is printed, not asserted: speed belongs to benchmarks, and these machines
  // are shared.)
  // The big envelope is exact too: spot checks against the O(n) brute force.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(xs.front() - 0.5, xs.back() + 0.5);
  double max_err = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double xq = ux(rng);
    max_err = std::max(max_err, std::fabs(e.r(xq) - brute_force(xs, zs, R, xq).r));
  }
  EXPECT_LT(max_err, 1e-12) << name;
}

}  // namespace

TEST(ExcitationEnvelope, ProfilesOfOneHundredThousandSamplesAreExact) {
  const double R = 0.46;
  const int n = 100000;
  // Parabolic dipped joint (20 mrad) sampled at 1e-5 m (L = 0.5 m) and 1e-3 m (L = 50 m).
  for (const double L : {0.5, 50.0}) {
    const double d = 0.02 * L / 4.0;
    std::vector<double> xs(n), zs(n);
    for (int i = 0; i < n; ++i) {
      xs[i] = -L + 2.0 * L * i / (n - 1);
      const double w = 1.0 - std::fabs(xs[i]) / L;
      zs[i] = -d * w * w;
    }
    char name[64];
    std::snprintf(name, sizeof name, "parabolic dip, spacing %.0e m", 2.0 * L / (n - 1));
    time_profile(name, xs, zs, R);
  }
  // A narrow valley (bottom curvature radius 0.1 m < R: the wheel bridges it), 1e-5 m.
  {
    std::vector<double> xs(n), zs(n);
    for (int i = 0; i < n; ++i) {
      xs[i] = -0.5 + 1.0 * i / (n - 1);
      zs[i] = xs[i] * xs[i] / (2.0 * 0.1) - 0.625;  // within |z| <= 1 m (a shift: same envelope)
    }
    time_profile("valley z = x^2 / 0.2, spacing 1e-5 m", xs, zs, R);
  }
  // Random roughness (1 mm spacing, 0.1 mm steps): many short contacts and bridges.
  {
    std::mt19937 rng(99);
    std::normal_distribution<double> g(0.0, 1e-4);
    std::vector<double> xs(n), zs(n);
    double zc = 0.0;
    for (int i = 0; i < n; ++i) {
      xs[i] = 1e-3 * i;
      zc += g(rng);
      zs[i] = zc;
    }
    time_profile("random walk, spacing 1e-3 m", xs, zs, R);
  }
}
