// A small slice of the benchmark with stored results (issue: regression in ctest), and the
// determinism check (the same records with 1 and 2 threads).
//
// Re-bless after a change that is meant to move the numbers:
//   WDT_BLESS=1 ctest --test-dir build/release -R BenchRegression
// which rewrites tests/data/eval/regression_slice.csv; review and commit the diff.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "wdt/core/file_io.hpp"
#include "wdt/eval/runner.hpp"
#include "wdt/nn/kernels.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;

BenchConfig slice_config(std::size_t threads) {
  // The stored records hold on every machine: the learned models' kernels at the x86-64-v2
  // baseline, as wdt_bench runs them (docs/wdtm_format.md "Kernels by ISA").
  set_default_nn_isa("v2");
  BenchConfig c;
  c.maps_dir = fs::path(WDT_SOURCE_DIR) / "maps";
  c.models_dir = fs::path(WDT_SOURCE_DIR) / "models";
  c.cache_dir = fs::path(WDT_BINARY_DIR) / "test_cache";
  c.maps = {"P"};
  c.targets = {1, 4, 7};
  c.seeds = 2;
  c.threads = threads;
  c.progress = false;
  for (const std::string& m : default_methods()) {
    MethodSpec spec = resolve_method(m, c.models_dir);
    if (spec.factory) c.methods.push_back(std::move(spec));  // the navigators that exist
  }
  return c;
}

std::string as_csv(const BenchResult& r) {
  std::ostringstream o;
  o << "method,model,map,target,seed,success,actions,fewest_actions,collisions\n";
  for (const EpisodeRecord& e : r.records)
    o << e.key.method << "," << e.key.model << "," << e.key.map << "," << e.key.target_id << "," << e.key.seed << ","
      << e.success << ","
      << e.actions << "," << e.fewest_actions << "," << e.collisions << "\n";
  return o.str();
}

TEST(BenchRegression, SliceMatchesStoredResults) {
  const BenchResult r = run_benchmark(slice_config(2));
  ASSERT_FALSE(r.records.empty());
  const std::string got = as_csv(r);
  const fs::path stored = fs::path(WDT_TEST_DATA) / "eval" / "regression_slice.csv";
  if (std::getenv("WDT_BLESS") != nullptr) {
    write_file_atomic(stored, got);
    GTEST_SKIP() << "blessed " << stored;
  }
  ASSERT_TRUE(fs::exists(stored)) << "no stored results; run with WDT_BLESS=1 to create " << stored;
  EXPECT_EQ(got, read_file(stored)) << "the benchmark slice moved; if intended, re-bless (see the top of this file)";
}

TEST(BenchRegression, SameRecordsWithOneAndTwoThreads) {
  BenchConfig one = slice_config(1), two = slice_config(2);
  one.seeds = two.seeds = 1;
  const BenchResult a = run_benchmark(one), b = run_benchmark(two);
  ASSERT_EQ(a.records.size(), b.records.size());
  EXPECT_EQ(records_digest(a.records), records_digest(b.records));
  EXPECT_EQ(as_csv(a), as_csv(b));
}

}  // namespace
}  // namespace wdt
