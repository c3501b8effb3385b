// Bindings of the core module: exceptions, version and build information, the example
// systems.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "doc_core.hpp"
#include "modalcpp/core/build_info.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/examples.hpp"
#include "modalcpp/core/version.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace modalcpp_bindings {

void register_core(py::module_& m) {
  // modalcpp::InvalidArgument -> ValueError (same message).
  // modalcpp::SolverError -> modalcpp.SolverError(RuntimeError) with .flag and .time.
  static py::handle solver_error =
      py::exception<modalcpp::SolverError>(m, "SolverError", PyExc_RuntimeError).release();
  solver_error.attr("__doc__") = py::str(doc_core::SolverError_class);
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

  m.attr("__version__") = modalcpp::version();
  m.def(
      "build_info",
      [] {
        const modalcpp::BuildInfo b = modalcpp::build_info();
        pybind11::dict d;
        d["version"] = b.version;
        d["sundials_version"] = b.sundials_version;
        d["sundials_mpi"] = b.sundials_mpi;
        d["eigen_version"] = b.eigen_version;
        d["spectra_version"] = b.spectra_version;
        d["compiler"] = b.compiler;
        d["lapack"] = b.lapack;
        d["dense_eigensolver"] = b.dense_eigensolver;
        d["blas"] = b.blas;
        d["lapack_library"] = b.lapack_library;
        d["cholmod"] = b.cholmod;
        d["cholmod_version"] = b.cholmod_version;
        d["sparse_factorization"] = b.sparse_factorization;
        d["mumps"] = b.mumps;
        d["mumps_version"] = b.mumps_version;
        d["sturm_factorization"] = b.sturm_factorization;
        return d;
      },
      "What this build was compiled with: a dict of library versions (modalcpp, SUNDIALS "
      "and whether it has MPI, Eigen, Spectra), the compiler, whether LAPACK/BLAS are used "
      "(lapack, blas), the dense eigensolver solve_modes uses and the library serving "
      "LAPACK at run time (lapack_library), whether CHOLMOD is used (cholmod, cholmod_version; "
      "a build with it is GPL-bound) and what factors sparse band modes by default "
      "(sparse_factorization), whether MUMPS is used (mumps, mumps_version; CeCILL-C) and "
      "what counts the eigenvalues below a cut-off by default (sturm_factorization).");

  py::module_ ex = m.def_submodule("examples", "Small systems from the paper and for tests.");
  ex.def("spring_chain", &modalcpp::examples::spring_chain, "masses"_a, "springs"_a, doc_core::spring_chain);
  ex.def("three_dof", &modalcpp::examples::three_dof, doc_core::three_dof);
  ex.def("free_free_pair", &modalcpp::examples::free_free_pair, "m1"_a = 1.0, "m2"_a = 2.0,
         "k"_a = 3.0, doc_core::free_free_pair);
}

}  // namespace modalcpp_bindings
