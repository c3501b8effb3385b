#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "modalcpp/errors.hpp"
#include "modalcpp/modal_response.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using RefV = Eigen::Ref<const VectorXd>;
using RefM = Eigen::Ref<const MatrixXd>;

namespace modalcpp_bindings {

namespace {
py::tuple as_tuple(modalcpp::History&& h) {
  return py::make_tuple(std::move(h.displacement), std::move(h.velocity));
}

modalcpp::Output output_from_string(const std::string& quantity) {
  if (quantity == "displacement") return modalcpp::Output::displacement;
  if (quantity == "velocity") return modalcpp::Output::velocity;
  if (quantity == "both") return modalcpp::Output::both;
  throw modalcpp::InvalidArgument("quantity: must be 'displacement', 'velocity' or 'both', got '" +
                                  quantity + "'");
}
}  // namespace

void register_response(py::module_& m) {
  using modalcpp::transform_method_from_string;
  m.def(
      "modal_free_response",
      [](RefV omega, RefV zeta, RefV y0, RefV v0, RefV t) {
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::modal_free_response(omega, zeta, y0, v0, t);
        }
        return as_tuple(std::move(h));
      },
      "omega"_a, "damping"_a, "y0"_a, "v0"_a, "t"_a);
  m.def(
      "modal_forced_response",
      [](RefV omega, RefV zeta, RefV y0, RefV v0, RefV t, RefM f) {
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::modal_forced_response(omega, zeta, y0, v0, t, f);
        }
        return as_tuple(std::move(h));
      },
      "omega"_a, "damping"_a, "y0"_a, "v0"_a, "t"_a, "modal_force"_a);
  m.def(
      "free_response",
      [](const modalcpp::Modes& modes, RefV t, RefV x0, RefV v0, RefV zeta,
         const std::string& method, const std::string& quantity) {
        const auto output = output_from_string(quantity);
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::free_response(modes, t, x0, v0, zeta, transform_method_from_string(method),
                                      output);
        }
        return as_tuple(std::move(h));
      },
      "modes"_a, "t"_a, "x0"_a, "v0"_a, "damping"_a, "method"_a = "mass",
      "quantity"_a = "both");
  m.def(
      "forced_response",
      [](const modalcpp::Modes& modes, RefV t, RefM force, RefV x0, RefV v0, RefV zeta,
         const std::string& method, const std::string& quantity) {
        const auto output = output_from_string(quantity);
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::forced_response(modes, t, force, x0, v0, zeta,
                                        transform_method_from_string(method), output);
        }
        return as_tuple(std::move(h));
      },
      "modes"_a, "t"_a, "force"_a, "x0"_a, "v0"_a, "damping"_a, "method"_a = "mass",
      "quantity"_a = "both");
}

}  // namespace modalcpp_bindings
