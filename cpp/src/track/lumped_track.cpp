#include "modalcpp/track/lumped_track.hpp"

#include <sstream>

#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {
void check_lumped(double mass, double stiffness, double damping) {
  check::in_range("mass", mass, ranges::track_mass);
  check::in_range("stiffness", stiffness, ranges::track_stiffness);
  check::in_range("damping", damping, ranges::track_damping);
}
}  // namespace

LumpedTrack::LumpedTrack(double mass_, double stiffness_, double damping_)
    : mass(mass_), stiffness(stiffness_), damping(damping_) {
  check_lumped(mass, stiffness, damping);
}

TrackStateSpace LumpedTrack::state_space() const {
  // The members are public: check again in case they were changed after construction.
  check_lumped(mass, stiffness, damping);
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
