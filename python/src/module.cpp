// The extension module steady._steady: the three layers as submodules otg, control and sim
// (sim only when built with the MuJoCo layer), registered in sys.modules so that
// python/steady/{otg,control,sim}.py re-export them.

#include <exception>
#include <mutex>
#include <utility>

#include "common.hpp"

namespace py = pybind11;

namespace steady::python {
namespace {

std::mutex pending_mutex;
std::exception_ptr pending;  // the first Python exception of a callback, not raised yet

py::module_ add_layer(py::module_& m, const char* name) {
  py::module_ sub = m.def_submodule(name);
  const std::string public_name = std::string("steady.") + name;
  // Classes show as steady.otg.Generator (help(), repr, pickling), where users import them.
  sub.attr("__name__") = public_name;
  py::module_::import("sys").attr("modules")[py::str(std::string("steady._steady.") + name)] = sub;
  sub.attr("__name__") = public_name;
  return sub;
}

}  // namespace

void store_pending_error(py::error_already_set& error) noexcept {
  std::lock_guard lock(pending_mutex);
  if (!pending) pending = std::make_exception_ptr(std::move(error));
}

void raise_pending_error() {
  std::exception_ptr e;
  {
    std::lock_guard lock(pending_mutex);
    std::swap(e, pending);
  }
  if (e) std::rethrow_exception(e);
}

}  // namespace steady::python

PYBIND11_MODULE(_steady, m) {
  namespace sp = steady::python;
  m.doc() = "steady's C++ layers; import steady.otg, steady.control and steady.sim instead.";
  py::module_ otg = sp::add_layer(m, "otg");
  sp::bind_otg(otg);
  py::module_ control = sp::add_layer(m, "control");
  sp::bind_control(control);
#ifdef STEADY_PYTHON_SIM
  py::module_ sim = sp::add_layer(m, "sim");
  sp::bind_sim(sim);
  m.attr("HAS_SIM") = true;
#else
  m.attr("HAS_SIM") = false;
#endif
}
