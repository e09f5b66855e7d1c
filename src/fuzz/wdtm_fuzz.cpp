// libFuzzer target for the .wdtm reader and evaluator. Each input is tried twice: as is (the
// container checks: sizes, magic, version, checksum) and with its last 8 bytes replaced by the
// correct checksum, so mutations reach the manifest parser, the graph checks and evaluation.
// Any exception other than wdt::Error, any crash or sanitizer report is a bug.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/nn/kernels.hpp"
#include "wdt/nn/model.hpp"
#include "wdt/nn/wdtm_file.hpp"

namespace {

void try_load_and_run(const std::string& bytes) {
  std::shared_ptr<const wdt::Model> model;
  try {
    model = wdt::load_model_from_bytes(bytes, "fuzz.wdtm");
  } catch (const wdt::Error&) {
    return;  // the expected outcome for almost every input
  }
  // A model that loads must evaluate; keep the per-step work small so the fuzzer stays fast.
  std::size_t total = 0;
  for (const auto& v : model->values()) total += static_cast<std::size_t>(v.size);
  if (total > (std::size_t{1} << 20)) return;
  constexpr int kBatch = 2;
  // The built-in kernels: they are inside wdt_nn, which is instrumented (the kernel objects are not).
  wdt::Evaluator ev(model, kBatch, wdt::builtin_nn_kernels());
  wdt::ModelState st(*model, kBatch);
  std::vector<std::vector<float>> in, out;
  std::vector<const float*> in_p;
  std::vector<float*> out_p;
  for (const auto& g : model->inputs()) in.emplace_back(static_cast<std::size_t>(g.size) * kBatch, 0.5f);
  for (const auto& o : model->outputs()) out.emplace_back(static_cast<std::size_t>(o.size) * kBatch);
  for (auto& v : in) in_p.push_back(v.data());
  for (auto& v : out) out_p.push_back(v.data());
  ev.step(in_p, st, out_p);
  st.reset(1);
  ev.step(in_p, st, out_p);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  try_load_and_run(bytes);
  if (size >= 8) {
    const std::uint64_t sum = wdt::wdtm_checksum(std::string_view(bytes).substr(0, size - 8));
    for (int i = 0; i < 8; ++i) bytes[size - 8 + static_cast<std::size_t>(i)] = static_cast<char>((sum >> (8 * i)) & 0xFFu);
    try_load_and_run(bytes);
  }
  return 0;
}
