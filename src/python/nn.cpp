// Bindings of the learned-model runtime (wdt/nn/model.hpp): wdt._native.NnModel and NnState.
// Thin: argument checks and numpy conversion only; the step itself runs without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "python/registry.hpp"
#include "wdt/core/error.hpp"
#include "wdt/nn/model.hpp"

namespace py = pybind11;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

/// A loaded model plus one evaluator (so one NnModel is used by one Python thread at a time).
struct PyNnModel {
  std::shared_ptr<const wdt::Model> model;
  std::unique_ptr<wdt::Evaluator> evaluator;

  explicit PyNnModel(const std::string& path) : model(wdt::load_model(path)) {}

  py::dict step(const py::dict& inputs, wdt::ModelState& state) {
    const wdt::Model& m = *model;
    const int batch = state.batch();
    if (state.num_slots() != static_cast<int>(m.states().size()))
      throw wdt::Error(m.source(), "state", "made for another model");
    std::vector<FloatArray> keep;
    std::vector<const float*> in_ptrs;
    for (const auto& g : m.inputs()) {
      if (!inputs.contains(g.name)) throw wdt::Error(m.source(), "inputs." + g.name, "missing");
      FloatArray a = FloatArray::ensure(inputs[py::str(g.name)]);
      if (!a || a.ndim() < 1 || a.shape(0) != batch || a.size() != static_cast<py::ssize_t>(batch) * g.size)
        throw wdt::Error(m.source(), "inputs." + g.name,
                         "expected a float32 array [" + std::to_string(batch) + ", " + std::to_string(g.size) +
                             "] (batch = state's batch)");
      in_ptrs.push_back(a.data());
      keep.push_back(std::move(a));
    }
    for (const auto& item : inputs)
      if (m.input_index(py::cast<std::string>(item.first)) < 0)
        throw wdt::Error(m.source(), "inputs." + py::cast<std::string>(item.first), "the model has no such input");
    if (!evaluator || evaluator->max_batch() < batch) evaluator = std::make_unique<wdt::Evaluator>(model, batch);
    std::vector<FloatArray> outs;
    std::vector<float*> out_ptrs;
    for (const auto& o : m.outputs()) {
      outs.emplace_back(std::vector<py::ssize_t>{batch, o.size});
      out_ptrs.push_back(outs.back().mutable_data());
    }
    {
      py::gil_scoped_release release;
      evaluator->step(in_ptrs, state, out_ptrs);
    }
    py::dict result;
    for (std::size_t i = 0; i < outs.size(); ++i) result[py::str(m.outputs()[i].name)] = outs[i];
    return result;
  }
};

}  // namespace

WDT_PY_PART(nn) {
  py::class_<wdt::ModelState>(m, "NnState", "Recurrent hidden states of a batch of agents (zero at creation).")
      .def_property_readonly("batch", &wdt::ModelState::batch)
      .def("reset", py::overload_cast<>(&wdt::ModelState::reset), "Zero every agent's states.")
      .def("reset", py::overload_cast<int>(&wdt::ModelState::reset), py::arg("agent"), "Zero one agent's states.")
      .def(
          "slot",
          [](const wdt::ModelState& s, int i) {
            if (i < 0 || i >= s.num_slots()) throw wdt::Error("", "NnState.slot", "index out of range");
            FloatArray a({static_cast<py::ssize_t>(s.batch()), static_cast<py::ssize_t>(s.slot_size(i))});
            std::copy(s.slot(i), s.slot(i) + s.batch() * s.slot_size(i), a.mutable_data());
            return a;
          },
          py::arg("index"), "Copy of state slot `index` as [batch, size].");

  py::class_<PyNnModel>(m, "NnModel", "A .wdtm model loaded by the C++ runtime (wdt/nn/model.hpp).")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("inputs",
                             [](const PyNnModel& s) {
                               std::vector<std::pair<std::string, std::vector<int>>> v;
                               for (const auto& g : s.model->inputs()) v.emplace_back(g.name, g.shape);
                               return v;
                             })
      .def_property_readonly("outputs",
                             [](const PyNnModel& s) {
                               std::vector<std::string> v;
                               for (const auto& o : s.model->outputs()) v.push_back(o.name);
                               return v;
                             })
      .def_property_readonly("states",
                             [](const PyNnModel& s) {
                               std::vector<std::pair<std::string, int>> v;
                               for (const auto& st : s.model->states()) v.emplace_back(st.name, st.size);
                               return v;
                             })
      .def_property_readonly("metadata_json", [](const PyNnModel& s) { return s.model->metadata_json(); })
      .def(
          "new_state", [](const PyNnModel& s, int batch) {
            if (batch < 1) throw wdt::Error(s.model->source(), "new_state", "batch must be >= 1");
            return wdt::ModelState(*s.model, batch);
          },
          py::arg("batch") = 1)
      .def("step", &PyNnModel::step, py::arg("inputs"), py::arg("state"),
           "One step: inputs {group: float32 [batch, size...]} (raw, the model normalises), state "
           "updated in place; returns {output: float32 [batch, size]}.");
}
