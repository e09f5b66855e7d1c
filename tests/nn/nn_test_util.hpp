#pragma once
// Shared helpers of the nn tests: golden fixtures (tests/data/nn, written by
// tools/train_py/wdt_train/make_golden.py) and replaying them through an Evaluator.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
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

/// Skips the calling test when WDT_NN_ISA forces a kernel level this CPU cannot run (ctest runs
/// the parity tests once per level, tests/nn/CMakeLists.txt).
#define WDT_SKIP_UNLESS_FORCED_ISA_RUNS()                                                          \
  do {                                                                                             \
    const char* isa_env = std::getenv("WDT_NN_ISA");                                               \
    const auto isa_forced = isa_env ? ::wdt::parse_nn_isa(isa_env) : std::nullopt;                 \
    if (isa_forced && !::wdt::nn_isa_runs_here(*isa_forced)) GTEST_SKIP() << "CPU lacks " << isa_env; \
  } while (false)

/// Every output and hidden state of replaying the golden sequence, concatenated in step order.
/// With per_agent, each agent runs alone (batch 1) instead of all together. kernels: the
/// process-wide choice when null.
inline std::vector<float> replay(const std::shared_ptr<const Model>& model, const nlohmann::json& g, bool per_agent,
                                 const NnKernelSet* kernels, std::vector<float>* want = nullptr) {
  const int batch = g.at("batch").get<int>();
  const int lanes = per_agent ? batch : 1;
  const int b_eval = per_agent ? 1 : batch;
  Evaluator ev(model, b_eval, kernels ? *kernels : default_nn_kernels());
  std::vector<ModelState> states;
  for (int l = 0; l < lanes; ++l) states.emplace_back(*model, b_eval);
  std::vector<float> all_got;
  auto compare = [&](const std::vector<float>& got, const std::vector<float>& wanted, std::size_t at) {
    all_got.insert(all_got.end(), got.begin(), got.end());
    if (want) want->insert(want->end(), wanted.begin() + static_cast<std::ptrdiff_t>(at),
                           wanted.begin() + static_cast<std::ptrdiff_t>(at + got.size()));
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
        if (s < 0) throw std::runtime_error("golden state " + name + " is not in the model");
        std::vector<float> got(st.slot(s), st.slot(s) + st.slot_size(s) * st.batch());
        compare(got, floats(v), got.size() * static_cast<std::size_t>(l));
      }
    }
  }
  return all_got;
}

/// Largest |a - b| (a and b of equal size).
inline double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return 1e30;
  double err = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) err = std::max(err, static_cast<double>(std::fabs(a[i] - b[i])));
  return err;
}

/// Largest |C++ - PyTorch| over every step's outputs and hidden states (see replay).
inline double replay_error(const std::shared_ptr<const Model>& model, const nlohmann::json& g, bool per_agent = false,
                           const NnKernelSet* kernels = nullptr) {
  std::vector<float> want;
  const std::vector<float> got = replay(model, g, per_agent, kernels, &want);
  return max_abs_diff(got, want);
}

}  // namespace wdt::test
