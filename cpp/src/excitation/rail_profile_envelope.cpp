// Exact upper envelope of circles of radius R centred on a piecewise-linear rail
// profile: h(x) = max over profile points p with |p.x - x| <= R of
// p.z + sqrt(R^2 - (x - p.x)^2); the excitation is r = R - h.
//
// Method. For segment k from P to Q (angle theta, s = sin, c = cos) the maximum over its
// points is S_k(x): the arc of radius R around P on [P.x - R, P.x - R s], the segment
// offset by R along its upward normal on [P.x - R s, Q.x - R s], and the arc around Q
// on [Q.x - R s, Q.x + R] (-inf outside). For a point p left of a point q the difference
// f_q(x) - f_p(x) of their circles increases with x (sqrt(R^2 - u^2) is concave), so for
// segments a < b the set {x : S_b(x) >= S_a(x)} is an up-set [c_ab, +inf): the S_k
// behave as pseudo-lines ordered by k. Their upper envelope is built with one stack
// sweep (each segment pushed and popped at most once, O(n)), as for the convex hull of
// lines sorted by slope. The result is a list of line and arc pieces, exact up to
// rounding in the crossover abscissae.
//
// Tangential joins (an offset segment meeting the arc around one of its own end
// vertices: a convex corner) are recognised structurally and never reported as
// breakpoints; any other join whose slope jumps by more than 1e-12 (1 + |slope|) (or
// the caller's min_slope_jump, if larger) is.
#include <algorithm>
#include <cmath>

#include "excitation/terms.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::excitation_detail {
namespace {

constexpr double kSlopeJumpTolerance = 1e-12;

struct Segment {
  int v0 = 0, v1 = 0;  // vertex indices, v1 = v0 + 1
  bool vertical = false;
  int top = 0;            // vertical wall: the higher vertex
  double s = 0.0, t = 0.0;  // sin and tan of the segment angle
  double xa = 0.0, xb = 0.0;  // x-range of the offset (line) piece
  double ha = 0.0;            // h at xa on the offset line
  double lo = 0.0, hi = 0.0;  // domain of S_k
};

// An analytic element of the envelope: the arc around a vertex, or a segment's offset.
struct Element {
  bool arc = true;
  int index = 0;  // vertex (arc) or segment (line)
  bool operator==(const Element& o) const { return arc == o.arc && index == o.index; }
};

struct Span {
  double lo, hi;
  Element e;
};

class EnvelopeBuilder {
 public:
  EnvelopeBuilder(const std::vector<double>& x, const std::vector<double>& z, double R)
      : x_(x), z_(z), R_(R) {
    const int n = static_cast<int>(x_.size());
    seg_.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i + 1 < n; ++i) {
      const double dx = x_[i + 1] - x_[i];
      const double dz = z_[i + 1] - z_[i];
      if (dx == 0.0 && dz == 0.0) continue;  // repeated point
      Segment g;
      g.v0 = i;
      g.v1 = i + 1;
      if (dx == 0.0) {
        g.vertical = true;
        g.top = dz > 0.0 ? i + 1 : i;
        g.lo = x_[i] - R_;
        g.hi = x_[i] + R_;
      } else {
        const double len = std::hypot(dx, dz);
        g.s = dz / len;
        g.t = dz / dx;
        g.xa = x_[i] - R_ * g.s;
        g.xb = x_[i + 1] - R_ * g.s;
        g.ha = z_[i] + R_ * (dx / len);
        g.lo = x_[i] - R_;
        g.hi = x_[i + 1] + R_;
      }
      seg_.push_back(g);
    }
  }

  std::shared_ptr<const PiecewiseTerm> build(double clip_lo, double clip_hi,
                                             double min_slope_jump, double origin) const;

 private:
  double h(const Element& e, double x) const {
    if (e.arc) {
      const double u = x - x_[e.index];
      const double q = (R_ - u) * (R_ + u);
      return z_[e.index] + (q > 0.0 ? std::sqrt(q) : 0.0);
    }
    const Segment& g = seg_[e.index];
    return g.ha + g.t * (x - g.xa);
  }

  // The pieces of S_k (up to 3).
  int spans(int k, Span out[3]) const {
    const Segment& g = seg_[k];
    if (g.vertical) {
      out[0] = {g.lo, g.hi, {true, g.top}};
      return 1;
    }
    out[0] = {g.lo, g.xa, {true, g.v0}};
    out[1] = {g.xa, g.xb, {false, k}};
    out[2] = {g.xb, g.hi, {true, g.v1}};
    return 3;
  }

  static Element element_at(const Span* sp, int n, double x) {
    for (int i = 0; i + 1 < n; ++i) {
      if (x < sp[i].hi) return sp[i].e;
    }
    return sp[n - 1].e;
  }

  // Line element of segment k and the arc around one of its end vertices: tangent at
  // xa (start vertex) or xb (end vertex), the arc below the line elsewhere.
  bool incident(const Element& a, const Element& b, double* tangent_x) const {
    if (a.arc == b.arc) return false;
    const Element& line = a.arc ? b : a;
    const Element& arc = a.arc ? a : b;
    const Segment& g = seg_[line.index];
    if (arc.index == g.v0) {
      *tangent_x = g.xa;
      return true;
    }
    if (arc.index == g.v1) {
      *tangent_x = g.xb;
      return true;
    }
    return false;
  }

  // Smallest x in [t0, t1] with h(eb, x) >= h(ea, x); false if none.
  bool first_nonnegative(const Element& ea, const Element& eb, double t0, double t1,
                         double* x) const;
  // c_ab = inf {x : S_b(x) >= S_a(x)} for a < b.
  double crossover(int a, int b) const;

  const std::vector<double>& x_;
  const std::vector<double>& z_;
  double R_;
  std::vector<Segment> seg_;
};

bool EnvelopeBuilder::first_nonnegative(const Element& ea, const Element& eb, double t0,
                                        double t1, double* x) const {
  if (ea == eb) {
    *x = t0;
    return true;
  }
  double xt = 0.0;
  if (incident(ea, eb, &xt)) {
    if (!eb.arc) {  // the line is above the arc
      *x = t0;
      return true;
    }
    if (xt >= t0 && xt <= t1) {  // the arc only touches the line at its tangent point
      *x = xt;
      return true;
    }
    return false;
  }
  double f0 = h(eb, t0) - h(ea, t0);
  if (f0 >= 0.0) {
    *x = t0;
    return true;
  }
  double f1 = h(eb, t1) - h(ea, t1);
  if (f1 < 0.0) return false;
  if (!ea.arc && !eb.arc) {  // both lines: the difference is linear
    const double c = t0 + (t1 - t0) * (-f0 / (f1 - f0));
    *x = std::min(std::max(c, t0), t1);
    return true;
  }
  // Illinois regula falsi with bisection safeguard; keeps f(lo) < 0 <= f(hi).
  double lo = t0, hi = t1;
  int side = 0;
  for (int it = 0; it < 400; ++it) {
    double m = lo + (hi - lo) * (-f0 / (f1 - f0));
    if (it % 4 == 3 || !(m > lo && m < hi)) m = 0.5 * (lo + hi);
    if (!(m > lo && m < hi)) break;  // adjacent doubles
    const double fm = h(eb, m) - h(ea, m);
    if (fm >= 0.0) {
      hi = m;
      f1 = fm;
      if (side == 1) f0 *= 0.5;
      side = 1;
      if (fm == 0.0) break;
    } else {
      lo = m;
      f0 = fm;
      if (side == -1) f1 *= 0.5;
      side = -1;
    }
  }
  *x = hi;
  return true;
}

double EnvelopeBuilder::crossover(int a, int b) const {
  const double lo = seg_[b].lo;
  const double hi = seg_[a].hi;
  if (!(lo < hi)) return hi;
  Span sa[3], sb[3];
  const int na = spans(a, sa);
  const int nb = spans(b, sb);
  double cuts[10];
  int nc = 0;
  cuts[nc++] = lo;
  for (int i = 0; i < na; ++i) {
    if (sa[i].hi > lo && sa[i].hi < hi) cuts[nc++] = sa[i].hi;
  }
  for (int i = 0; i < nb; ++i) {
    if (sb[i].hi > lo && sb[i].hi < hi) cuts[nc++] = sb[i].hi;
  }
  cuts[nc++] = hi;
  for (int i = 1; i < nc; ++i) {  // insertion sort of at most 8 values
    const double v = cuts[i];
    int j = i;
    for (; j > 0 && cuts[j - 1] > v; --j) cuts[j] = cuts[j - 1];
    cuts[j] = v;
  }
  for (int i = 0; i + 1 < nc; ++i) {
    const double t0 = cuts[i], t1 = cuts[i + 1];
    if (!(t1 > t0)) continue;
    const double mid = 0.5 * (t0 + t1);
    double c = 0.0;
    if (first_nonnegative(element_at(sa, na, mid), element_at(sb, nb, mid), t0, t1, &c)) {
      return c;
    }
  }
  return hi;
}

std::shared_ptr<const PiecewiseTerm> EnvelopeBuilder::build(double clip_lo, double clip_hi,
                                                           double min_slope_jump,
                                                           double origin) const {
  struct Entry {
    int seg;
    double from;
  };
  std::vector<Entry> stack;
  stack.reserve(seg_.size());
  const int ns = static_cast<int>(seg_.size());
  for (int m = 0; m < ns; ++m) {
    double from = seg_[m].lo;
    while (!stack.empty()) {
      const double c = crossover(stack.back().seg, m);
      if (c <= stack.back().from) {
        stack.pop_back();
        continue;
      }
      from = c;
      break;
    }
    stack.push_back({m, from});
  }

  // Emit the elements of each stack entry on its interval, clipped; merge repeats.
  std::vector<Span> out;
  out.reserve(3 * stack.size());
  for (std::size_t i = 0; i < stack.size(); ++i) {
    const double from = std::max(stack[i].from, clip_lo);
    const double to =
        std::min(i + 1 < stack.size() ? stack[i + 1].from : seg_[stack[i].seg].hi, clip_hi);
    if (!(to > from)) continue;
    Span sp[3];
    const int n = spans(stack[i].seg, sp);
    for (int j = 0; j < n; ++j) {
      const double lo = std::max(sp[j].lo, from);
      const double hi = std::min(sp[j].hi, to);
      if (!(hi > lo)) continue;
      if (!out.empty() && out.back().e == sp[j].e && out.back().hi == lo) {
        out.back().hi = hi;
      } else {
        out.push_back({lo, hi, sp[j].e});
      }
    }
  }

  // No piece: the profile and its extension by 2 R collapsed onto one abscissa in double
  // precision (coordinates ~1e16 times R). The factories refuse such positions (the range
  // of validity), so this guards the builder rather than reports an input.
  if (out.empty()) {
    check::fail("x", "the rail profile's extent vanishes in double precision (positions too "
                     "far from the origin for the wheel radius); move it nearer to x = 0");
  }
  std::vector<double> starts;
  std::vector<Piece> pieces;
  std::vector<double> breakpoints;
  starts.reserve(out.size() + 1);
  pieces.reserve(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Span& sp = out[i];
    Piece p;
    if (sp.e.arc) {
      p.kind = Piece::Kind::arc;
      p.c0 = R_ - z_[sp.e.index];
      p.c1 = R_;
      p.c2 = x_[sp.e.index];
    } else {
      p.kind = Piece::Kind::poly;
      p.c0 = R_ - h(sp.e, sp.lo);
      p.c1 = -seg_[sp.e.index].t;
    }
    if (i > 0) {
      double xt = 0.0;
      if (!incident(out[i - 1].e, sp.e, &xt)) {
        double sl = 0.0, sr = 0.0;
        const Piece& prev = pieces.back();
        const double rl = prev.eval(sp.lo, starts.back(), sl);
        const double rr = p.eval(sp.lo, sp.lo, sr);
        const double scale = 1.0 + std::max(std::fabs(sl), std::fabs(sr));
        const bool value_jump = std::fabs(rr - rl) > 1e-12 * R_;
        const double tolerance = std::max(kSlopeJumpTolerance * scale, min_slope_jump);
        if (value_jump || !(std::fabs(sr - sl) <= tolerance)) {
          breakpoints.push_back(sp.lo);
        }
      }
    }
    starts.push_back(sp.lo);
    pieces.push_back(p);
  }
  starts.push_back(out.back().hi);
  return std::make_shared<const PiecewiseTerm>(std::move(starts), std::move(pieces),
                                               std::move(breakpoints), origin);
}

}  // namespace

std::shared_ptr<const PiecewiseTerm> rail_profile_envelope(const std::vector<double>& x,
                                                           const std::vector<double>& z,
                                                           double wheel_radius,
                                                           double min_slope_jump,
                                                           double origin) {
  const double R = wheel_radius;
  // Extend the profile level by 2R at both ends: beyond R from the data the envelope is
  // then the level offset z_end + R, and we clip at 1.5 R (held constant outside).
  std::vector<double> xe, ze;
  xe.reserve(x.size() + 2);
  ze.reserve(x.size() + 2);
  xe.push_back(x.front() - 2.0 * R);
  ze.push_back(z.front());
  xe.insert(xe.end(), x.begin(), x.end());
  ze.insert(ze.end(), z.begin(), z.end());
  xe.push_back(x.back() + 2.0 * R);
  ze.push_back(z.back());
  const EnvelopeBuilder builder(xe, ze, R);
  return builder.build(x.front() - 1.5 * R, x.back() + 1.5 * R, min_slope_jump, origin);
}

}  // namespace modalcpp::excitation_detail
