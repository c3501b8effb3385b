#pragma once
// The top of a band of modes, given in either unit: the C++ form of the keyword pair
// max_omega / max_frequency_hz of docs/conventions.md ("a band's upper limit"), for the
// functions that take the band as an argument (FeWheel, DiscreteSupportTrack::modal_track,
// DiscreteSupportTrack::elements_per_bay_for). The option structs of the mode solvers
// (ModeSelection, SparseModeOptions) carry the same two names as fields.
#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

/// The upper limit of a band of modes: an angular frequency (rad/s) or a cyclic frequency
/// (Hz), remembered in the unit it was given in (and named so in error messages).
class BandLimit {
 public:
  /// A band up to `omega` (rad/s, > 0 and finite; InvalidArgument naming max_omega).
  static BandLimit max_omega(double omega) {
    check::positive("max_omega", omega);
    return BandLimit(omega, false);
  }
  /// A band up to `f_hz` (Hz, > 0 and finite; InvalidArgument naming max_frequency_hz).
  static BandLimit max_frequency_hz(double f_hz) {
    check::positive("max_frequency_hz", f_hz);
    return BandLimit(f_hz, true);
  }
  /// The limit in rad/s (2 pi f for a limit given in Hz).
  double omega() const { return in_hz_ ? kTwoPi * value_ : value_; }
  /// The limit in Hz (omega / (2 pi) for a limit given in rad/s).
  double frequency_hz() const { return in_hz_ ? value_ : value_ / kTwoPi; }
  /// The spelling it was given in, "max_omega" or "max_frequency_hz" (for messages).
  const char* name() const { return in_hz_ ? "max_frequency_hz" : "max_omega"; }
  /// The unit of that spelling, "rad/s" or "Hz".
  const char* unit() const { return in_hz_ ? "Hz" : "rad/s"; }
  /// The value as given (in unit()).
  double value() const { return value_; }

 private:
  BandLimit(double value, bool in_hz) : value_(value), in_hz_(in_hz) {}
  double value_;
  bool in_hz_;
};

}  // namespace modalcpp
