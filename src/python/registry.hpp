#pragma once
// Each binding file registers one init function; module.cpp calls them all in name order.
#include <pybind11/pybind11.h>

namespace wdt::py {
using InitFn = void (*)(pybind11::module_&);
int register_part(const char* name, InitFn fn);
}  // namespace wdt::py

/// WDT_PY_PART(nn) { m.def(...); }  -- defines and registers the binding part `nn`.
#define WDT_PY_PART(name)                                                              \
  static void wdt_py_init_##name(pybind11::module_& m);                                \
  [[maybe_unused]] static const int wdt_py_reg_##name =                                \
      ::wdt::py::register_part(#name, &wdt_py_init_##name);                            \
  static void wdt_py_init_##name(pybind11::module_& m)
