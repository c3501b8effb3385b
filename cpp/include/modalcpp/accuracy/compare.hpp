#pragma once
// Accuracy checks: metrics of one ImpactResult against a reference (modalcpp/accuracy.hpp
// has the overview: units, common grids, references).
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "modalcpp/impact/impact_result.hpp"

namespace modalcpp::accuracy {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ------------------------------------------------------------------ compare

/// Differences b - a of one sampled quantity over the compared samples.
struct SeriesDifference {
  double max_abs = 0.0;  // max |b - a| (N or m)
  double rms_abs = 0.0;  // sqrt(mean (b - a)^2) over the compared samples (N or m)
  double scale = 0.0;    // normaliser: |a.peak_force| (force) or max |a| (displacements)
  // max_abs / scale and rms_abs / scale (0 when the difference is 0, +inf when the
  // difference is not 0 but scale is).
  double max_rel = 0.0;
  double rms_rel = 0.0;
};

/// A run compared with a reference: force and displacement differences (N, m; relative ones dimensionless), peaks and contact losses.
struct Comparison {
  Eigen::Index samples = 0;  // samples of a compared
  double t_first = 0.0;      // s, first and last compared time (a's samples)
  double t_last = 0.0;
  // false: identical grids (same size, times equal within 1e-12 of the larger end
  // time), compared sample by sample. true: b was linearly interpolated onto a's times
  // within the overlap of the two spans (that adds an interpolation error of order
  // h^2 |f''| / 8 for b's sample spacing h); `note` says so.
  bool interpolated = false;
  std::string note;
  SeriesDifference force;               // N, scale |a.peak_force| (max |a.force| if 0)
  SeriesDifference wheel_displacement;  // m, scale max |a.wheel_displacement|
  SeriesDifference rail_displacement;   // m, scale max |a.rail_displacement|
  // Each result's own peak_force / peak_time (not resampled).
  double peak_force_a = 0.0;           // N
  double peak_force_b = 0.0;           // N
  double peak_force_difference = 0.0;  // N, b - a
  double peak_force_relative = 0.0;    // |b - a| / |a.peak_force| (as max_rel above)
  double peak_time_difference = 0.0;   // s, b - a
  // Contact-loss intervals.
  long contact_losses_a = 0;
  long contact_losses_b = 0;
  bool contact_losses_mismatch = false;  // counts differ
  // s: max over intervals of |start_b - start_a| and |end_b - end_a| when the counts
  // agree (0 when both have none); NaN on a mismatch.
  double contact_loss_time_difference = 0.0;
};

/// Metrics of b against the reference a. Both must have non-empty, finite, strictly
/// increasing times and finite force / wheel / rail samples of the same length
/// (InvalidArgument "a: ..." / "b: ..."); InvalidArgument "b: time spans do not overlap"
/// when no sample of a lies within b's span. compare(r, r) gives exact zeros.
Comparison compare(const ImpactResult& a, const ImpactResult& b);

}  // namespace modalcpp::accuracy
