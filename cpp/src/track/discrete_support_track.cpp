// DiscreteSupportTrack: Timoshenko rail FE on discrete pad-sleeper-ballast supports
// (see modalcpp/track/discrete_support_track.hpp).
#include "modalcpp/track/discrete_support_track.hpp"
#include "modalcpp/core/constants.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <sstream>

#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/track/timoshenko_interior.hpp"
#ifdef MODALCPP_DENSE_TRACK_MODES
#include "modalcpp/modal/modes.hpp"
#endif

namespace modalcpp {

namespace {
using Triplet = Eigen::Triplet<double, int>;

// The modal track's end margin, in sleeper bays (see modal_track()).
constexpr double kEndMarginBays = 3.0;

// The physical ranges of validity of the rail and the supports (core/ranges.hpp).
void check_ranges(const RailProperties& r, const SupportProperties& s) {
  check::in_range("rail.youngs_modulus", r.youngs_modulus, ranges::youngs_modulus);
  check::in_range("rail.shear_modulus", r.shear_modulus, ranges::shear_modulus);
  check::in_range("rail.density", r.density, ranges::density);
  check::in_range("rail.area", r.area, ranges::rail_area);
  check::in_range("rail.second_moment", r.second_moment, ranges::second_moment);
  check::in_range("rail.shear_coefficient", r.shear_coefficient, ranges::shear_coefficient);
  check::in_range("rail.loss_factor", r.loss_factor, ranges::loss_factor);
  check::in_range("support.pad_stiffness", s.pad_stiffness, ranges::track_stiffness);
  check::in_range("support.pad_loss_factor", s.pad_loss_factor, ranges::loss_factor);
  check::in_range("support.sleeper_mass", s.sleeper_mass, ranges::sleeper_mass);
  check::in_range("support.ballast_stiffness", s.ballast_stiffness, ranges::track_stiffness);
  check::in_range("support.ballast_loss_factor", s.ballast_loss_factor, ranges::loss_factor);
  check::in_range("support.sleeper_spacing", s.sleeper_spacing, ranges::sleeper_spacing);
}

SparseMatrix from_triplets(Eigen::Index n, const std::vector<Triplet>& t) {
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

// The band of modes: the one place that chooses the eigen-solver. Sparse shift-invert
// Lanczos with a Sturm count (sparse_modes.hpp); building with
// -DMODALCPP_DENSE_TRACK_MODES uses the dense solver instead (modes.hpp; a few thousand
// DOFs at most), a debugging fallback. Empty when no mode lies below max_omega (rad/s).
std::optional<SparseModes> band_modes(const SparseMatrix& mass, const SparseMatrix& stiffness,
                                      double max_omega) {
#ifdef MODALCPP_DENSE_TRACK_MODES
  ModeSelection sel;
  sel.max_omega = max_omega;
  const Modes d = solve_modes(Eigen::MatrixXd(mass), Eigen::MatrixXd(stiffness), sel);
  if (d.count() == 0) return std::nullopt;
  SparseSolveReport rep;
  rep.found = d.count();
  return SparseModes(d.omega(), d.shapes(), d.is_rigid(), Eigen::VectorXd::Zero(d.count()), rep,
                     mass, stiffness);
#else
  // The Sturm count first: the band solver refuses an empty band.
  if (count_eigenvalues_below(mass, stiffness, max_omega * max_omega) == 0) return std::nullopt;
  SparseModeOptions opt;
  opt.max_omega = max_omega;
  return solve_band_modes(mass, stiffness, opt);
#endif
}

}  // namespace

TimoshenkoSection rail_section(const RailProperties& rail) {
  return {rail.youngs_modulus, rail.shear_modulus, rail.density,
          rail.area,           rail.second_moment, rail.shear_coefficient};
}

double pinned_pinned_frequency_hz(const RailProperties& rail, double spacing) {
  rail.validate();
  check::positive("spacing", spacing);
  return timoshenko_simply_supported_omega(rail_section(rail), kPi / spacing) / (2.0 * kPi);
}

DiscreteSupportTrack::DiscreteSupportTrack(RailProperties rail, SupportProperties support,
                                           int bays, int elements_per_bay)
    : rail_(rail), support_(support), bays_(bays), epb_(elements_per_bay) {
  rail_.validate();
  support_.validate();
  check_ranges(rail_, support_);
  if (bays_ < 4) check::fail("bays", "must be >= 4, got " + std::to_string(bays_));
  if (epb_ < 1)
    check::fail("elements_per_bay", "must be >= 1, got " + std::to_string(epb_));
  if (static_cast<long long>(bays_) * epb_ > 2000000)
    check::fail("elements_per_bay", "bays * elements_per_bay must be <= 2e6");

  const Eigen::Index nodes = node_count(), n = dof_count();
  const double le = element_length();
  const TimoshenkoSection sec = rail_section(rail_);
  const Matrix4d ke = timoshenko_stiffness(sec, le);
  const Matrix4d me = timoshenko_mass(sec, le);
  std::vector<Triplet> tm, tk;
  tm.reserve(static_cast<std::size_t>(16 * (nodes - 1) + bays_ + 1));
  tk.reserve(static_cast<std::size_t>(16 * (nodes - 1)));
  for (Eigen::Index e = 0; e + 1 < nodes; ++e) {
    const int base = static_cast<int>(2 * e);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        tm.emplace_back(base + a, base + b, me(a, b));
        tk.emplace_back(base + a, base + b, ke(a, b));
      }
  }
  std::vector<Triplet> tp, tb;
  const double kp = support_.pad_stiffness, kb = support_.ballast_stiffness;
  for (int j = 0; j <= bays_; ++j) {
    const int w = 2 * j * epb_;
    const int s = static_cast<int>(sleeper_dof(j));
    tm.emplace_back(s, s, support_.sleeper_mass);
    tp.emplace_back(w, w, kp);
    tp.emplace_back(w, s, -kp);
    tp.emplace_back(s, w, -kp);
    tp.emplace_back(s, s, kp);
    tb.emplace_back(s, s, kb);
  }
  mass_ = from_triplets(n, tm);
  k_rail_ = from_triplets(n, tk);
  k_pad_ = from_triplets(n, tp);
  k_ballast_ = from_triplets(n, tb);
}

int DiscreteSupportTrack::elements_per_bay_for(BandLimit band, const RailProperties& rail,
                                               double spacing) {
  check::positive("spacing", spacing);
  rail.validate();
  const double c_s = std::sqrt(rail.shear_coefficient * rail.shear_modulus / rail.density);
  const double n = std::ceil(32.0 * band.frequency_hz() * spacing / c_s - 1e-9);
  if (!(n <= 1e6)) check::fail(band.name(), "asks for more than 1e6 elements per bay");
  return std::max(12, static_cast<int>(n));
}

double DiscreteSupportTrack::length() const { return bays_ * spacing(); }
double DiscreteSupportTrack::element_length() const { return spacing() / epb_; }
double DiscreteSupportTrack::shear_parameter() const {
  return timoshenko_shear_parameter(rail_section(rail_), element_length());
}
Eigen::Index DiscreteSupportTrack::node_count() const {
  return static_cast<Eigen::Index>(bays_) * epb_ + 1;
}
Eigen::Index DiscreteSupportTrack::dof_count() const { return 2 * node_count() + bays_ + 1; }
Eigen::Index DiscreteSupportTrack::sleeper_dof(int j) const {
  if (j < 0 || j > bays_)
    check::fail("j", "must be in [0, bays] = [0, " + std::to_string(bays_) + "], got " +
                         std::to_string(j));
  return 2 * node_count() + j;
}
std::vector<double> DiscreteSupportTrack::sleeper_positions() const {
  std::vector<double> x(static_cast<std::size_t>(bays_ + 1));
  for (int j = 0; j <= bays_; ++j) x[static_cast<std::size_t>(j)] = j * spacing();
  return x;
}
double DiscreteSupportTrack::default_excitation_origin() const {
  // Bay floor(bays / 4), but never inside the modal track's end margin of 3 bays.
  return (std::max(std::floor(bays_ / 4.0), kEndMarginBays) + 0.5) * spacing();
}

SparseMatrix DiscreteSupportTrack::stiffness() const {
  SparseMatrix k = k_rail_ + k_pad_;
  k += k_ballast_;
  return k;
}

Eigen::VectorXd DiscreteSupportTrack::load_vector(double x) const {
  check::finite("x", x);
  if (!(x >= 0.0 && x <= length())) {
    std::ostringstream s;
    s << "must lie on the rail, in [0, " << length() << "] m, got " << x << " m";
    check::fail("x", s.str());
  }
  const double le = element_length();
  const Eigen::Index ne = node_count() - 1;
  Eigen::Index e = static_cast<Eigen::Index>(std::floor(x / le));
  if (e > ne - 1) e = ne - 1;
  if (e < 0) e = 0;
  const double xi = std::min(1.0, std::max(0.0, x / le - static_cast<double>(e)));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dof_count());
  f.segment<4>(2 * e) = timoshenko_displacement_shapes(xi, le, shear_parameter());
  return f;
}

Eigen::VectorXd DiscreteSupportTrack::static_deflection(double x, double load) const {
  check::finite("load", load);
  const Eigen::VectorXd f = load * load_vector(x);
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(stiffness());
  if (ldlt.info() != Eigen::Success)
    throw SolverError("DiscreteSupportTrack: LDL^T factorisation of K failed", "ldlt", 0.0);
  return ldlt.solve(f);
}

Eigen::VectorXcd DiscreteSupportTrack::receptance(const Eigen::VectorXd& f_hz, double x) const {
  check::finite("f_hz", f_hz);
  check::non_negative("f_hz", f_hz);
  const Eigen::VectorXd nx = load_vector(x);
  using Complex = std::complex<double>;
  using CSparse = Eigen::SparseMatrix<Complex, Eigen::ColMajor, int>;
  const CSparse kc = k_rail_.cast<Complex>() * Complex(1.0, rail_.loss_factor) +
                     k_pad_.cast<Complex>() * Complex(1.0, support_.pad_loss_factor) +
                     k_ballast_.cast<Complex>() * Complex(1.0, support_.ballast_loss_factor);
  const CSparse mc = mass_.cast<Complex>();
  const Eigen::VectorXcd fc = nx.cast<Complex>();
  Eigen::SparseLU<CSparse, Eigen::COLAMDOrdering<int>> lu;
  bool analysed = false;
  Eigen::VectorXcd h(f_hz.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const double w = 2.0 * kPi * f_hz[i];
    CSparse d = kc - Complex(w * w, 0.0) * mc;
    d.makeCompressed();
    if (!analysed) {
      lu.analyzePattern(d);
      analysed = true;
    }
    lu.factorize(d);
    if (lu.info() != Eigen::Success) {
      std::ostringstream s;
      s << "DiscreteSupportTrack: complex LU of the dynamic stiffness failed at " << f_hz[i]
        << " Hz (" << lu.lastErrorMessage() << ")";
      throw SolverError(s.str(), "SparseLU", 0.0);
    }
    const Eigen::VectorXcd u = lu.solve(fc);
    h[i] = fc.dot(u);  // fc is real: conj() changes nothing
  }
  return h;
}

double DiscreteSupportTrack::static_flexibility(double x) const {
  const Eigen::VectorXd nx = load_vector(x);
  return nx.dot(static_deflection(x, 1.0));
}

double DiscreteSupportTrack::beam_static_flexibility(double x) const {
  const double fe = static_flexibility(x);  // checks x
  const double le = element_length();
  const double u = x / le;
  const double e = std::min(std::floor(u), static_cast<double>(node_count() - 2));
  const double xi = std::min(1.0, std::max(0.0, u - e));
  return fe + timoshenko_interior_flexibility(xi, le, shear_parameter(),
                                              rail_.youngs_modulus * rail_.second_moment, nullptr);
}

Eigen::MatrixXd DiscreteSupportTrack::residual_band(const Eigen::VectorXd& omega,
                                                    const Eigen::MatrixXd& shapes) const {
  const Eigen::Index n = dof_count(), nodes = node_count(), rows = 2 * nodes;
  check::size("shapes", shapes.rows(), n, "dof_count() rows");
  check::size("omega", omega.size(), shapes.cols(), "one per column of shapes");
  for (Eigen::Index k = 0; k < omega.size(); ++k)
    if (!(omega[k] > 0.0)) check::fail("omega", "must be > 0 (the track has no rigid modes)");
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(stiffness());
  if (ldlt.info() != Eigen::Success)
    throw SolverError("DiscreteSupportTrack: LDL^T factorisation of K failed", "ldlt", 0.0);
  // Columns of K^-1 for the rail DOFs, a block of nodes at a time: column 2 i + a gives
  // G(2 i + b, 2 i + a) for b = 0..3 (node i and node i + 1), i.e. band(2 i + a, b) by
  // symmetry.
  Eigen::MatrixXd band = Eigen::MatrixXd::Zero(rows, 4);
  const Eigen::Index block = 64;  // nodes per batch of right-hand sides
  for (Eigen::Index i0 = 0; i0 < nodes; i0 += block) {
    const Eigen::Index cnt = std::min(block, nodes - i0);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2 * cnt);
    for (Eigen::Index c = 0; c < 2 * cnt; ++c) rhs(2 * i0 + c, c) = 1.0;
    const Eigen::MatrixXd x = ldlt.solve(rhs);
    for (Eigen::Index c = 0; c < 2 * cnt; ++c) {
      const Eigen::Index r = 2 * i0 + c, base = r - r % 2;
      for (Eigen::Index b = 0; b < 4 && base + b < rows; ++b) band(r, b) = x(base + b, c);
    }
  }
  // Minus the modal part sum_k P(r, k) P(c, k) / omega_k^2.
  const Eigen::MatrixXd ps = shapes.topRows(rows) *
                             omega.array().square().inverse().matrix().asDiagonal();
  for (Eigen::Index r = 0; r < rows; ++r) {
    const Eigen::Index base = r - r % 2;
    for (Eigen::Index b = 0; b < 4 && base + b < rows; ++b)
      band(r, b) -= ps.row(r).dot(shapes.row(base + b));
  }
  return band;
}

ModalTrack DiscreteSupportTrack::modal_track(BandLimit limit, double excitation_origin,
                                             bool include_residual) const {
  check::finite("excitation_origin", excitation_origin);
  const std::optional<SparseModes> band = band_modes(mass_, stiffness(), limit.omega());
  if (!band || band->count() == 0) {
    std::ostringstream s;
    s << "gives no modes: the lowest track mode lies above " << limit.value() << " "
      << limit.unit() << "; raise " << limit.name();
    check::fail(limit.name(), s.str());
  }
  const SparseModes& modes = *band;
  const Eigen::Index m = modes.count();
  const Eigen::MatrixXd& p = modes.shapes();
  // Modal strain energy damping per part.
  const Eigen::MatrixXd kr_p = k_rail_ * p, kp_p = k_pad_ * p, kb_p = k_ballast_ * p;
  Eigen::VectorXd zeta(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double w2 = modes.omega()[k] * modes.omega()[k];
    const double e = rail_.loss_factor * p.col(k).dot(kr_p.col(k)) +
                     support_.pad_loss_factor * p.col(k).dot(kp_p.col(k)) +
                     support_.ballast_loss_factor * p.col(k).dot(kb_p.col(k));
    zeta[k] = e / (2.0 * w2);
  }
  const Eigen::Index rail_rows = 2 * node_count();
  // The residual band of K^-1 - P Omega^-2 P^T and the rail for the element-interior
  // corrections: together the contact point sees the continuous beam, not the mesh.
  Eigen::MatrixXd residual;
  std::optional<RailProperties> rail;
  if (include_residual) {
    residual = residual_band(modes.omega(), p);
    rail = rail_;
  }
  return ModalTrack(modes.omega(), zeta, p.topRows(rail_rows), element_length(),
                    shear_parameter(), excitation_origin, kEndMarginBays * spacing(),
                    std::move(residual), std::move(rail));
}

std::string DiscreteSupportTrack::describe() const {
  std::ostringstream s;
  s << "DiscreteSupportTrack(" << bays_ << " bays of " << spacing() << " m, " << epb_
    << " Timoshenko elements per bay, " << dof_count() << " DOFs, pads "
    << support_.pad_stiffness / 1e6 << " MN/m, sleepers " << support_.sleeper_mass
    << " kg, ballast " << support_.ballast_stiffness / 1e6 << " MN/m)";
  return s.str();
}

}  // namespace modalcpp
