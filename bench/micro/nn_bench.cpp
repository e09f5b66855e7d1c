// One learned-policy step in the C++ runtime (bench/: >= 10x PyTorch at batch 1), in the kernels
// WDT_NN_ISA selects (include/wdt/nn/kernels.hpp; bench/nn_isa.py runs every level against PyTorch).
// The policy is the standard recurrent actor-critic: obs (15 wireless + 3 pose, normalised) ->
// concat -> Linear 64 tanh -> Linear 64 tanh -> GRUCell 64 -> actor 3, critic 1.
// With WDT_NN_BENCH_MODEL=<file.wdtm> the given file is timed instead (bench_nn.py does this so
// both sides run the same weights); otherwise the same architecture with random weights.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/nn/kernels.hpp"
#include "wdt/nn/model.hpp"
#include "wdt/nn/wdtm_file.hpp"

namespace {

std::shared_ptr<const wdt::Model> bench_model() {
  if (const char* path = std::getenv("WDT_NN_BENCH_MODEL")) return wdt::load_model(path);
  std::string manifest = R"({"format":"wdtm",
    "inputs":[{"name":"wireless","shape":[15],"offset":"no","scale":"ns"},{"name":"pose","shape":[3]}],
    "states":[{"name":"h","size":64,"update":"h1"}],
    "ops":[{"op":"Concat","inputs":["wireless","pose"],"outputs":["x"]},
      {"op":"Linear","inputs":["x"],"outputs":["l0"],"weight":"w0","bias":"b0"},
      {"op":"Tanh","inputs":["l0"],"outputs":["a0"]},
      {"op":"Linear","inputs":["a0"],"outputs":["l1"],"weight":"w1","bias":"b1"},
      {"op":"Tanh","inputs":["l1"],"outputs":["a1"]},
      {"op":"GRUCell","inputs":["a1","h"],"outputs":["h1"],"weight_ih":"wi","weight_hh":"wh","bias_ih":"bi","bias_hh":"bh"},
      {"op":"Linear","inputs":["h1"],"outputs":["actor"],"weight":"wa","bias":"ba"},
      {"op":"Linear","inputs":["h1"],"outputs":["critic"],"weight":"wc","bias":"bc"}],
    "outputs":["actor","critic"],"tensors":[)";
  const std::vector<std::pair<std::string, std::vector<int>>> tensors = {
      {"no", {15}}, {"ns", {15}}, {"w0", {64, 18}}, {"b0", {64}}, {"w1", {64, 64}}, {"b1", {64}},
      {"wi", {192, 64}}, {"wh", {192, 64}}, {"bi", {192}}, {"bh", {192}},
      {"wa", {3, 64}}, {"ba", {3}}, {"wc", {1, 64}}, {"bc", {1}}};
  std::string data;
  wdt::Rng rng(wdt::derive_seed({"nn_bench", "weights"}));
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    int n = 1;
    for (int d : tensors[i].second) n *= d;
    manifest += std::string(i ? "," : "") + "{\"name\":\"" + tensors[i].first + "\",\"shape\":[" +
                std::to_string(tensors[i].second[0]) +
                (tensors[i].second.size() > 1 ? "," + std::to_string(tensors[i].second[1]) : "") +
                "],\"offset\":" + std::to_string(data.size()) + "}";
    for (int k = 0; k < n; ++k) {
      const auto v = static_cast<float>(rng.uniform(-0.2, 0.2));
      data.append(reinterpret_cast<const char*>(&v), 4);
    }
  }
  manifest += "]}";
  return wdt::load_model_from_bytes(wdt::write_wdtm_container(manifest, data), "nn_bench");
}

void BM_PolicyStep(benchmark::State& bs) {
  static const auto model = bench_model();
  const int batch = static_cast<int>(bs.range(0));
  wdt::Evaluator ev(model, batch);
  wdt::ModelState st(*model, batch);
  wdt::Rng rng(wdt::derive_seed({"nn_bench", "inputs"}));
  std::vector<std::vector<float>> in, out;
  std::vector<const float*> in_p;
  std::vector<float*> out_p;
  for (const auto& g : model->inputs()) {
    in.emplace_back(static_cast<std::size_t>(g.size * batch));
    for (float& v : in.back()) v = static_cast<float>(rng.normal());
    in_p.push_back(in.back().data());
  }
  for (const auto& o : model->outputs()) {
    out.emplace_back(static_cast<std::size_t>(o.size * batch));
    out_p.push_back(out.back().data());
  }
  for (auto _ : bs) {
    ev.step(in_p, st, out_p);
    benchmark::DoNotOptimize(out_p[0][0]);
  }
  bs.SetItemsProcessed(bs.iterations() * batch);
}
BENCHMARK(BM_PolicyStep)->Arg(1)->Arg(64);

}  // namespace

int main(int argc, char** argv) {
  try {
    const wdt::NnKernelSet& kernels = wdt::default_nn_kernels();
    benchmark::AddCustomContext("nn_kernels", std::string(wdt::nn_isa_name(kernels.isa)) + " (" + kernels.simd() +
                                                  ") from " + kernels.origin);
  } catch (const wdt::Error& e) {
    std::fprintf(stderr, "nn_bench: error: %s\n", e.what());
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
