#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <utility>

#include "bindings.hpp"
#include "doc_excitation.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/excitation/roughness.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using modalcpp::Excitation;
using RefV = Eigen::Ref<const Eigen::VectorXd>;

namespace modalcpp_bindings {

namespace {
modalcpp::Interpolation interpolation_from_string(const std::string& s) {
  if (s == "linear") return modalcpp::Interpolation::linear;
  if (s == "cubic") return modalcpp::Interpolation::cubic;
  throw modalcpp::InvalidArgument("interpolation: must be 'linear' or 'cubic', got '" + s + "'");
}
modalcpp::JointShape shape_from_string(const std::string& s) {
  if (s == "parabolic") return modalcpp::JointShape::parabolic;
  if (s == "straight") return modalcpp::JointShape::straight;
  throw modalcpp::InvalidArgument("shape: must be 'parabolic' or 'straight', got '" + s + "'");
}
}  // namespace

void register_excitation(py::module_& m) {
  py::class_<Excitation>(m, "Excitation", doc_excitation::Excitation_class)
      .def(py::init<>(), doc_excitation::Excitation_init)
      .def(py::init<const Excitation&>(), "other"_a, doc_excitation::Excitation_init)
      .def_static(
          "from_trajectory",
          [](const Eigen::VectorXd& x, const Eigen::VectorXd& r, const std::string& interp,
             double kink_tolerance) {
            return Excitation::from_trajectory(x, r, interpolation_from_string(interp),
                                               kink_tolerance);
          },
          "x"_a, "r"_a, "interpolation"_a = "linear", "kink_tolerance"_a = 1e-9,
          py::call_guard<py::gil_scoped_release>(), doc_excitation::Excitation_from_trajectory)
      .def_static("from_rail_profile", &Excitation::from_rail_profile, "x"_a, "z"_a,
                  "wheel_radius"_a, py::call_guard<py::gil_scoped_release>(), doc_excitation::Excitation_from_rail_profile)
      .def_static("harmonic", &Excitation::harmonic, "amplitude"_a, "wavelength"_a,
                  "phase"_a = 0.0, doc_excitation::Excitation_harmonic)
      .def_static(
          "dipped_joint",
          [](double total_angle, double half_length, double position, const std::string& shape,
             double wheel_radius) {
            return Excitation::dipped_joint(total_angle, half_length, position,
                                            shape_from_string(shape), wheel_radius);
          },
          "total_angle"_a, "half_length"_a, "position"_a, "shape"_a = "parabolic",
          "wheel_radius"_a = 0.46, py::call_guard<py::gil_scoped_release>(), doc_excitation::Excitation_dipped_joint)
      .def_static(
          "dipped_joint_surface",
          [](double total_angle, double half_length, double position, const std::string& shape,
             const Eigen::VectorXd& x) {
            return Excitation::dipped_joint_surface(total_angle, half_length, position,
                                                    shape_from_string(shape), x);
          },
          "total_angle"_a, "half_length"_a, "position"_a, "shape"_a, "x"_a, doc_excitation::Excitation_dipped_joint_surface)
      .def_static("step_joint", &Excitation::step_joint, "height"_a, "position"_a,
                  "wheel_radius"_a = 0.46, doc_excitation::Excitation_step_joint)
      .def_static("gap_joint", &Excitation::gap_joint, "width"_a, "position"_a,
                  "wheel_radius"_a = 0.46, doc_excitation::Excitation_gap_joint)
      .def_static("wheel_flat", &Excitation::wheel_flat, "length"_a, "position"_a,
                  "rounded"_a = false, "wheel_radius"_a = 0.46, "repeat"_a = false,
                  py::call_guard<py::gil_scoped_release>(), doc_excitation::Excitation_wheel_flat)
      .def(py::self + py::self)
      .def("r_array", py::overload_cast<const Eigen::VectorXd&>(&Excitation::r, py::const_), "x"_a,
           py::call_guard<py::gil_scoped_release>(), doc_excitation::Excitation_r_array)
      .def("slope_array", py::overload_cast<const Eigen::VectorXd&>(&Excitation::slope, py::const_),
           "x"_a, py::call_guard<py::gil_scoped_release>(), doc_excitation::Excitation_slope_array)
      .def("breakpoints_all", py::overload_cast<>(&Excitation::breakpoints, py::const_), doc_excitation::Excitation_breakpoints_all)
      .def("breakpoints_between",
           py::overload_cast<double, double>(&Excitation::breakpoints, py::const_), "x_min"_a,
           "x_max"_a, doc_excitation::Excitation_breakpoints_between)
      .def_property_readonly("is_level", &Excitation::is_level, doc_excitation::Excitation_is_level);

  m.def(
      "roughness_profile",
      [](const Eigen::VectorXd& wavelengths, const Eigen::VectorXd& levels_db, double length,
         double dx, std::uint64_t seed) {
        modalcpp::RoughnessProfile p;
        {
          py::gil_scoped_release release;
          p = modalcpp::roughness_profile(wavelengths, levels_db, length, dx, seed);
        }
        return py::make_tuple(std::move(p.x), std::move(p.z));
      },
      "wavelengths"_a, "levels_db"_a, "length"_a, "dx"_a, "seed"_a, doc_excitation::roughness_profile);
}

}  // namespace modalcpp_bindings
