// Bindings of the moving modal track (modal_track.hpp) and the discretely supported rail
// (discrete_track.hpp). Thin: conversion and GIL release only.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "modalcpp/discrete_track.hpp"
#include "modalcpp/modal_track.hpp"
#include "modalcpp/timoshenko_beam.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace modalcpp_bindings {

void register_modal_track(py::module_& m) {
  using modalcpp::ModalTrack;
  using modalcpp::Track;
  using release = py::call_guard<py::gil_scoped_release>;
  py::class_<ModalTrack, Track>(m, "ModalTrack")
      .def(py::init<VectorXd, VectorXd, MatrixXd, double, double, double, double>(), "omega"_a,
           "damping"_a, "rail_shapes"_a, "element_length"_a, "shear_parameter"_a,
           "excitation_origin"_a, "end_margin"_a = 0.0)
      .def(py::init<const ModalTrack&>(), "other"_a)
      .def_property_readonly("mode_count", &ModalTrack::mode_count)
      .def_property_readonly("omega", &ModalTrack::omega)
      .def_property_readonly("damping", &ModalTrack::damping)
      .def_property_readonly("rail_shapes", &ModalTrack::rail_shapes)
      .def_property_readonly("element_length", &ModalTrack::element_length)
      .def_property_readonly("shear_parameter", &ModalTrack::shear_parameter)
      .def_property_readonly("length", &ModalTrack::length)
      .def_property_readonly("end_margin", &ModalTrack::end_margin)
      .def_property("excitation_origin", &ModalTrack::excitation_origin,
                    &ModalTrack::set_excitation_origin)
      .def("shapes_at_scalar", py::overload_cast<double>(&ModalTrack::shapes_at, py::const_),
           "x"_a)
      .def("kinks", &ModalTrack::kinks, "x0"_a, "x1"_a)
      .def("state_space_at", &ModalTrack::state_space_at, "x"_a)
      .def("receptance_at_array", &ModalTrack::receptance_at, "x"_a, "f_hz"_a, release())
      .def("static_state_at", &ModalTrack::static_state_at, "x"_a, "load"_a);

  using modalcpp::DiscreteSupportTrack;
  py::class_<DiscreteSupportTrack>(m, "DiscreteSupportTrack")
      .def(py::init<modalcpp::RailProperties, modalcpp::SupportProperties, int, int>(), "rail"_a,
           "support"_a, "bays"_a = 60, "elements_per_bay"_a = 12)
      .def_property_readonly("rail", &DiscreteSupportTrack::rail)
      .def_property_readonly("support", &DiscreteSupportTrack::support)
      .def_property_readonly("bays", &DiscreteSupportTrack::bays)
      .def_property_readonly("elements_per_bay", &DiscreteSupportTrack::elements_per_bay)
      .def_property_readonly("spacing", &DiscreteSupportTrack::spacing)
      .def_property_readonly("length", &DiscreteSupportTrack::length)
      .def_property_readonly("element_length", &DiscreteSupportTrack::element_length)
      .def_property_readonly("shear_parameter", &DiscreteSupportTrack::shear_parameter)
      .def_property_readonly("node_count", &DiscreteSupportTrack::node_count)
      .def_property_readonly("dof_count", &DiscreteSupportTrack::dof_count)
      .def("sleeper_dof", &DiscreteSupportTrack::sleeper_dof, "j"_a)
      .def_property_readonly("sleeper_positions", &DiscreteSupportTrack::sleeper_positions)
      .def_property_readonly("default_excitation_origin",
                             &DiscreteSupportTrack::default_excitation_origin)
      .def_property_readonly("mass", &DiscreteSupportTrack::mass)
      .def_property_readonly("stiffness", &DiscreteSupportTrack::stiffness)
      .def_property_readonly("rail_stiffness", &DiscreteSupportTrack::rail_stiffness)
      .def_property_readonly("pad_stiffness", &DiscreteSupportTrack::pad_stiffness)
      .def_property_readonly("ballast_stiffness", &DiscreteSupportTrack::ballast_stiffness)
      .def("load_vector", &DiscreteSupportTrack::load_vector, "x"_a)
      .def("static_deflection", &DiscreteSupportTrack::static_deflection, "x"_a, "load"_a,
           release())
      .def("receptance_array", &DiscreteSupportTrack::receptance, "x"_a, "f_hz"_a, release())
      .def("modal_track",
           py::overload_cast<double, double>(&DiscreteSupportTrack::modal_track, py::const_),
           "max_frequency_hz"_a, "excitation_origin"_a, release())
      .def("modal_track",
           py::overload_cast<double>(&DiscreteSupportTrack::modal_track, py::const_),
           "max_frequency_hz"_a, release())
      .def("describe", &DiscreteSupportTrack::describe);

  m.def("pinned_pinned_frequency_hz", &modalcpp::pinned_pinned_frequency_hz, "rail"_a,
        "spacing"_a);
}

}  // namespace modalcpp_bindings
