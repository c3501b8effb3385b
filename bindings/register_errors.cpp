#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "modalcpp/errors.hpp"

namespace py = pybind11;

namespace modalcpp_bindings {

void register_errors(py::module_& m) {
  // modalcpp::InvalidArgument -> ValueError (same message).
  // modalcpp::SolverError -> modalcpp.SolverError(RuntimeError) with .flag and .time.
  static py::handle solver_error =
      py::exception<modalcpp::SolverError>(m, "SolverError", PyExc_RuntimeError).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const modalcpp::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const modalcpp::SolverError& e) {
      py::gil_scoped_acquire gil;
      py::object instance = py::reinterpret_borrow<py::object>(solver_error)(e.what());
      instance.attr("flag") = e.flag();
      instance.attr("time") = e.time();
      PyErr_SetObject(solver_error.ptr(), instance.ptr());
    }
  });
}

}  // namespace modalcpp_bindings
