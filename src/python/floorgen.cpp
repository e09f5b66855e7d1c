// Bindings of the generated test floors (wdt/floorgen): the trainer's --tasks gen:N[:SEED] gets
// the very floors wdt_bench --maps gen:N[:SEED] runs.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/registry.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/floorgen/generated_floors.hpp"

namespace py = pybind11;
using wdt::Error;

WDT_PY_PART(floorgen) {
  m.def(
      "generated_floors",
      [](const std::string& entry, const std::filesystem::path& floors_dir, std::size_t threads,
         const std::string& option) {
        const auto request = wdt::parse_generated_floors(entry, option);
        if (!request) throw Error("", option, "'" + entry + "' is not gen:N or gen:N:SEED");
        wdt::ThreadPool pool(threads);
        std::vector<std::filesystem::path> files;
        for (int i = 0; i < request->count; ++i)
          files.push_back(
              wdt::prepare_generated_floor(request->seed, i, floors_dir, wdt::TracerConfig{}, pool).yaml);
        return files;
      },
      py::arg("entry"), py::arg("floors_dir"), py::arg("threads") = 0, py::arg("option") = "--tasks",
      py::call_guard<py::gil_scoped_release>(),
      "The map files of the floors of 'gen:N[:SEED]' (as wdt_bench --maps gen:N[:SEED]), prepared under "
      "floors_dir (generated, their 10 targets chosen with the tracer, or reused from there).");
}
