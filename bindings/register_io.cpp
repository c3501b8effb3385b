// Bindings of the io module: Matrix Market files and named-DOF maps.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "doc_io.hpp"
#include "modalcpp/io/dof_map.hpp"
#include "modalcpp/io/matrix_market.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace modalcpp_bindings {

void register_io(py::module_& m) {
  m.def("read_matrix_market", &modalcpp::read_matrix_market, "path"_a,
        py::call_guard<py::gil_scoped_release>(), doc_io::read_matrix_market);
  m.def("write_matrix_market", &modalcpp::write_matrix_market, "path"_a, "matrix"_a,
        "symmetric"_a = true, py::call_guard<py::gil_scoped_release>(), doc_io::write_matrix_market);
  m.def("read_dof_map_csv", &modalcpp::read_dof_map_csv, "path"_a,
        py::call_guard<py::gil_scoped_release>(), doc_io::read_dof_map_csv);
  m.def("write_dof_map_csv", &modalcpp::write_dof_map_csv, "path"_a, "dofs"_a,
        py::call_guard<py::gil_scoped_release>(), doc_io::write_dof_map_csv);
}

}  // namespace modalcpp_bindings
