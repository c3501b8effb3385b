#include "modalcpp/track/lumped_track.hpp"

#include <sstream>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

LumpedTrack::LumpedTrack(double mass_, double stiffness_, double damping_)
    : mass(mass_), stiffness(stiffness_), damping(damping_) {
  check::positive("mass", mass);
  check::positive("stiffness", stiffness);
  check::non_negative("damping", damping);
}

TrackStateSpace LumpedTrack::state_space() const {
  // The members are public: check again in case they were changed after construction.
  check::positive("mass", mass);
  check::positive("stiffness", stiffness);
  check::non_negative("damping", damping);
  TrackStateSpace ss;
  ss.A.resize(2, 2);
  ss.A << 0.0, 1.0, -stiffness / mass, -damping / mass;
  ss.B.resize(2);
  ss.B << 0.0, 1.0 / mass;
  ss.C.resize(2);
  ss.C << 1.0, 0.0;
  return ss;
}

std::string LumpedTrack::describe() const {
  std::ostringstream s;
  s << "LumpedTrack(mass=" << mass << " kg, stiffness=" << stiffness
    << " N/m, damping=" << damping << " N s/m)";
  return s.str();
}

}  // namespace modalcpp
