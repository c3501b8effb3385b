#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "modalcpp/errors.hpp"
#include "modalcpp/hertz_contact.hpp"
#include "modalcpp/modal_wheel.hpp"
#include "modalcpp/rail_beam.hpp"
#include "modalcpp/track.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::VectorXd;

namespace modalcpp_bindings {

namespace {
modalcpp::BeamTheory theory_from_string(const std::string& s) {
  if (s == "euler_bernoulli") return modalcpp::BeamTheory::euler_bernoulli;
  if (s == "timoshenko") return modalcpp::BeamTheory::timoshenko;
  throw modalcpp::InvalidArgument("theory: must be 'euler_bernoulli' or 'timoshenko', got '" +
                                  s + "'");
}
}  // namespace

void register_components(py::module_& m) {
  using modalcpp::ModalWheel;
  py::class_<ModalWheel>(m, "ModalWheel")
      .def(py::init<double, const VectorXd&, const VectorXd&, const VectorXd&>(), "mass"_a,
           "frequencies_hz"_a, "modal_masses"_a, "damping"_a)
      .def(py::init<const ModalWheel&>(), "other"_a)
      .def_static("from_modes",
                  py::overload_cast<const VectorXd&, const VectorXd&, const VectorXd&>(
                      &ModalWheel::from_modes),
                  "omega"_a, "contact_shapes"_a, "damping"_a)
      .def_static("from_modes",
                  py::overload_cast<const VectorXd&, const VectorXd&, const VectorXd&,
                                    const VectorXd&>(&ModalWheel::from_modes),
                  "omega"_a, "contact_shapes"_a, "damping"_a, "load_shapes"_a)
      .def_static("representative", &ModalWheel::representative)
      .def_property_readonly("mode_count", &ModalWheel::mode_count)
      .def_property_readonly("omega", &ModalWheel::omega)
      .def_property_readonly("contact_shapes", &ModalWheel::contact_shapes)
      .def_property_readonly("damping", &ModalWheel::damping)
      .def_property_readonly("load_shapes", &ModalWheel::load_shapes)
      .def_property_readonly("load_at_contact", &ModalWheel::load_at_contact)
      .def("static_deformation_modal", &ModalWheel::static_deformation_modal, "load"_a)
      .def("quiet_start_modal", &ModalWheel::quiet_start_modal, "x_w0"_a, "load"_a)
      .def_property_readonly("is_rigid", &ModalWheel::is_rigid)
      .def("receptance_array", &ModalWheel::receptance, "f_hz"_a)
      .def("rigid_displacement_modal", &ModalWheel::rigid_displacement_modal, "x_w0"_a);

  using modalcpp::HertzContact;
  py::class_<HertzContact>(m, "HertzContact")
      .def(py::init<double>(), "c_h"_a = 9.41e10)
      .def(py::init<const HertzContact&>(), "other"_a)
      .def_property_readonly("c_h", &HertzContact::c_h)
      .def("force_scalar", &HertzContact::force, "delta"_a)
      .def("stiffness_scalar", &HertzContact::stiffness, "delta"_a)
      .def("static_compression", &HertzContact::static_compression, "load"_a)
      .def("linear_stiffness", &HertzContact::linear_stiffness, "load"_a);

  using modalcpp::TrackStateSpace;
  py::class_<TrackStateSpace>(m, "TrackStateSpace")
      .def_readonly("A", &TrackStateSpace::A)
      .def_readonly("B", &TrackStateSpace::B)
      .def_readonly("C", &TrackStateSpace::C)
      .def_property_readonly("size", &TrackStateSpace::size);

  using modalcpp::Track;
  py::class_<Track>(m, "Track")
      .def_property_readonly("state_space", &Track::state_space)
      .def("describe", &Track::describe)
      .def("receptance_array", &Track::receptance, "f_hz"_a)
      .def_property_readonly("static_compliance", &Track::static_compliance)
      .def("static_state", &Track::static_state, "load"_a);

  using modalcpp::LumpedTrack;
  py::class_<LumpedTrack, Track>(m, "LumpedTrack")
      .def(py::init<double, double, double>(), "mass"_a, "stiffness"_a, "damping"_a)
      .def_readonly("mass", &LumpedTrack::mass)
      .def_readonly("stiffness", &LumpedTrack::stiffness)
      .def_readonly("damping", &LumpedTrack::damping);

  using modalcpp::EquivalentTrack;
  py::class_<EquivalentTrack, Track>(m, "EquivalentTrack")
      .def(py::init<const VectorXd&, const VectorXd&>(), "a"_a, "b"_a)
      .def_property_readonly("a", &EquivalentTrack::a)
      .def_property_readonly("b", &EquivalentTrack::b);

  using modalcpp::TwoLayerTrack;
  py::class_<TwoLayerTrack, Track> two(m, "TwoLayerTrack");
  py::class_<TwoLayerTrack::FitResult>(two, "FitResult")
      .def_readonly("track", &TwoLayerTrack::FitResult::track)
      .def_readonly("rms_error_db", &TwoLayerTrack::FitResult::rms_error_db)
      .def_readonly("max_error_db", &TwoLayerTrack::FitResult::max_error_db)
      .def_readonly("rms_phase_error", &TwoLayerTrack::FitResult::rms_phase_error)
      .def_readonly("iterations", &TwoLayerTrack::FitResult::iterations);

  two.def(py::init<double, double, double, double, double, double>(), "rail_mass"_a,
          "pad_stiffness"_a, "pad_damping"_a, "sleeper_mass"_a, "ballast_stiffness"_a,
          "ballast_damping"_a)
      .def_readonly("rail_mass", &TwoLayerTrack::rail_mass)
      .def_readonly("pad_stiffness", &TwoLayerTrack::pad_stiffness)
      .def_readonly("pad_damping", &TwoLayerTrack::pad_damping)
      .def_readonly("sleeper_mass", &TwoLayerTrack::sleeper_mass)
      .def_readonly("ballast_stiffness", &TwoLayerTrack::ballast_stiffness)
      .def_readonly("ballast_damping", &TwoLayerTrack::ballast_damping)
      .def("equivalent", &TwoLayerTrack::equivalent)
      .def_static("uic60_medium", &TwoLayerTrack::uic60_medium)
      .def_static("fit_receptance",
                  py::overload_cast<const VectorXd&, const Eigen::VectorXcd&>(&TwoLayerTrack::fit),
                  "f_hz"_a, "receptance"_a, py::call_guard<py::gil_scoped_release>())
      .def_static("fit_receptance_from",
                  py::overload_cast<const VectorXd&, const Eigen::VectorXcd&,
                                    const TwoLayerTrack&>(&TwoLayerTrack::fit),
                  "f_hz"_a, "receptance"_a, "initial_guess"_a,
                  py::call_guard<py::gil_scoped_release>());
  using modalcpp::RailProperties;
  py::class_<RailProperties>(m, "RailProperties")
      .def(py::init([](double E, double G, double rho, double A, double I, double kappa,
                       double eta) { return RailProperties{E, G, rho, A, I, kappa, eta}; }),
           "youngs_modulus"_a, "shear_modulus"_a, "density"_a, "area"_a, "second_moment"_a,
           "shear_coefficient"_a, "loss_factor"_a)
      .def_static("uic60", &RailProperties::uic60)
      .def_readwrite("youngs_modulus", &RailProperties::youngs_modulus)
      .def_readwrite("shear_modulus", &RailProperties::shear_modulus)
      .def_readwrite("density", &RailProperties::density)
      .def_readwrite("area", &RailProperties::area)
      .def_readwrite("second_moment", &RailProperties::second_moment)
      .def_readwrite("shear_coefficient", &RailProperties::shear_coefficient)
      .def_readwrite("loss_factor", &RailProperties::loss_factor)
      .def_property_readonly("mass_per_length", &RailProperties::mass_per_length);

  using modalcpp::SupportProperties;
  py::class_<SupportProperties>(m, "SupportProperties")
      .def(py::init([](double kp, double etap, double ms, double kb, double etab, double d) {
             return SupportProperties{kp, etap, ms, kb, etab, d};
           }),
           "pad_stiffness"_a, "pad_loss_factor"_a, "sleeper_mass"_a, "ballast_stiffness"_a,
           "ballast_loss_factor"_a, "sleeper_spacing"_a)
      .def_static("medium_pads", &SupportProperties::medium_pads)
      .def_readwrite("pad_stiffness", &SupportProperties::pad_stiffness)
      .def_readwrite("pad_loss_factor", &SupportProperties::pad_loss_factor)
      .def_readwrite("sleeper_mass", &SupportProperties::sleeper_mass)
      .def_readwrite("ballast_stiffness", &SupportProperties::ballast_stiffness)
      .def_readwrite("ballast_loss_factor", &SupportProperties::ballast_loss_factor)
      .def_readwrite("sleeper_spacing", &SupportProperties::sleeper_spacing);

  m.def(
      "infinite_rail_receptance",
      [](const RailProperties& rail, const SupportProperties& support, const VectorXd& f_hz,
         const std::string& theory) {
        return modalcpp::infinite_rail_receptance(rail, support, f_hz, theory_from_string(theory));
      },
      "rail"_a, "support"_a, "f_hz"_a, "theory"_a = "euler_bernoulli",
      py::call_guard<py::gil_scoped_release>());
}

}  // namespace modalcpp_bindings
