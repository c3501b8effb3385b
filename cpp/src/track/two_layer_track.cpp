// TwoLayerTrack: rail mass on a pad over a sleeper mass on ballast (paper's fourth-order
// equivalent track, its reference [3]).
#include <sstream>

#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/track/two_layer_track.hpp"

namespace modalcpp {

namespace {

void check_two_layer(double m_r, double k_p, double c_p, double m_s, double k_b, double c_b) {
  check::in_range("rail_mass", m_r, ranges::track_mass);
  check::in_range("pad_stiffness", k_p, ranges::track_stiffness);
  check::in_range("pad_damping", c_p, ranges::track_damping);
  check::in_range("sleeper_mass", m_s, ranges::track_mass);
  check::in_range("ballast_stiffness", k_b, ranges::track_stiffness);
  check::in_range("ballast_damping", c_b, ranges::track_damping);
}

}  // namespace

TwoLayerTrack::TwoLayerTrack(double rail_mass_, double pad_stiffness_, double pad_damping_,
                             double sleeper_mass_, double ballast_stiffness_,
                             double ballast_damping_)
    : rail_mass(rail_mass_),
      pad_stiffness(pad_stiffness_),
      pad_damping(pad_damping_),
      sleeper_mass(sleeper_mass_),
      ballast_stiffness(ballast_stiffness_),
      ballast_damping(ballast_damping_) {
  check_two_layer(rail_mass, pad_stiffness, pad_damping, sleeper_mass, ballast_stiffness,
                  ballast_damping);
}

TrackStateSpace TwoLayerTrack::state_space() const {
  // The members are public: check again in case they were changed after construction.
  check_two_layer(rail_mass, pad_stiffness, pad_damping, sleeper_mass, ballast_stiffness,
                  ballast_damping);
  const double mr = rail_mass, kp = pad_stiffness, cp = pad_damping;
  const double ms = sleeper_mass, kb = ballast_stiffness, cb = ballast_damping;
  // m_r x_r'' = f - k_p (x_r - x_s) - c_p (v_r - v_s)
  // m_s x_s'' = k_p (x_r - x_s) + c_p (v_r - v_s) - k_b x_s - c_b v_s
  TrackStateSpace ss;
  ss.A.resize(4, 4);
  ss.A << 0.0, 1.0, 0.0, 0.0,                               //
      -kp / mr, -cp / mr, kp / mr, cp / mr,                 //
      0.0, 0.0, 0.0, 1.0,                                   //
      kp / ms, cp / ms, -(kp + kb) / ms, -(cp + cb) / ms;
  ss.B.setZero(4);
  ss.B[1] = 1.0 / mr;
  ss.C.setZero(4);
  ss.C[0] = 1.0;
  return ss;
}

std::string TwoLayerTrack::describe() const {
  std::ostringstream s;
  s << "TwoLayerTrack(rail_mass=" << rail_mass << " kg, pad_stiffness=" << pad_stiffness
    << " N/m, pad_damping=" << pad_damping << " N s/m, sleeper_mass=" << sleeper_mass
    << " kg, ballast_stiffness=" << ballast_stiffness
    << " N/m, ballast_damping=" << ballast_damping << " N s/m)";
  return s.str();
}

EquivalentTrack TwoLayerTrack::equivalent() const {
  check_two_layer(rail_mass, pad_stiffness, pad_damping, sleeper_mass, ballast_stiffness,
                  ballast_damping);
  const double mr = rail_mass, kp = pad_stiffness, cp = pad_damping;
  const double ms = sleeper_mass, kb = ballast_stiffness, cb = ballast_damping;
  Eigen::VectorXd a(5), b(3);
  a << kp * kb,                                   // a0
      cp * kb + cb * kp,                          // a1
      mr * (kp + kb) + ms * kp + cp * cb,         // a2
      mr * (cp + cb) + ms * cp,                   // a3
      mr * ms;                                    // a4
  b << kp + kb, cp + cb, ms;
  return EquivalentTrack(a, b);
}

}  // namespace modalcpp
