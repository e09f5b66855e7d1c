// The `wdt._native` extension module. The bindings stay thin: no logic here.
#include <map>
#include <string>

#include "python/registry.hpp"
#include "wdt/core/error.hpp"

namespace wdt::py {
namespace {
std::map<std::string, InitFn>& parts() {
  static std::map<std::string, InitFn> p;
  return p;
}
}  // namespace
int register_part(const char* name, InitFn fn) {
  parts()[name] = fn;
  return 0;
}
}  // namespace wdt::py

PYBIND11_MODULE(_native, m) {
  m.doc() = "WDT native core: scenes, wireless fields, simulator, learned-model runtime";
  pybind11::register_exception<wdt::Error>(m, "WdtError", PyExc_ValueError);
  for (auto& [name, fn] : wdt::py::parts()) fn(m);
}
