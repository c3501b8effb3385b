#pragma once
// Exception types thrown by modalcpp. The Python bindings map InvalidArgument to
// ValueError and SolverError to modalcpp.SolverError; messages are the same words.
#include <stdexcept>
#include <string>

namespace modalcpp {

/// A caller passed something the library cannot use (shape, sign, NaN, ...).
/// The message names the argument, says what was wrong and what to do.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A numerical solver failed (CVODE flag, eigen-solver breakdown). The message names
/// the flag, the time reached and what to change.
class SolverError : public std::runtime_error {
 public:
  /// A failure with the solver's flag and the time reached (s).
  SolverError(const std::string& message, std::string flag = {}, double time = 0.0)
      : std::runtime_error(message), flag_(std::move(flag)), time_(time) {}
  /// The solver's flag (e.g. a CVODE flag name, "RK4_DIVERGED").
  const std::string& flag() const noexcept { return flag_; }
  /// The time reached (s).
  double time() const noexcept { return time_; }

 private:
  std::string flag_;
  double time_;
};

/// A long run stopped because its interrupt callback (Rk4Options::interrupt,
/// CvodeOptions::interrupt) returned true; flag "INTERRUPTED", time the time reached.
class Interrupted : public SolverError {
 public:
  /// A run stopped by its interrupt callback at time (s).
  Interrupted(const std::string& message, double time)
      : SolverError(message, "INTERRUPTED", time) {}
};

}  // namespace modalcpp
