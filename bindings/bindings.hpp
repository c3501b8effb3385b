#pragma once
// Thin pybind11 bindings of the modalcpp C++ library: one register_<module>.cpp per module
// folder of cpp/include/modalcpp/. No numerics here: argument conversion, GIL release and
// exception translation only.
#include <pybind11/pybind11.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/impact/impact_model.hpp"

namespace modalcpp_bindings {

// The interrupt callback of long runs: takes the GIL briefly and runs Python's signal
// handlers; true when one raised (Ctrl-C: KeyboardInterrupt, left set for interruptible).
inline bool python_signal_raised() {
  pybind11::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}
// Runs `run` without the GIL; an interrupt raised by a signal handler reaches Python as
// that handler's exception (KeyboardInterrupt), otherwise as modalcpp.SolverError.
template <class F>
auto interruptible(F&& run) -> decltype(run()) {
  try {
    pybind11::gil_scoped_release release;
    return run();
  } catch (const modalcpp::Interrupted&) {
    if (PyErr_Occurred()) throw pybind11::error_already_set();
    throw;
  }
}

// Pickling of a plain struct T by its members (what py::pickle needs, written once): the
// state is the tuple of the given members in order, an enum as its underlying integer;
// T must be default-constructible. List every data member, so that nothing is lost.
namespace detail {
template <class M>
auto pickle_value(const M& v) {
  if constexpr (std::is_enum_v<M>) {
    return static_cast<std::underlying_type_t<M>>(v);
  } else {
    return v;
  }
}
template <class M>
M unpickle_value(const pybind11::handle& h) {
  if constexpr (std::is_enum_v<M>) {
    return static_cast<M>(h.cast<std::underlying_type_t<M>>());
  } else {
    return h.cast<M>();
  }
}
}  // namespace detail

template <class T, class... M>
auto pickle_members(const char* name, M T::*... members) {
  return pybind11::pickle(
      [members...](const T& v) { return pybind11::make_tuple(detail::pickle_value(v.*members)...); },
      [name, members...](const pybind11::tuple& t) {
        if (t.size() != sizeof...(M))
          throw std::runtime_error(std::string(name) + ": invalid pickle state");
        T v;
        std::size_t i = 0;
        ((v.*members = detail::unpickle_value<M>(t[i++])), ...);
        return v;
      });
}

// pickle_members added to the already registered class T (so that a module's pickles can
// sit apart from its long registration function).
template <class T, class... M>
void add_member_pickle(const char* name, M T::*... members) {
  auto cls = pybind11::reinterpret_borrow<pybind11::class_<T>>(pybind11::type::of<T>());
  cls.def(pickle_members<T>(name, members...));
}

// "bdf" / "adams", "paper_transform" / "zero_modal" / "rigid_only" (InvalidArgument
// naming variant / initial_condition otherwise); defined in register_impact.cpp.
modalcpp::CvodeVariant variant_from_string(const std::string& s);
modalcpp::InitialCondition initial_from_string(const std::string& s);

void register_core(pybind11::module_& m);
void register_modal(pybind11::module_& m);
void register_contact(pybind11::module_& m);
void register_wheel(pybind11::module_& m);
void register_track(pybind11::module_& m);
void register_excitation(pybind11::module_& m);
void register_integrate(pybind11::module_& m);
void register_impact(pybind11::module_& m);
void register_accuracy(pybind11::module_& m);
void register_acoustics(pybind11::module_& m);
void register_io(pybind11::module_& m);

}  // namespace modalcpp_bindings
