#pragma once
// Shared helpers of the nn tests: golden fixtures (tests/data/nn, written by
// tools/train_py/wdt_train/make_golden.py) and replaying them through an Evaluator.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "wdt/core/file_io.hpp"
#include "wdt/nn/model.hpp"

namespace wdt::test {

inline std::string nn_data(const std::string& name) { return std::string(WDT_TEST_DATA) + "/nn/" + name; }

inline std::vector<float> floats(const nlohmann::json& a) {
  std::vector<float> v;
  for (const auto& x : a) v.push_back(x.get<float>());
  return v;
}

inline nlohmann::json golden(const std::string& arch) {
  return nlohmann::json::parse(read_file(nn_data(arch + ".golden.json")));
}

/// Largest |C++ - PyTorch| over every step's outputs and hidden states. With per_agent, each
/// agent runs alone (batch 1) instead of all together, which must give the same numbers.
inline double replay_error(const std::shared_ptr<const Model>& model, const nlohmann::json& g, bool per_agent = false) {
  const int batch = g.at("batch").get<int>();
  const int lanes = per_agent ? batch : 1;
  const int b_eval = per_agent ? 1 : batch;
  Evaluator ev(model, b_eval);
  std::vector<ModelState> states;
  for (int l = 0; l < lanes; ++l) states.emplace_back(*model, b_eval);
  double err = 0.0;
  auto compare = [&](const std::vector<float>& got, const std::vector<float>& want, std::size_t at) {
    for (std::size_t i = 0; i < got.size(); ++i)
      err = std::max(err, static_cast<double>(std::fabs(got[i] - want[at + i])));
  };
  for (const auto& step : g.at("steps")) {
    for (const auto& a : step.at("reset")) {
      const int agent = a.get<int>();
      if (per_agent) states[static_cast<std::size_t>(agent)].reset();
      else states[0].reset(agent);
    }
    for (int l = 0; l < lanes; ++l) {
      std::map<std::string, std::vector<float>> in;
      for (const auto& [name, v] : step.at("inputs").items()) {
        std::vector<float> all = floats(v);
        const std::size_t n = all.size() / static_cast<std::size_t>(lanes);
        in[name].assign(all.begin() + static_cast<std::ptrdiff_t>(n * static_cast<std::size_t>(l)),
                        all.begin() + static_cast<std::ptrdiff_t>(n * static_cast<std::size_t>(l + 1)));
      }
      ModelState& st = states[static_cast<std::size_t>(l)];
      auto out = ev.forward(in, st);
      for (const auto& [name, v] : step.at("outputs").items()) {
        const std::vector<float>& got = out.at(name);
        compare(got, floats(v), got.size() * static_cast<std::size_t>(l));
      }
      for (const auto& [name, v] : step.at("states").items()) {
        const int s = model->state_index(name);
        if (s < 0) return 1e30;
        std::vector<float> got(st.slot(s), st.slot(s) + st.slot_size(s) * st.batch());
        compare(got, floats(v), got.size() * static_cast<std::size_t>(l));
      }
    }
  }
  return err;
}

}  // namespace wdt::test
