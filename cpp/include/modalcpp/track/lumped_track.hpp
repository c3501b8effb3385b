#pragma once
// The simplest track: one mass on a spring and a damper (modalcpp/track/state_space.hpp
// has the conventions).
#include <Eigen/Core>
#include <string>

#include "modalcpp/track/state_space.hpp"

namespace modalcpp {

/// One mass on a spring and a viscous damper to ground. States [x, v].
/// Ranges of validity (core/ranges.hpp): mass in [1, 1e5] kg, stiffness in [1e5, 1e12]
/// N/m, damping in [0, 1e8] N s/m (checked on construction and in state_space(), since
/// the members are public; InvalidArgument naming the member, its value and the range).
class LumpedTrack : public Track {
 public:
  /// One mass (kg) on a spring (N/m) and a damper (N s/m) to ground.
  LumpedTrack(double mass, double stiffness, double damping);
  /// Its state-space realisation.
  TrackStateSpace state_space() const override;
  /// A one-line description.
  std::string describe() const override;
  double mass, stiffness, damping;  // kg, N/m, N s/m
};

}  // namespace modalcpp
