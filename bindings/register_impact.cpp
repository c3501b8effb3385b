#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/multi_wheel_model.hpp"
#include "modalcpp/impact/quiet_start.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::VectorXd;

namespace modalcpp_bindings {

modalcpp::CvodeVariant variant_from_string(const std::string& s) {
  if (s == "bdf") return modalcpp::CvodeVariant::bdf;
  if (s == "adams") return modalcpp::CvodeVariant::adams;
  throw modalcpp::InvalidArgument("variant: must be 'bdf' or 'adams', got '" + s + "'");
}
// The CVODE linear solver and vector kernels by name (CvodeOptions'
// structured_linear_solver, eigen_dense_lu and library_vector_ops).
void set_solver_options(modalcpp::CvodeOptions& o, const std::string& linear_solver,
                        const std::string& vector_ops) {
  if (linear_solver == "structured") {
    o.structured_linear_solver = true;
  } else if (linear_solver == "dense" || linear_solver == "sundials_dense") {
    o.structured_linear_solver = false;
    o.eigen_dense_lu = linear_solver == "dense";
  } else {
    throw modalcpp::InvalidArgument(
        "linear_solver: must be 'structured', 'dense' or 'sundials_dense', got '" +
        linear_solver + "'");
  }
  if (vector_ops != "modalcpp" && vector_ops != "sundials")
    throw modalcpp::InvalidArgument("vector_ops: must be 'modalcpp' or 'sundials', got '" +
                                    vector_ops + "'");
  o.library_vector_ops = vector_ops == "modalcpp";  // modalcpp's own kernels
}
modalcpp::InitialCondition initial_from_string(const std::string& s) {
  if (s == "paper_transform") return modalcpp::InitialCondition::paper_transform;
  if (s == "zero_modal") return modalcpp::InitialCondition::zero_modal;
  if (s == "rigid_only") return modalcpp::InitialCondition::rigid_only;
  throw modalcpp::InvalidArgument(
      "initial_condition: must be 'paper_transform', 'rigid_only' or 'zero_modal' (or a "
      "state vector), got '" + s + "'");
}
namespace {
modalcpp::SpectrumWindow window_from_string(const std::string& s) {
  if (s == "hann") return modalcpp::SpectrumWindow::hann;
  if (s == "none") return modalcpp::SpectrumWindow::none;
  throw modalcpp::InvalidArgument("window: must be 'hann' or 'none', got '" + s + "'");
}
}  // namespace

void register_impact(py::module_& m) {
  using modalcpp::SolverStats;
  py::class_<SolverStats>(m, "SolverStats")
      .def_readonly("method", &SolverStats::method)
      .def_readonly("steps", &SolverStats::steps)
      .def_readonly("rhs_evaluations", &SolverStats::rhs_evaluations)
      .def_readonly("jacobian_evaluations", &SolverStats::jacobian_evaluations)
      .def_readonly("nonlinear_iterations", &SolverStats::nonlinear_iterations)
      .def_readonly("nonlinear_convergence_failures", &SolverStats::nonlinear_convergence_failures)
      .def_readonly("error_test_failures", &SolverStats::error_test_failures)
      .def_readonly("root_events", &SolverStats::root_events)
      .def_readonly("breakpoint_stops", &SolverStats::breakpoint_stops)
      .def_readonly("force_extrema", &SolverStats::force_extrema)
      .def_readonly("last_order", &SolverStats::last_order)
      .def_readonly("last_step", &SolverStats::last_step)
      .def_readonly("wall_time", &SolverStats::wall_time)
      .def_readonly("cvode_rtol", &SolverStats::cvode_rtol)
      .def(py::pickle(
          [](const SolverStats& s) {
            return py::make_tuple(s.method, s.steps, s.rhs_evaluations, s.jacobian_evaluations,
                                  s.nonlinear_iterations, s.nonlinear_convergence_failures,
                                  s.error_test_failures, s.root_events, s.breakpoint_stops,
                                  s.force_extrema, s.last_order, s.last_step, s.wall_time,
                                  s.cvode_rtol);
          },
          [](const py::tuple& t) {
            if (t.size() != 14) throw std::runtime_error("SolverStats: invalid pickle state");
            SolverStats s;
            s.method = t[0].cast<std::string>();
            s.steps = t[1].cast<long>();
            s.rhs_evaluations = t[2].cast<long>();
            s.jacobian_evaluations = t[3].cast<long>();
            s.nonlinear_iterations = t[4].cast<long>();
            s.nonlinear_convergence_failures = t[5].cast<long>();
            s.error_test_failures = t[6].cast<long>();
            s.root_events = t[7].cast<long>();
            s.breakpoint_stops = t[8].cast<long>();
            s.force_extrema = t[9].cast<long>();
            s.last_order = t[10].cast<int>();
            s.last_step = t[11].cast<double>();
            s.wall_time = t[12].cast<double>();
            s.cvode_rtol = t[13].cast<double>();
            return s;
          }));

  using modalcpp::ImpactResult;
  py::class_<ImpactResult>(m, "ImpactResult")
      .def_readonly("time", &ImpactResult::time)
      .def_readonly("contact_force", &ImpactResult::contact_force)
      .def_readonly("wheel_displacement", &ImpactResult::wheel_displacement)
      .def_readonly("rail_displacement", &ImpactResult::rail_displacement)
      .def_readonly("excitation", &ImpactResult::excitation)
      .def_readonly("in_contact", &ImpactResult::in_contact)
      .def_readonly("peak_force", &ImpactResult::peak_force)
      .def_readonly("peak_time", &ImpactResult::peak_time)
      .def_readonly("contact_loss_intervals", &ImpactResult::contact_loss_intervals)
      .def_readonly("stats", &ImpactResult::stats)
      .def_readonly("error_estimate", &ImpactResult::error_estimate)
      .def(
          "spectrum_arrays",
          [](const ImpactResult& r, const std::string& window) {
            const auto w = window_from_string(window);
            modalcpp::Spectrum s;
            {
              py::gil_scoped_release release;
              s = r.spectrum(w);
            }
            return py::make_tuple(std::move(s.frequency), std::move(s.amplitude));
          },
          "window"_a = "hann")
      .def("low_pass_force", &ImpactResult::low_pass_force, "cutoff_hz"_a,
           py::call_guard<py::gil_scoped_release>())
      .def("low_pass_peak", &ImpactResult::low_pass_peak, "cutoff_hz"_a,
           py::call_guard<py::gil_scoped_release>())
      .def(py::pickle(
          [](const ImpactResult& r) {
            return py::make_tuple(r.time, r.contact_force, r.wheel_displacement,
                                  r.rail_displacement, r.excitation, r.in_contact, r.peak_force,
                                  r.peak_time, r.contact_loss_intervals, r.stats,
                                  r.error_estimate);
          },
          [](const py::tuple& t) {
            // 10 entries: pickled before error_estimate existed.
            if (t.size() != 10 && t.size() != 11)
              throw std::runtime_error("ImpactResult: invalid pickle state");
            ImpactResult r;
            r.time = t[0].cast<VectorXd>();
            r.contact_force = t[1].cast<VectorXd>();
            r.wheel_displacement = t[2].cast<VectorXd>();
            r.rail_displacement = t[3].cast<VectorXd>();
            r.excitation = t[4].cast<VectorXd>();
            r.in_contact = t[5].cast<Eigen::Array<bool, Eigen::Dynamic, 1>>();
            r.peak_force = t[6].cast<double>();
            r.peak_time = t[7].cast<double>();
            r.contact_loss_intervals = t[8].cast<std::vector<std::pair<double, double>>>();
            r.stats = t[9].cast<modalcpp::SolverStats>();
            if (t.size() == 11) r.error_estimate = t[10].cast<std::optional<double>>();
            return r;
          }));

  using modalcpp::Rk4StabilityLimit;
  py::class_<Rk4StabilityLimit>(m, "Rk4StabilityLimit")
      .def_readonly("dt", &Rk4StabilityLimit::dt)
      .def_readonly("eigenvalue", &Rk4StabilityLimit::eigenvalue)
      .def_readonly("frequency", &Rk4StabilityLimit::frequency)
      .def_readonly("wheel_participation", &Rk4StabilityLimit::wheel_participation)
      .def_readonly("description", &Rk4StabilityLimit::description)
      .def("__repr__",
           [](const Rk4StabilityLimit& l) {
             return "Rk4StabilityLimit(dt=" + py::repr(py::float_(l.dt)).cast<std::string>() +
                    " s, set by " + l.description + ")";
           })
      .def(py::pickle(
          [](const Rk4StabilityLimit& l) {
            return py::make_tuple(l.dt, l.eigenvalue, l.frequency, l.wheel_participation,
                                  l.description);
          },
          [](const py::tuple& t) {
            if (t.size() != 5) throw std::runtime_error("Rk4StabilityLimit: invalid pickle state");
            Rk4StabilityLimit l;
            l.dt = t[0].cast<double>();
            l.eigenvalue = t[1].cast<std::complex<double>>();
            l.frequency = t[2].cast<double>();
            l.wheel_participation = t[3].cast<double>();
            l.description = t[4].cast<std::string>();
            return l;
          }));

  using modalcpp::ImpactModel;
  py::class_<ImpactModel>(m, "ImpactModel")
      .def(py::init<modalcpp::ModalWheel, const modalcpp::Track&, modalcpp::HertzContact,
                    modalcpp::Excitation, double, double, double>(),
           "wheel"_a, "track"_a, "contact"_a, "excitation"_a, "load"_a = 1e5,
           "speed"_a = 120.0 / 3.6, "start"_a = 0.0)
      .def(
          "simulate_rk4",
          [](const ImpactModel& model, double t_end, double dt, std::optional<double> output_dt,
             bool split_at_breakpoints, const std::string& initial_condition,
             std::optional<VectorXd> initial_state, bool check_stability) {
            modalcpp::Rk4Options o;
            o.dt = dt;
            o.output_dt = output_dt;
            o.split_at_breakpoints = split_at_breakpoints;
            o.initial_condition = initial_from_string(initial_condition);
            o.initial_state = std::move(initial_state);
            o.check_stability = check_stability;
            o.interrupt = python_signal_raised;
            return interruptible([&] { return model.simulate_rk4(t_end, o); });
          },
          "t_end"_a, "dt"_a = 1e-6, "output_dt"_a = py::none(), "split_at_breakpoints"_a = true,
          "initial_condition"_a = "paper_transform", "initial_state"_a = py::none(),
          "check_stability"_a = true)
      .def(
          "simulate_cvode",
          [](const ImpactModel& model, double t_end, const std::string& variant, double rtol,
             std::optional<VectorXd> atol, long max_num_steps, std::optional<double> output_dt,
             int max_order, const std::string& initial_condition,
             std::optional<VectorXd> initial_state, const std::string& linear_solver,
             const std::string& vector_ops) {
            modalcpp::CvodeOptions o;
            set_solver_options(o, linear_solver, vector_ops);
            o.variant = variant_from_string(variant);
            o.rtol = rtol;
            o.atol = std::move(atol);
            o.max_num_steps = max_num_steps;
            o.output_dt = output_dt;
            o.max_order = max_order;
            o.initial_condition = initial_from_string(initial_condition);
            o.initial_state = std::move(initial_state);
            o.interrupt = python_signal_raised;
            return interruptible([&] { return model.simulate_cvode(t_end, o); });
          },
          "t_end"_a, "variant"_a = "bdf", "rtol"_a = 1e-8, "atol"_a = py::none(),
          "max_num_steps"_a = 100000, "output_dt"_a = py::none(), "max_order"_a = 0,
          "initial_condition"_a = "paper_transform", "initial_state"_a = py::none(),
          "linear_solver"_a = "structured", "vector_ops"_a = "modalcpp")
      .def_property_readonly("state_size", &ImpactModel::state_size)
      .def_property_readonly("wheel_mode_count", &ImpactModel::wheel_mode_count)
      .def_property_readonly("track_state_count", &ImpactModel::track_state_count)
      .def_property_readonly("static_compression", &ImpactModel::static_compression)
      .def_property_readonly("has_residual_flexibility", &ImpactModel::has_residual_flexibility)
      .def("residual_flexibility", &ImpactModel::residual_flexibility, "t"_a = 0.0)
      .def_property_readonly(
          "rk4_stability_limit",
          [](const ImpactModel& model) {
            py::gil_scoped_release release;  // an eigenvalue problem (once per model)
            return model.rk4_stability_limit();
          })
      .def(
          "initial_state",
          [](const ImpactModel& model, const std::string& ic) {
            return model.initial_state(initial_from_string(ic));
          },
          "initial_condition"_a = "paper_transform")
      .def(
          "rhs",
          [](const ImpactModel& model, double t, const VectorXd& s) {
            auto cursor = model.excitation().make_cursor();
            VectorXd ds(model.state_size());
            model.rhs(t, s, ds, cursor);
            return ds;
          },
          "t"_a, "state"_a)
      .def("jacobian",
           py::overload_cast<double, const Eigen::Ref<const VectorXd>&>(&ImpactModel::jacobian,
                                                                        py::const_),
           "t"_a, "state"_a)
      .def("compression",
           py::overload_cast<double, const Eigen::Ref<const VectorXd>&>(&ImpactModel::compression,
                                                                        py::const_),
           "t"_a, "state"_a)
      .def("breakpoint_times", &ImpactModel::breakpoint_times, "t_end"_a)
      .def("default_atol", &ImpactModel::default_atol, "rtol"_a)
      .def_property_readonly("wheel", &ImpactModel::wheel)
      .def_property_readonly("track_state_space", &ImpactModel::track)
      .def_property_readonly("contact", &ImpactModel::contact)
      .def_property_readonly("excitation", &ImpactModel::excitation)
      .def_property_readonly("load", &ImpactModel::load)
      .def_property_readonly("speed", &ImpactModel::speed)
      .def_property_readonly("start", &ImpactModel::start);

  using modalcpp::QuietStartRow;
  py::class_<QuietStartRow>(m, "QuietStartRow")
      .def_property_readonly("method",
                             [](const QuietStartRow& r) { return modalcpp::to_string(r.method); })
      .def_readonly("initial_compression_error", &QuietStartRow::initial_compression_error)
      .def_readonly("max_force_error", &QuietStartRow::max_force_error)
      .def_readonly("rms_force_error", &QuietStartRow::rms_force_error)
      .def_readonly("time", &QuietStartRow::time)
      .def_readonly("force_error", &QuietStartRow::force_error);
  m.def(
      "quiet_start_comparison",
      [](const modalcpp::FeWheel& wheel, const modalcpp::Track& track,
         const modalcpp::HertzContact& contact, double load, double t_end, double dt,
         double speed, const std::vector<std::string>& methods) {
        modalcpp::QuietStartOptions o;
        o.load = load;
        o.t_end = t_end;
        o.dt = dt;
        o.speed = speed;
        o.methods.clear();
        for (const std::string& name : methods)
          o.methods.push_back(modalcpp::fe_initial_method_from_string(name));
        py::gil_scoped_release release;
        return modalcpp::quiet_start_comparison(wheel, track, contact, o);
      },
      "wheel"_a, "track"_a, "contact"_a, "load"_a, "t_end"_a, "dt"_a, "speed"_a, "methods"_a);

  using modalcpp::MultiWheelModel;
  using modalcpp::MultiWheelResult;
  py::class_<MultiWheelResult>(m, "MultiWheelResult")
      .def_readonly("wheels", &MultiWheelResult::wheels)
      .def_readonly("stats", &MultiWheelResult::stats);
  py::class_<MultiWheelModel>(m, "MultiWheelModel")
      .def(py::init<std::vector<modalcpp::ModalWheel>, const modalcpp::Track&,
                    modalcpp::HertzContact, std::vector<modalcpp::Excitation>,
                    std::vector<double>, std::vector<double>, double, double>(),
           "wheels"_a, "track"_a, "contact"_a, "excitations"_a, "loads"_a, "offsets"_a,
           "speed"_a, "start"_a = 0.0)
      .def_property_readonly("wheel_count", &MultiWheelModel::wheel_count)
      .def_property_readonly("state_size", &MultiWheelModel::state_size)
      .def_property_readonly("loads", &MultiWheelModel::loads)
      .def_property_readonly("offsets", &MultiWheelModel::offsets)
      .def_property_readonly("speed", &MultiWheelModel::speed)
      .def_property_readonly("start", &MultiWheelModel::start)
      .def("contact_position", &MultiWheelModel::contact_position, "k"_a, "t"_a)
      .def("initial_state", &MultiWheelModel::initial_state)
      .def("rhs",
           py::overload_cast<double, const Eigen::Ref<const VectorXd>&>(&MultiWheelModel::rhs,
                                                                        py::const_),
           "t"_a, "state"_a)
      .def("contact_forces", &MultiWheelModel::contact_forces, "t"_a, "state"_a)
      .def(
          "simulate_rk4",
          [](const MultiWheelModel& model, double t_end, double dt,
             std::optional<double> output_dt, bool split_at_breakpoints, bool check_stability) {
            modalcpp::Rk4Options o;
            o.dt = dt;
            o.output_dt = output_dt;
            o.split_at_breakpoints = split_at_breakpoints;
            o.check_stability = check_stability;
            py::gil_scoped_release release;
            return model.simulate_rk4(t_end, o);
          },
          "t_end"_a, "dt"_a = 1e-6, "output_dt"_a = py::none(), "split_at_breakpoints"_a = true,
          "check_stability"_a = true)
      .def(
          "simulate_cvode",
          [](const MultiWheelModel& model, double t_end, const std::string& variant, double rtol,
             std::optional<VectorXd> atol, long max_num_steps, std::optional<double> output_dt,
             int max_order) {
            modalcpp::CvodeOptions o;
            o.variant = variant_from_string(variant);
            o.rtol = rtol;
            o.atol = std::move(atol);
            o.max_num_steps = max_num_steps;
            o.output_dt = output_dt;
            o.max_order = max_order;
            py::gil_scoped_release release;
            return model.simulate_cvode(t_end, o);
          },
          "t_end"_a, "variant"_a = "bdf", "rtol"_a = 1e-8, "atol"_a = py::none(),
          "max_num_steps"_a = 100000, "output_dt"_a = py::none(), "max_order"_a = 0)
      .def("jacobian",
           py::overload_cast<double, const Eigen::Ref<const VectorXd>&>(
               &MultiWheelModel::jacobian, py::const_),
           "t"_a, "state"_a);
}

}  // namespace modalcpp_bindings
