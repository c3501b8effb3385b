#pragma once
// simulate_rk4 / simulate_cvode bound on a model class (ImpactModel, MultiWheelModel,
// VehicleModel): the same arguments for every model, the GIL released and Ctrl-C polled.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>

#include "bindings.hpp"
#include "doc_impact.hpp"

namespace modalcpp_bindings {

// The CVODE linear solver and vector kernels by name (defined in register_impact.cpp).
void set_solver_options(modalcpp::CvodeOptions& o, const std::string& linear_solver,
                        const std::string& vector_ops);

namespace py = pybind11;
using namespace pybind11::literals;

// simulate_rk4 / simulate_cvode of a model (ImpactModel or MultiWheelModel), the same
// arguments for both.
template <class Model, class Class>
void add_simulate(Class& cls) {
  cls.def(
         "simulate_rk4",
         [](const Model& model, double t_end, double dt, std::optional<double> output_dt,
            bool split_at_breakpoints, const std::string& initial_condition,
            std::optional<Eigen::VectorXd> initial_state, bool check_stability) {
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
         pybind11::arg("t_end"), "dt"_a = 1e-6, "output_dt"_a = py::none(), "split_at_breakpoints"_a = true,
         "initial_condition"_a = "paper_transform", "initial_state"_a = py::none(),
         "check_stability"_a = true, doc_impact::any_simulate_rk4)
      .def(
          "simulate_cvode",
          [](const Model& model, double t_end, const std::string& variant, double rtol,
             std::optional<Eigen::VectorXd> atol, long max_num_steps, std::optional<double> output_dt,
             int max_order, const std::string& initial_condition,
             std::optional<Eigen::VectorXd> initial_state, const std::string& linear_solver,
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
          pybind11::arg("t_end"), "variant"_a = "bdf", "rtol"_a = 1e-8, "atol"_a = py::none(),
          "max_num_steps"_a = 100000, "output_dt"_a = py::none(), "max_order"_a = 0,
          "initial_condition"_a = "paper_transform", "initial_state"_a = py::none(),
          "linear_solver"_a = "structured", "vector_ops"_a = "modalcpp", doc_impact::any_simulate_cvode);
}

}  // namespace modalcpp_bindings
