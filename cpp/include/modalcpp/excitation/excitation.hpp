#pragma once
// The relative-displacement excitation r(x) of the impact model (paper Eq. 29): the
// wheel-centre trajectory over a rail (or wheel) irregularity, as a function of the
// rolling distance x (m). Sign convention (the library's, README): r > 0 when
// the wheel centre must go DOWN to stay in contact (a dip, a flat); a rail profile z(x)
// is positive UP.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

namespace modalcpp {

enum class Interpolation { linear, cubic };
enum class JointShape { parabolic, straight };

// Opaque piecewise/analytic term; defined in cpp/src/excitation*.cpp.
struct ExcitationTerm;

/// Ranges of validity of every factory (core/ranges.hpp; InvalidArgument naming the
/// argument, its value and the range): positions (joint and flat positions, the samples
/// x of a profile or trajectory) |x| <= 1e6 m; wheel_radius in [0.05, 2] m; rail profile
/// heights |z| <= 1 m, trajectory values |r| <= 10 m. Joints and flats are built around 0
/// and evaluated relative to their position, so they keep their shape (to round-off in
/// x itself) everywhere in that range.
class Excitation {
 public:
  /// A level rail: r = 0 everywhere, no breakpoints.
  Excitation();

  /// A trajectory given by samples (x strictly increasing, finite; r finite), held at
  /// its end values outside [x.front(), x.back()]. Linear interpolation kinks at every
  /// sample; those kinks are reported as breakpoints only when the slope changes by
  /// more than `kink_tolerance` (rad); cubic is a natural cubic spline (C2, no
  /// breakpoints inside). A slope change is measured as |atan(s_right) - atan(s_left)|;
  /// the ends are breakpoints when the end slope kinks against the held level (slope 0).
  /// Throws InvalidArgument (x, r, kink_tolerance, interpolation) on bad input.
  /// Ranges: |x| <= 1e6 m, |r| <= 10 m, kink_tolerance in [0, pi] rad.
  static Excitation from_trajectory(const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                                    Interpolation interpolation = Interpolation::linear,
                                    double kink_tolerance = 1e-9);

  /// Wheel-centre trajectory of a rigid wheel of radius `wheel_radius` (m) over the rail
  /// surface z(x) (m, positive up), taken as piecewise linear between samples and held
  /// at its end values outside the sampled range: the upper envelope of circles,
  /// h(x) = max_xi [z(xi) + sqrt(R^2 - (x - xi)^2)], r = R - h. Exact (lines offset by
  /// R along each segment's normal, arcs of radius R around convex corners);
  /// O(n log n) or better for n samples (one stack sweep, O(n): about 20 ms for 10^5
  /// samples). Breakpoints are the envelope's kinks: joins of two pieces whose slope
  /// jumps by more than 1e-12 (1 + |slope|) (concave corners, bridging contacts, a
  /// landing); the tangential joins of an offset segment and the arc around its own
  /// corner are not. Throws InvalidArgument (x, z, wheel_radius) on bad input.
  /// Ranges: |x| <= 1e6 m, |z| <= 1 m, wheel_radius in [0.05, 2] m.
  static Excitation from_rail_profile(const Eigen::VectorXd& x, const Eigen::VectorXd& z,
                                      double wheel_radius);

  /// Smooth roughness r(x) = amplitude * sin(2 pi x / wavelength + phase). Ranges:
  /// |amplitude| <= 0.1 m, wavelength in [1e-12, 1e4] m, |phase| <= 1e3 rad.
  static Excitation harmonic(double amplitude, double wavelength, double phase = 0.0);

  /// Rail joints, built as rail profiles and passed through from_rail_profile.
  /// Dipped joint of total angle 2*alpha = total_angle (rad) whose rail ends are bent
  /// down over half_length L (m) on each side of `position` (m):
  ///   parabolic: z = -d (1 - |x - x_j|/L)^2,  straight: z = -d (1 - |x - x_j|/L),
  ///   with d = total_angle * L / 4 (parabolic) or total_angle * L / 2 (straight).
  /// The straight V is exact (3 corners). The parabola is sampled with uniform chords of
  /// sag <= 1e-11 m (so r is within 1e-11 m of the continuous parabola's envelope), and
  /// only kinks of the continuous shape's envelope are breakpoints (the one at the
  /// bottom), not the tiny slope steps between chords.
  /// Ranges: total_angle in [0, 0.1] rad, half_length in [0.01, 10] m, |position| <=
  /// 1e6 m, wheel_radius in [0.05, 2] m.
  static Excitation dipped_joint(double total_angle, double half_length, double position,
                                 JointShape shape = JointShape::parabolic,
                                 double wheel_radius = 0.46);
  /// The rail surface z(x) (m, positive up) that dipped_joint builds its trajectory from,
  /// at the positions x (finite): the continuous shape above, zero beyond the bent ends.
  static Eigen::VectorXd dipped_joint_surface(double total_angle, double half_length,
                                              double position, JointShape shape,
                                              const Eigen::VectorXd& x);
  /// Rail surface steps by `height` (m, > 0 up, < 0 down) at `position`; |height| must
  /// be below wheel_radius. Up: an arc around the top corner from where it rises above
  /// the level (a breakpoint) to the upper level, r = -height after. Down: an arc around
  /// the corner until it lands on the lower level (a breakpoint). height = 0: level.
  /// Ranges: |height| <= 0.03 m (below the flange height), |position| <= 1e6 m,
  /// wheel_radius in [0.05, 2] m.
  static Excitation step_joint(double height, double position, double wheel_radius = 0.46);
  /// An open gap of `width` (m) centred at `position`, too deep for the wheel to touch:
  /// arcs around both corners meeting at a breakpoint in the middle, where
  /// r = R - sqrt(R^2 - width^2/4). Ranges: width in [1e-4, wheel_radius] m, |position|
  /// <= 1e6 m, wheel_radius in [0.05, 2] m.
  static Excitation gap_joint(double width, double position, double wheel_radius = 0.46);
  /// A wheel flat of chord `length` (m) whose centre meets the rail at rolling distance
  /// `position`. New flat (rounded = false): exact chord geometry, the centre pivots
  /// about the flat's corners, depth R - sqrt(R^2 - l^2/4). Rounded: the worn
  /// cosine shape z = -(d/2)(1 - cos(2 pi s / l)) on the wheel, through the envelope.
  /// With repeat = true it recurs every wheel circumference 2 pi R.
  /// Ranges: length in [1e-4, wheel_radius] m (the chord never reaches the diameter),
  /// |position| <= 1e6 m, wheel_radius in [0.05, 2] m.
  /// New flat: one breakpoint, at `position` (the slope
  /// jumps from +sin(beta) to -sin(beta), beta = asin(l / 2R)), r = 0 for
  /// |x - position| >= R beta. Rounded: the cosine dip is applied as a rail profile under
  /// the wheel; its middle is more curved than the wheel, so the wheel bridges it, r
  /// stays below d, and the contact jump across the middle is the one breakpoint.
  static Excitation wheel_flat(double length, double position, bool rounded = false,
                               double wheel_radius = 0.46, bool repeat = false);

  /// Sum of excitations (e.g. joint + roughness); breakpoints are merged.
  Excitation operator+(const Excitation& other) const;

  /// Evaluation. x in metres along the rail; r in metres; slope dimensionless (dr/dx).
  double r(double x) const;
  /// dr/dx (dimensionless) at x (m); the value right of a breakpoint at a breakpoint.
  double slope(double x) const;
  /// r (m) at each rolling distance of x (m).
  Eigen::VectorXd r(const Eigen::VectorXd& x) const;
  /// dr/dx (dimensionless) at each rolling distance of x (m).
  Eigen::VectorXd slope(const Eigen::VectorXd& x) const;

  /// Fast evaluation for monotone sweeps (time stepping): `cursor` caches the piece
  /// last used and makes a sequence of nearby queries O(1) amortised (arbitrary jumps
  /// fall back to a binary search and give the same result). A Cursor belongs to one
  /// thread; make one per simulation. The Excitation itself is immutable and may be
  /// shared between threads. r(x) and slope(x) throw InvalidArgument ("x") for a
  /// non-finite x; at a breakpoint they return the value and slope on its right.
  struct Cursor {
    std::vector<std::size_t> hint;
  };
  /// A cursor for fast sequential evaluation along increasing x.
  Cursor make_cursor() const;
  /// Returns r(x) and writes dr/dx to `slope_out`. No allocation. Throws
  /// InvalidArgument ("cursor") if `cursor` was not made by make_cursor() of an
  /// excitation with as many terms as this one, ("x") if x is not finite.
  double evaluate(double x, Cursor& cursor, double& slope_out) const;

  /// Sorted, unique positions x (m) where r or its slope jumps (kinks and jumps).
  /// For periodic terms (repeating flats) only those within [x_min, x_max] (every
  /// occurrence there); non-periodic terms contribute all their breakpoints, inside the
  /// window or not. x_min <= x_max, both finite (InvalidArgument otherwise, also when a
  /// window would list more than 1e7 periodic occurrences).
  std::vector<double> breakpoints(double x_min, double x_max) const;
  /// All breakpoints of non-periodic terms (what Python's `exc.breakpoints` shows), plus,
  /// for each periodic term, its occurrence nearest its `position` only (that of the
  /// period [position - pi R, position + pi R)).
  std::vector<double> breakpoints() const;

  /// Whether r = 0 everywhere (a level rail).
  bool is_level() const { return terms_.empty(); }

 private:
  std::vector<std::shared_ptr<const ExcitationTerm>> terms_;  // immutable, shareable
};

}  // namespace modalcpp
