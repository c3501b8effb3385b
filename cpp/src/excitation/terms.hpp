#pragma once
// Internal to modalcpp: the term types behind Excitation (see modalcpp/excitation.hpp).
// A term is immutable after construction; all per-evaluation state lives in the
// caller's hint (one std::size_t per term, held by Excitation::Cursor).
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace excitation_detail {
}  // namespace excitation_detail

struct ExcitationTerm {
  static constexpr std::size_t no_hint = std::numeric_limits<std::size_t>::max();

  virtual ~ExcitationTerm() = default;
  // r(x); writes dr/dx to `slope`. `hint` is this term's cursor slot (no_hint: none).
  // Must not allocate.
  virtual double eval(double x, std::size_t& hint, double& slope) const = 0;
  // Non-periodic terms: all breakpoints. Periodic terms: the occurrence nearest their
  // centre only.
  virtual void append_breakpoints(std::vector<double>& out) const = 0;
  // Periodic terms: every occurrence within [x_min, x_max]. Others: all breakpoints.
  virtual void append_breakpoints(double x_min, double x_max,
                                  std::vector<double>& out) const;
};

namespace excitation_detail {

using TermPtr = std::shared_ptr<const ExcitationTerm>;

// One analytic piece of a piecewise term, valid from `start` to the next piece's start.
//   poly: r = c0 + c1 t + c2 t^2 + c3 t^3, t = x - start
//   arc:  r = c0 - sqrt(c1^2 - (x - c2)^2)   (a circle of radius c1 centred at x = c2)
struct Piece {
  enum class Kind : unsigned char { poly, arc };
  Kind kind = Kind::poly;
  double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0;

  double eval(double x, double start, double& slope) const;
};

// Contiguous analytic pieces on [starts.front(), starts.back()], held at the end values
// (slope 0) outside. starts has pieces.size() + 1 strictly increasing entries.
// Local coordinates: starts, pieces and breakpoints are relative to `origin` (m), and a
// query x is evaluated at u = x - origin, so a feature built around 0 and placed at its
// position keeps its shape wherever x is representable (x - origin is exact near the
// feature); origin = 0 keeps the samples' own coordinates (bit for bit).
class PiecewiseTerm final : public ExcitationTerm {
 public:
  PiecewiseTerm(std::vector<double> starts, std::vector<Piece> pieces,
                std::vector<double> breakpoints, double origin = 0.0);

  double eval(double x, std::size_t& hint, double& slope) const override;
  void append_breakpoints(std::vector<double>& out) const override;

 private:
  std::size_t locate(double x) const;  // i with starts_[i] <= x < starts_[i + 1]

  std::vector<double> starts_;
  std::vector<Piece> pieces_;
  std::vector<double> breakpoints_;
  double origin_ = 0.0;
  double r_begin_ = 0.0, r_end_ = 0.0;
};

// r = amplitude sin(2 pi x / wavelength + phase).
class HarmonicTerm final : public ExcitationTerm {
 public:
  HarmonicTerm(double amplitude, double wavelength, double phase);
  double eval(double x, std::size_t& hint, double& slope) const override;
  void append_breakpoints(std::vector<double>& out) const override;

 private:
  double amplitude_, wavenumber_, phase_;
};

// New wheel flat: r(s) = R (1 - cos(beta - |s|/R)) for |s| < R beta, else 0, with
// s = x - position and beta = asin(l / (2R)). One breakpoint, at s = 0.
class NewFlatTerm final : public ExcitationTerm {
 public:
  NewFlatTerm(double length, double position, double wheel_radius);
  double eval(double x, std::size_t& hint, double& slope) const override;
  void append_breakpoints(std::vector<double>& out) const override;

 private:
  double radius_, beta_, position_, half_span_;
};

// base repeated with period `period` around `centre`: base is built around 0 (its
// features inside [-period/2, period/2), level at the same value at both ends), and x is
// evaluated as base(u - k period), u = x - centre, k the nearest whole number of periods.
class PeriodicTerm final : public ExcitationTerm {
 public:
  PeriodicTerm(TermPtr base, double centre, double period);
  double eval(double x, std::size_t& hint, double& slope) const override;
  void append_breakpoints(std::vector<double>& out) const override;
  void append_breakpoints(double x_min, double x_max,
                          std::vector<double>& out) const override;

 private:
  TermPtr base_;
  double centre_, period_;
  std::vector<double> base_breakpoints_;
};

// Exact upper envelope of circles of radius R rolling on the polyline (x[i], z[i]),
// held level at z.front() / z.back() outside; r = R - h. x must be non-decreasing; two
// equal consecutive x make a vertical wall (used internally for steps and gaps; a wall
// must be shorter than R where the wheel can reach its foot, or r jumps). No checks
// here: callers validate. Breakpoints: joins where the slope jumps by more than
// max(1e-12 (1 + |slope|), min_slope_jump); callers sampling a smooth curve pass a
// min_slope_jump above the angle between consecutive chords, so that only the kinks of
// the continuous curve's envelope are reported.
// The profile's x are in the term's local coordinates: the term is placed at `origin`
// (see PiecewiseTerm).
std::shared_ptr<const PiecewiseTerm> rail_profile_envelope(const std::vector<double>& x,
                                                           const std::vector<double>& z,
                                                           double wheel_radius,
                                                           double min_slope_jump = 0.0,
                                                           double origin = 0.0);

}  // namespace excitation_detail
}  // namespace modalcpp
