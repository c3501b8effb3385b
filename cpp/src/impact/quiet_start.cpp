#include "modalcpp/impact/quiet_start.hpp"

#include <cmath>

#include "modalcpp/core/validation.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"

namespace modalcpp {

std::vector<QuietStartRow> quiet_start_comparison(const FeWheel& wheel, const Track& track,
                                                  const HertzContact& contact,
                                                  const QuietStartOptions& options) {
  check::positive("load", options.load);
  check::positive("t_end", options.t_end);
  check::positive("dt", options.dt);
  check::positive("speed", options.speed);
  if (options.methods.empty()) check::fail("methods", "must name at least one method");
  const double W = options.load;
  const ImpactModel model(wheel.modal_wheel(), track, contact, Excitation(), W, options.speed);
  const Eigen::VectorXd base = model.initial_state(InitialCondition::paper_transform);
  const Eigen::Index nw = model.wheel_mode_count();
  // The contact point's displacement: phi . y, plus the residual W (r_cl - r_cc) when the
  // wheel carries a residual flexibility (the FE static state's contact DOF is there).
  const ModalWheel& mw = wheel.modal_wheel();
  const double res0 = mw.has_residual_flexibility() ? mw.residual_displacement(W, W) : 0.0;
  const double x_w0 = model.wheel_displacement(base) + res0;

  std::vector<QuietStartRow> rows;
  rows.reserve(options.methods.size());
  for (const FeInitialMethod method : options.methods) {
    Eigen::VectorXd state = base;
    state.head(nw) = wheel.initial_modal(method, x_w0, W);
    state.segment(nw, nw).setZero();
    Rk4Options rk;
    rk.dt = options.dt;
    rk.initial_state = state;
    const ImpactResult res = model.simulate_rk4(options.t_end, rk);
    QuietStartRow row;
    row.method = method;
    row.initial_compression_error = model.wheel_displacement(state) + res0 - x_w0;
    row.time = res.time;
    row.force_error = res.contact_force.array() - W;
    row.max_force_error = row.force_error.cwiseAbs().maxCoeff();
    row.rms_force_error = std::sqrt(row.force_error.squaredNorm() /
                                    static_cast<double>(row.force_error.size()));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace modalcpp
