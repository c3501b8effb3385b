// MultiWheelModel: several wheels on one moving modal track (multi_wheel_model.hpp): the
// state, right-hand side, Jacobian and quiet start. The integrators' view (its Run,
// tolerances, stability limit) is in multi_wheel_run.cpp.
#include "modalcpp/impact/multi_wheel_model.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <sstream>

#include "integrate/recorder.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

// Lazily computed, then immutable; shared by copies of the model (same data).
struct MultiWheelModel::StabilityCache {
  std::once_flag once;
  Rk4StabilityLimit limit;
};

MultiWheelModel::MultiWheelModel(std::vector<ModalWheel> wheels, const Track& track,
                                 HertzContact contact, std::vector<Excitation> excitations,
                                 std::vector<double> loads, std::vector<double> offsets,
                                 double speed, double start)
    : wheels_(std::move(wheels)),
      contact_(contact),
      excitations_(std::move(excitations)),
      loads_(std::move(loads)),
      offsets_(std::move(offsets)),
      speed_(speed),
      start_(start) {
  const std::size_t nw = wheels_.size();
  if (nw == 0) check::fail("wheel", "must hold at least one wheel");
  const ModalTrack* mt = track.as_modal();
  if (mt == nullptr)
    check::fail("track", "must be a moving modal track (e.g. DiscreteSupportTrack.modal_track()) "
                         "for several wheels: the wheels couple through its modes");
  track_ = std::make_shared<const ModalTrack>(*mt);
  if (excitations_.size() == 1 && nw > 1) excitations_.assign(nw, excitations_[0]);
  if (excitations_.size() != nw)
    check::size("excitation", static_cast<Eigen::Index>(excitations_.size()),
                static_cast<Eigen::Index>(nw), "one per wheel (or one shared by all)");
  check::size("load", static_cast<Eigen::Index>(loads_.size()), static_cast<Eigen::Index>(nw),
              "one per wheel");
  check::size("offsets", static_cast<Eigen::Index>(offsets_.size()),
              static_cast<Eigen::Index>(nw), "one per wheel");
  for (double w : loads_) check::in_range("load", w, ranges::wheel_load);
  for (double o : offsets_) check::in_range("offsets", o, ranges::position);
  if (offsets_[0] != 0.0)
    check::fail("offsets", "offsets[0] must be 0 (the offsets are the wheels' positions "
                           "relative to the first), got " + std::to_string(offsets_[0]));
  check::in_range("speed", speed_, ranges::speed);
  check::in_range("start", start_, ranges::position);
  if (!(track_->length() > 2.0 * track_->end_margin())) {
    std::ostringstream msg;
    msg << "is too short for moving contact points: its rail of " << track_->length()
        << " m less an end margin of " << track_->end_margin()
        << " m at each end leaves no room; use a longer track or a smaller end_margin";
    check::fail("track", msg.str());
  }
  m_ = track_->mode_count();
  w2_ = track_->omega().array().square().matrix();
  c_ = (2.0 * track_->damping().array() * track_->omega().array()).matrix();
  Eigen::Index o = 0;
  for (std::size_t k = 0; k < nw; ++k) {
    offset_of_.push_back(o);
    o += 2 * wheels_[k].mode_count();
    const double x = track_->excitation_origin() + start_ + offsets_[k];
    if (!(x >= 0.0 && x <= track_->length())) {
      std::ostringstream msg;
      msg << "put wheel " << k << " at rail position " << x << " m, off the "
          << track_->length() << " m rail; change offsets, start or the track's "
          << "excitation_origin";
      check::fail("offsets", msg.str());
    }
    x0_.push_back(x);
  }
  offset_of_.push_back(o);
  n_ = o + 2 * m_;
  stability_ = std::make_shared<StabilityCache>();
}

MultiWheelModel::Point MultiWheelModel::contact_point(Eigen::Index k, double t, const double* s,
                                                      const double* phi_r,
                                                      Excitation::Cursor& cursor) const {
  const std::size_t kk = static_cast<std::size_t>(k);
  const ModalWheel& w = wheels_[kk];
  const double* y = s + offset_of_[kk];
  const Eigen::VectorXd& phi = w.contact_shapes();
  Point p{};
  for (Eigen::Index i = 0; i < w.mode_count(); ++i) p.wheel += phi[i] * y[i];
  const double* q = s + offset_of_.back();
  for (Eigen::Index i = 0; i < m_; ++i) p.rail += phi_r[i] * q[i];
  double slope;
  const Excitation& e = excitations_[kk];
  p.excitation = e.is_level() ? 0.0 : e.evaluate(start_ + offsets_[kk] + speed_ * t, cursor, slope);
  p.compression = p.wheel - p.rail - p.excitation;
  const double x = contact_position(k, t);
  const bool track_res = track_->has_residual_flexibility();
  if (!w.has_residual_flexibility() && !track_res) {
    p.force = contact_.force(p.compression);
    return p;
  }
  const double c_r = track_res ? track_->residual_at(x) : 0.0;
  const double W = loads_[kk];
  p.force = contact_.series_force(p.compression + W * w.load_residual_flexibility(),
                                  w.residual_flexibility() + c_r, &p.compression);
  p.wheel += w.residual_displacement(W, p.force);
  p.rail += c_r * p.force;
  return p;
}

double MultiWheelModel::contact_stiffness(Eigen::Index k, double t, const double* s,
                                          const double* phi_r, Excitation::Cursor& cursor) const {
  const ModalWheel& w = wheels_[static_cast<std::size_t>(k)];
  const Point p = contact_point(k, t, s, phi_r, cursor);
  double kc = contact_.stiffness(p.compression);
  if (w.has_residual_flexibility() || track_->has_residual_flexibility())
    kc = contact_.series_stiffness(p.compression, w.residual_flexibility() +
                                                      track_->residual_at(contact_position(k, t)));
  return kc;
}

void MultiWheelModel::rhs(double t, const double* s, double* ds, std::vector<double>& work) const {
  rhs(t, s, ds, work, nullptr, nullptr);
}

void MultiWheelModel::rhs(double t, const double* s, double* ds, std::vector<double>& work,
                          std::vector<Excitation::Cursor>* cursors, double* compressions) const {
  const std::size_t nw = wheels_.size();
  const Eigen::Index m = m_;
  if (work.size() < nw * static_cast<std::size_t>(m)) work.resize(nw * static_cast<std::size_t>(m));
  const double* q = s + offset_of_.back();
  const double* qd = q + m;
  double* dq = ds + offset_of_.back();
  double* dqd = dq + m;
  for (Eigen::Index i = 0; i < m; ++i) {
    dq[i] = qd[i];
    dqd[i] = -w2_[i] * q[i] - c_[i] * qd[i];
  }
  for (std::size_t k = 0; k < nw; ++k) {
    double* phi_r = work.data() + k * static_cast<std::size_t>(m);
    track_->shapes_at(contact_position(static_cast<Eigen::Index>(k), t), phi_r, nullptr);
    // Each wheel's own cursor (a cursor only speeds up the evaluation; any cursor gives
    // the same numbers), or a fresh one.
    Excitation::Cursor fresh;
    if (cursors == nullptr) fresh = excitations_[k].make_cursor();
    Excitation::Cursor& cursor = cursors != nullptr ? (*cursors)[k] : fresh;
    const Point p = contact_point(static_cast<Eigen::Index>(k), t, s, phi_r, cursor);
    if (compressions != nullptr) compressions[k] = p.compression;
    const ModalWheel& w = wheels_[k];
    const Eigen::Index o = offset_of_[k], nm = w.mode_count();
    const double* y = s + o;
    const double* yd = y + nm;
    double* dy = ds + o;
    double* dyd = dy + nm;
    const Eigen::VectorXd& phi = w.contact_shapes();
    const Eigen::VectorXd& psi = w.load_shapes();
    const Eigen::VectorXd& om = w.omega();
    const Eigen::VectorXd& z = w.damping();
    const double W = loads_[k];
    for (Eigen::Index i = 0; i < nm; ++i) {
      dy[i] = yd[i];
      dyd[i] = (phi[i] * (W - p.force) + W * (psi[i] - phi[i])) - 2.0 * z[i] * om[i] * yd[i] -
               om[i] * om[i] * y[i];
    }
    for (Eigen::Index i = 0; i < m; ++i) dqd[i] += p.force * phi_r[i];
  }
}

Eigen::VectorXd MultiWheelModel::rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  Eigen::VectorXd ds(n_);
  const Eigen::VectorXd sc = s;
  std::vector<double> work;
  rhs(t, sc.data(), ds.data(), work);
  return ds;
}

Eigen::VectorXd MultiWheelModel::contact_forces(double t,
                                                const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  const Eigen::VectorXd sc = s;
  Eigen::VectorXd f(wheel_count());
  for (Eigen::Index k = 0; k < wheel_count(); ++k) {
    const Eigen::VectorXd phi_r = track_->shapes_at(contact_position(k, t));
    Excitation::Cursor cursor = excitations_[static_cast<std::size_t>(k)].make_cursor();
    f[k] = contact_point(k, t, sc.data(), phi_r.data(), cursor).force;
  }
  return f;
}

double MultiWheelModel::compression(Eigen::Index k, double t, const double* s) const {
  const Eigen::VectorXd phi_r = track_->shapes_at(contact_position(k, t));
  Excitation::Cursor cursor = excitations_[static_cast<std::size_t>(k)].make_cursor();
  return contact_point(k, t, s, phi_r.data(), cursor).compression;
}

Eigen::VectorXd MultiWheelModel::compressions(double t,
                                              const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  const Eigen::VectorXd sc = s;
  Eigen::VectorXd d(wheel_count());
  for (Eigen::Index k = 0; k < wheel_count(); ++k) d[k] = compression(k, t, sc.data());
  return d;
}

Eigen::VectorXd MultiWheelModel::series_flexibilities(double t) const {
  check::finite("t", t);
  Eigen::VectorXd c(wheel_count());
  for (Eigen::Index k = 0; k < wheel_count(); ++k) {
    c[k] = wheels_[static_cast<std::size_t>(k)].residual_flexibility();
    if (track_->has_residual_flexibility()) c[k] += track_->residual_at(contact_position(k, t));
  }
  return c;
}

void MultiWheelModel::jacobian(double t, const double* s, double* jac, Eigen::Index ld,
                               double* ks, double* phis) const {
  const Eigen::Index n = n_, m = m_, qo = offset_of_.back();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) jac[i + j * ld] = 0.0;
  auto J = [&](Eigen::Index i, Eigen::Index j) -> double& { return jac[i + j * ld]; };
  for (Eigen::Index i = 0; i < m; ++i) {
    J(qo + i, qo + m + i) = 1.0;
    J(qo + m + i, qo + i) = -w2_[i];
    J(qo + m + i, qo + m + i) = -c_[i];
  }
  Eigen::VectorXd phi_r(m);
  for (std::size_t k = 0; k < wheels_.size(); ++k) {
    const ModalWheel& w = wheels_[k];
    const Eigen::Index o = offset_of_[k], nm = w.mode_count();
    for (Eigen::Index i = 0; i < nm; ++i) {
      J(o + i, o + nm + i) = 1.0;
      J(o + nm + i, o + i) = -w.omega()[i] * w.omega()[i];
      J(o + nm + i, o + nm + i) = -2.0 * w.damping()[i] * w.omega()[i];
    }
    const double x = contact_position(static_cast<Eigen::Index>(k), t);
    track_->shapes_at(x, phi_r.data(), nullptr);
    Excitation::Cursor cursor = excitations_[k].make_cursor();
    const double kc = contact_stiffness(static_cast<Eigen::Index>(k), t, s, phi_r.data(), cursor);
    if (ks != nullptr) ks[k] = kc;
    if (phis != nullptr)
      for (Eigen::Index i = 0; i < m; ++i) phis[k * static_cast<std::size_t>(m) + i] = phi_r[i];
    if (kc == 0.0) continue;
    // f_k = f(delta_k), d delta_k / ds = [phi_w at wheel k's y, -phi_r at q];
    // f_k enters wheel k's velocity rows with -phi_w, the track's with +phi_r.
    const Eigen::VectorXd& phi = w.contact_shapes();
    for (Eigen::Index j = 0; j < nm; ++j) {
      const double kp = kc * phi[j];
      for (Eigen::Index i = 0; i < nm; ++i) J(o + nm + i, o + j) -= phi[i] * kp;
      for (Eigen::Index i = 0; i < m; ++i) J(qo + m + i, o + j) += phi_r[i] * kp;
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      const double kq = kc * phi_r[j];
      if (kq == 0.0) continue;
      for (Eigen::Index i = 0; i < nm; ++i) J(o + nm + i, qo + j) += phi[i] * kq;
      for (Eigen::Index i = 0; i < m; ++i) J(qo + m + i, qo + j) -= phi_r[i] * kq;
    }
  }
}

Eigen::MatrixXd MultiWheelModel::jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  const Eigen::VectorXd sc = s;
  Eigen::MatrixXd jac(n_, n_);
  jacobian(t, sc.data(), jac.data(), n_, nullptr, nullptr);
  return jac;
}

Eigen::VectorXd MultiWheelModel::initial_state(InitialCondition ic) const {
  const std::size_t nw = wheels_.size();
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n_);
  Eigen::Ref<Eigen::VectorXd> q = s.segment(offset_of_.back(), m_);
  for (std::size_t k = 0; k < nw; ++k)
    q += track_->static_state_at(x0_[k], loads_[k]).head(m_);
  if (ic == InitialCondition::zero_modal) return s;
  for (std::size_t k = 0; k < nw; ++k) {
    const ModalWheel& w = wheels_[k];
    const double W = loads_[k];
    double x_r = track_->shapes_at(x0_[k]).dot(q);
    if (track_->has_residual_flexibility()) x_r += track_->residual_at(x0_[k]) * W;
    double slope = 0.0, r0 = 0.0;
    const Excitation& e = excitations_[k];
    if (!e.is_level()) {
      Excitation::Cursor cursor = e.make_cursor();
      r0 = e.evaluate(start_ + offsets_[k], cursor, slope);
    }
    const double x_w0 = x_r + r0 + contact_.static_compression(W);
    const Eigen::Index o = offset_of_[k], nm = w.mode_count();
    s.segment(o, nm) = ic == InitialCondition::rigid_only ? w.rigid_displacement_modal(x_w0)
                                                          : w.quiet_start_modal(x_w0, W);
    s.segment(o + nm, nm) = w.rigid_displacement_modal(speed_ * slope);
  }
  return s;
}

Eigen::VectorXd MultiWheelModel::initial_state(InitialCondition ic,
                                               const std::optional<Eigen::VectorXd>& given) const {
  if (!given) return initial_state(ic);
  check::size("initial_condition", given->size(), n_, "state_size() of the model");
  check::finite("initial_condition", *given);
  return *given;
}

std::vector<double> MultiWheelModel::breakpoint_times(double t_end) const {
  std::vector<double> ts;
  for (std::size_t k = 0; k < wheels_.size(); ++k) {
    const Excitation& e = excitations_[k];
    const double a = start_ + offsets_[k];
    if (!e.is_level())
      for (double x : e.breakpoints(a, a + speed_ * t_end)) ts.push_back((x - a) / speed_);
    for (double x : track_->kinks(x0_[k], x0_[k] + speed_ * t_end))
      ts.push_back((x - x0_[k]) / speed_);
  }
  return detail::times_in_run(std::move(ts), t_end);
}

const Rk4StabilityLimit& MultiWheelModel::rk4_stability_limit() const {
  StabilityCache& c = *stability_;
  std::call_once(c.once, [&] {
    for (std::size_t k = 0; k < wheels_.size(); ++k) {
      const ImpactModel single(wheels_[k], *track_, contact_, excitations_[k], loads_[k], speed_,
                               start_ + offsets_[k]);
      const Rk4StabilityLimit& lim = single.rk4_stability_limit();
      if (k == 0 || lim.dt < c.limit.dt) {
        c.limit = lim;
        c.limit.description = lim.description + " of wheel " + std::to_string(k);
      }
    }
  });
  return c.limit;
}

}  // namespace modalcpp
