// MultiWheelModel as a ContactSystem (modalcpp/integrate/contact_system.hpp): its Run,
// tolerances, stability limit, Newton structure and stop times, simulate_rk4 /
// simulate_cvode on the integrators, and MultiWheelResult.
#include <algorithm>
#include <utility>

#include "integrate/recorder.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/impact/multi_wheel_model.hpp"
#include "modalcpp/integrate/integrators.hpp"

namespace modalcpp {

namespace {

// The per-run state: one excitation cursor per wheel and the rail shapes at the wheels.
class MultiWheelRun final : public ContactSystem::Run {
 public:
  explicit MultiWheelRun(const MultiWheelModel& m)
      : m_(m), work_(static_cast<std::size_t>(m.wheel_count() * m.track().mode_count())),
        phi_(static_cast<std::size_t>(m.track().mode_count())) {
    for (const Excitation& e : m.excitations()) cursors_.push_back(e.make_cursor());
  }

  void rhs(double t, const double* s, double* ds, double* compressions) override {
    m_.rhs(t, s, ds, work_, &cursors_, compressions);
  }
  ContactSample sample(Eigen::Index k, double t, const double* s) override {
    const MultiWheelModel::Point p = point(k, t, s);
    return {p.wheel, p.rail, p.excitation, p.compression, p.force};
  }
  double compression(Eigen::Index k, double t, const double* s) override {
    return point(k, t, s).compression;
  }
  void jacobian(double t, const double* s, double* jac, Eigen::Index ld) override {
    m_.jacobian(t, s, jac, ld, nullptr, nullptr);
  }
  // [k_0 .. k_{p-1}, phi_r(x_0), ..., phi_r(x_{p-1})].
  void newton_data(double t, const double* s, double* data) override {
    const Eigen::Index p = m_.wheel_count(), m = m_.track().mode_count();
    for (Eigen::Index k = 0; k < p; ++k) {
      double* phi = data + p + k * m;
      m_.track().shapes_at(m_.contact_position(k, t), phi, nullptr);
      data[k] = m_.contact_stiffness(k, t, s, phi, cursors_[static_cast<std::size_t>(k)]);
    }
  }

 private:
  MultiWheelModel::Point point(Eigen::Index k, double t, const double* s) {
    m_.track().shapes_at(m_.contact_position(k, t), phi_.data(), nullptr);
    return m_.contact_point(k, t, s, phi_.data(), cursors_[static_cast<std::size_t>(k)]);
  }
  const MultiWheelModel& m_;
  std::vector<Excitation::Cursor> cursors_;
  std::vector<double> work_, phi_;
};

}  // namespace

Eigen::VectorXd MultiWheelModel::default_atol(double rtol) const {
  const Eigen::Index m = m_, qo = offset_of_.back();
  Eigen::VectorXd atol = Eigen::VectorXd::Zero(n_);
  for (std::size_t k = 0; k < wheels_.size(); ++k) {
    const ImpactModel single(wheels_[k], *track_, contact_, excitations_[k], loads_[k], speed_,
                             start_ + offsets_[k]);
    const Eigen::VectorXd a = single.default_atol(rtol);
    const Eigen::Index nm = wheels_[k].mode_count();
    atol.segment(offset_of_[k], 2 * nm) = a.head(2 * nm);
    atol.segment(qo, 2 * m) = atol.segment(qo, 2 * m).cwiseMax(a.tail(2 * m));
  }
  return atol;
}

ContactInfo MultiWheelModel::contact_info(Eigen::Index k) const {
  return {contact_, loads_[static_cast<std::size_t>(k)]};
}

void MultiWheelModel::check_run(double t_end) const {
  for (std::size_t k = 0; k < wheels_.size(); ++k) {
    const double lo = track_->end_margin(), hi = track_->length() - track_->end_margin();
    const double a = x0_[k], b = x0_[k] + speed_ * t_end;
    track_->check_contact_path(a, b, (a >= lo && a <= hi) ? "t_end" : "offsets");
  }
}

// Stops only at the wheels' excitation kinks: node crossings of the cubic (C1) track
// shapes are stepped across, as for one wheel (breakpoint_times keeps them for RK4).
std::vector<double> MultiWheelModel::cvode_stop_times(double t_end) const {
  std::vector<double> ts;
  for (std::size_t w = 0; w < excitations_.size(); ++w) {
    const Excitation& e = excitations_[w];
    const double a = start_ + offsets_[w];
    if (!e.is_level())
      for (double x : e.breakpoints(a, a + speed_ * t_end)) ts.push_back((x - a) / speed_);
  }
  return detail::times_in_run(std::move(ts), t_end);
}

NewtonStructure MultiWheelModel::newton_structure() const {
  NewtonStructure s;
  s.kind = NewtonStructure::Kind::oscillators;
  const Eigen::Index qo = offset_of_.back();
  for (std::size_t k = 0; k < wheels_.size(); ++k) {
    const ModalWheel& w = wheels_[k];
    const Eigen::Index o = offset_of_[k], nm = w.mode_count();
    for (Eigen::Index i = 0; i < nm; ++i)
      s.oscillators.push_back({o + i, o + nm + i, w.omega()[i] * w.omega()[i],
                               2.0 * w.damping()[i] * w.omega()[i]});
    s.contacts.push_back({o, o + nm, w.contact_shapes()});
  }
  for (Eigen::Index j = 0; j < m_; ++j) s.oscillators.push_back({qo + j, qo + m_ + j, w2_[j], c_[j]});
  s.varying_count = m_;
  s.varying_displacement_first = qo;
  s.varying_velocity_first = qo + m_;
  return s;
}

std::unique_ptr<ContactSystem::Run> MultiWheelModel::start_run() const {
  return std::make_unique<MultiWheelRun>(*this);
}

MultiWheelResult MultiWheelModel::simulate_rk4(double t_end, const Rk4Options& options) const {
  check::positive("t_end", t_end);
  check_run(t_end);
  const Eigen::VectorXd x0 = initial_state(options.initial_condition, options.initial_state);
  return MultiWheelResult(integrate_rk4(*this, t_end, x0, options));
}

MultiWheelResult MultiWheelModel::simulate_cvode(double t_end, const CvodeOptions& options) const {
  check::positive("t_end", t_end);
  check_run(t_end);
  const Eigen::VectorXd x0 = initial_state(options.initial_condition, options.initial_state);
  return MultiWheelResult(integrate_cvode(*this, t_end, x0, options));
}

// ------------------------------------------------------------------ MultiWheelResult

MultiWheelResult::MultiWheelResult(Trajectory&& tr)
    : time(std::move(tr.time)),
      contact_force(std::move(tr.contact_force)),
      wheel_displacement(std::move(tr.wheel_displacement)),
      rail_displacement(std::move(tr.rail_displacement)),
      excitation(std::move(tr.excitation)),
      in_contact(std::move(tr.in_contact)),
      peak_force(std::move(tr.peak_force)),
      peak_time(std::move(tr.peak_time)),
      contact_loss_intervals(std::move(tr.contact_loss_intervals)),
      stats(std::move(tr.stats)) {}

MultiWheelResult::MultiWheelResult(const ImpactResult& r)
    : time(r.time),
      contact_force(r.contact_force.transpose()),
      wheel_displacement(r.wheel_displacement.transpose()),
      rail_displacement(r.rail_displacement.transpose()),
      excitation(r.excitation.transpose()),
      in_contact(r.in_contact.transpose()),
      peak_force(Eigen::VectorXd::Constant(1, r.peak_force)),
      peak_time(Eigen::VectorXd::Constant(1, r.peak_time)),
      contact_loss_intervals{r.contact_loss_intervals},
      stats(r.stats),
      error_estimate(r.error_estimate) {}

ImpactResult MultiWheelResult::wheel(Eigen::Index k) const {
  if (!(k >= 0 && k < wheel_count()))
    check::fail("k", "must be a wheel index in [0, " + std::to_string(wheel_count()) + "), got " +
                         std::to_string(k));
  ImpactResult r;
  r.time = time;
  r.contact_force = contact_force.row(k).transpose();
  r.wheel_displacement = wheel_displacement.row(k).transpose();
  r.rail_displacement = rail_displacement.row(k).transpose();
  r.excitation = excitation.row(k).transpose();
  r.in_contact = in_contact.row(k).transpose();
  r.peak_force = peak_force[k];
  r.peak_time = peak_time[k];
  r.contact_loss_intervals = contact_loss_intervals[static_cast<std::size_t>(k)];
  r.stats = stats;
  r.error_estimate = error_estimate;
  return r;
}

}  // namespace modalcpp
