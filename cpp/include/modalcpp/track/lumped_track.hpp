#pragma once
// The simplest track: one mass on a spring and a damper (modalcpp/track/state_space.hpp
// has the conventions).
#include <Eigen/Core>
#include <string>

#include "modalcpp/track/state_space.hpp"

namespace modalcpp {

/// One mass on a spring and a viscous damper to ground. States [x, v].
/// mass, stiffness > 0, damping >= 0 (checked on construction and in state_space(), since
/// the members are public).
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
