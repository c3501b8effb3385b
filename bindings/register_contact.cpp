// Bindings of the contact module: the Hertz law.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "bindings.hpp"
#include "doc_contact.hpp"
#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/contact/hertz_patch.hpp"
#include "modalcpp/core/validation.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace modalcpp_bindings {

void register_contact(py::module_& m) {
  using modalcpp::HertzContact;
  py::class_<HertzContact>(m, "HertzContact", doc_contact::HertzContact_class)
      .def(py::init<double>(), "c_h"_a = 9.41e10, doc_contact::HertzContact_init)
      .def(py::init<const HertzContact&>(), "other"_a, doc_contact::HertzContact_init)
      .def_property_readonly("c_h", &HertzContact::c_h, doc_contact::HertzContact_c_h)
      .def("force_array",
           py::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&>(&HertzContact::force,
                                                                       py::const_),
           "delta"_a, doc_contact::HertzContact_force_array)
      .def("stiffness_array",
           py::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&>(
               &HertzContact::stiffness, py::const_),
           "delta"_a, doc_contact::HertzContact_stiffness_array)
      .def(
          "series_force_scalar",
          [](const HertzContact& h, double u, double c) {
            modalcpp::check::finite("c", c);
            modalcpp::check::non_negative("c", c);
            double delta = 0.0;
            const double f = h.series_force(u, c, &delta);
            return py::make_tuple(f, delta);
          },
          "u"_a, "c"_a, doc_contact::HertzContact_series_force_scalar)
      .def("series_stiffness_scalar", &HertzContact::series_stiffness, "delta"_a, "c"_a, doc_contact::HertzContact_series_stiffness_scalar)
      .def("static_compression", &HertzContact::static_compression, "load"_a, doc_contact::HertzContact_static_compression)
      .def("linear_stiffness", &HertzContact::linear_stiffness, "load"_a, doc_contact::HertzContact_linear_stiffness);

  using modalcpp::HertzPatch;
  py::class_<HertzPatch>(m, "HertzPatch", doc_contact::HertzPatch_class)
      .def_readonly("a", &HertzPatch::a, doc_contact::HertzPatch_a)
      .def_readonly("b", &HertzPatch::b, doc_contact::HertzPatch_b)
      .def_readonly("approach", &HertzPatch::approach, doc_contact::HertzPatch_approach)
      .def_readonly("max_pressure", &HertzPatch::max_pressure, doc_contact::HertzPatch_max_pressure)
      .def_readonly("c_h", &HertzPatch::c_h, doc_contact::HertzPatch_c_h)
      .def(py::pickle(
          [](const HertzPatch& p) {
            return py::make_tuple(p.a, p.b, p.approach, p.max_pressure, p.c_h);
          },
          [](const py::tuple& t) {
            if (t.size() != 5) throw std::runtime_error("HertzPatch: invalid pickle state");
            return HertzPatch{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(),
                              t[3].cast<double>(), t[4].cast<double>()};
          }));
  m.def("hertz_patch", &modalcpp::hertz_patch, "wheel_radius"_a, "rail_radius"_a, "load"_a,
        "youngs_modulus"_a, "poisson_ratio"_a, "wheel_transverse_radius"_a, doc_contact::hertz_patch);
}

}  // namespace modalcpp_bindings
