// Evaluator::step allocates nothing after setup: malloc/calloc/realloc are interposed (glibc
// lets the executable replace them; operator new and Eigen both end in malloc) and counted
// while steps run. Skipped under AddressSanitizer, which owns malloc itself.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <vector>

#include "nn_test_util.hpp"
#include "wdt/nn/model.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define WDT_NN_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WDT_NN_COUNT_MALLOC 0
#endif
#endif
#ifndef WDT_NN_COUNT_MALLOC
#define WDT_NN_COUNT_MALLOC 1
#endif

namespace {
std::atomic<long> g_allocs{0};
}

#if WDT_NN_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace wdt {
namespace {

class NoAlloc : public ::testing::TestWithParam<const char*> {};

TEST_P(NoAlloc, StepAllocatesNothing) {
  if (!WDT_NN_COUNT_MALLOC) GTEST_SKIP() << "malloc is owned by the sanitizer";
  auto model = load_model(test::nn_data(std::string(GetParam()) + ".wdtm"));
  for (const int batch : {1, 3, 64}) {
    Evaluator ev(model, batch);
    ModelState st(*model, batch);
    std::vector<std::vector<float>> in, out;
    for (const auto& g : model->inputs())
      in.emplace_back(static_cast<std::size_t>(g.size * batch), 0.25f);
    for (const auto& o : model->outputs()) out.emplace_back(static_cast<std::size_t>(o.size * batch));
    std::vector<const float*> in_p;
    std::vector<float*> out_p;
    for (auto& v : in) in_p.push_back(v.data());
    for (auto& v : out) out_p.push_back(v.data());
    const long before = g_allocs.load();
    for (int k = 0; k < 10; ++k) {
      ev.step(in_p, st, out_p);
      st.reset(batch - 1);
    }
    EXPECT_EQ(g_allocs.load() - before, 0) << "batch " << batch;
  }
  // The counter itself works: a vector allocates.
  const long before = g_allocs.load();
  std::vector<float> probe(100);
  EXPECT_GE(g_allocs.load() - before, 1);
  EXPECT_EQ(probe.size(), 100u);
}

INSTANTIATE_TEST_SUITE_P(Architectures, NoAlloc, ::testing::Values("mlp", "gru_ac", "conv"));

}  // namespace
}  // namespace wdt
