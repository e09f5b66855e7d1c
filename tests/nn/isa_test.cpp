// The runtime's kernels by ISA level (include/wdt/nn/kernels.hpp): every level this CPU runs
// matches PyTorch and the other levels, each object really is compiled for its level and exports
// only its entry point, the override is honoured, and a missing or corrupt object falls back to
// the built-in baseline with one line.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "nn/kernel_abi.hpp"
#include "nn_test_util.hpp"
#include "wdt/core/error.hpp"
#include "wdt/nn/kernels.hpp"
#include "wdt/nn/model.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;
using test::golden;
using test::nn_data;

constexpr double kTol = 1e-5;
const char* const kArchs[] = {"mlp", "gru_ac", "conv"};

// The levels this build has and this CPU runs, each loaded (loading must not fail here).
std::vector<NnKernelSet> runnable_levels() {
  std::vector<NnKernelSet> sets{builtin_nn_kernels()};
  for (NnIsa isa : {NnIsa::V2, NnIsa::V3, NnIsa::V4}) {
    if (!nn_isa_built(isa) || !nn_isa_runs_here(isa)) continue;
    std::string why;
    auto set = load_nn_kernels(isa, nn_kernel_dirs(), &why);
    EXPECT_TRUE(set) << why;
    if (set) sets.push_back(*set);
  }
  return sets;
}

// A fresh empty folder under the test's temporary directory.
fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("wdt_nn_isa_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path object_path(NnIsa isa) {
  for (const auto& dir : nn_kernel_dirs())
    if (fs::exists(dir / (std::string("wdt_nn_kernels_") + nn_isa_name(isa) + ".so")))
      return dir / (std::string("wdt_nn_kernels_") + nn_isa_name(isa) + ".so");
  return {};
}

TEST(NnIsa, EveryRunnableLevelMatchesPyTorch) {
  const auto sets = runnable_levels();
  for (const auto& set : sets)
    for (const char* arch : kArchs) {
      auto model = load_model(nn_data(std::string(arch) + ".wdtm"));
      const auto g = golden(arch);
      EXPECT_LT(test::replay_error(model, g, false, &set), kTol)
          << nn_isa_name(set.isa) << " " << arch << " batched";
      EXPECT_LT(test::replay_error(model, g, true, &set), kTol)
          << nn_isa_name(set.isa) << " " << arch << " per agent";
    }
  std::printf("levels run here:");
  for (const auto& set : sets) std::printf(" %s", nn_isa_name(set.isa));
  std::printf("\n");
}

TEST(NnIsa, LevelsAgreeWithEachOtherAndV2IsTheBaselineExactly) {
  const auto sets = runnable_levels();
  for (const char* arch : kArchs) {
    auto model = load_model(nn_data(std::string(arch) + ".wdtm"));
    const auto g = golden(arch);
    std::vector<std::vector<float>> outs;
    for (const auto& set : sets) outs.push_back(test::replay(model, g, false, &set));
    for (std::size_t a = 0; a < sets.size(); ++a)
      for (std::size_t b = a + 1; b < sets.size(); ++b) {
        const double d = test::max_abs_diff(outs[a], outs[b]);
        std::printf("%s: %s vs %s: max |diff| %.3g\n", arch, nn_isa_name(sets[a].isa), nn_isa_name(sets[b].isa), d);
        EXPECT_LT(d, kTol) << arch << ": " << nn_isa_name(sets[a].isa) << " vs " << nn_isa_name(sets[b].isa);
        // The v2 object is the release baseline's code and flags in a shared object: bit for bit
        // the same (a debug build's baseline has no -march, so may differ).
        if (sets[a].isa == NnIsa::Builtin && sets[b].isa == NnIsa::V2 && sets[a].simd() == sets[b].simd()) {
          EXPECT_EQ(d, 0.0) << arch;
        }
      }
  }
}

TEST(NnIsa, EachObjectIsCompiledForItsLevel) {
  for (const auto& set : runnable_levels()) {
    const std::string simd = set.simd();
    EXPECT_EQ(std::string(set.table->isa), nn_isa_name(set.isa));
    switch (set.isa) {
      case NnIsa::Builtin:
        break;  // the project's flags (x86-64-v2 in release, plain x86-64 in debug)
      case NnIsa::V2:
        EXPECT_EQ(simd, "SSE4.2");
        break;
      case NnIsa::V3:
        EXPECT_EQ(simd, "FMA AVX2 AVX SSE4.2");
        break;
      case NnIsa::V4:
        EXPECT_EQ(simd, "AVX512 FMA AVX2 AVX SSE4.2");
        break;
    }
  }
}

TEST(NnIsa, ObjectsExportOnlyTheirEntryPoint) {
  for (NnIsa isa : {NnIsa::V2, NnIsa::V3, NnIsa::V4}) {
    if (!nn_isa_built(isa)) continue;
    const fs::path so = object_path(isa);
    ASSERT_FALSE(so.empty()) << nn_isa_name(isa) << " is built but not found";
    // nm reads the dynamic symbol table without running the object (any CPU).
    FILE* p = popen(("nm -D --defined-only '" + so.string() + "' 2>&1").c_str(), "r");
    ASSERT_TRUE(p);
    std::string out;
    char line[512];
    while (std::fgets(line, sizeof line, p)) out += line;
    ASSERT_EQ(pclose(p), 0) << out;
    std::istringstream lines(out);
    std::vector<std::string> names;
    for (std::string addr, type, name; lines >> addr >> type >> name;) names.push_back(name);
    EXPECT_EQ(names, std::vector<std::string>{WDT_NN_KERNEL_ENTRY}) << so << ":\n" << out;
  }
}

TEST(NnIsa, OverrideIsHonoured) {
  std::ostringstream log;
  const auto dirs = nn_kernel_dirs();
  EXPECT_EQ(select_nn_kernels("builtin", "", dirs, log).isa, NnIsa::Builtin);
  const NnKernelSet v2 = select_nn_kernels("v2", "", dirs, log);
  EXPECT_EQ(v2.isa, NnIsa::V2);
  EXPECT_EQ(fs::path(v2.origin).filename(), "wdt_nn_kernels_v2.so");
  EXPECT_EQ(select_nn_kernels("", "v2", dirs, log).isa, NnIsa::V2) << "the program's default when unset";
  EXPECT_EQ(select_nn_kernels("builtin", "v2", dirs, log).isa, NnIsa::Builtin) << "the variable beats it";
  // Best: the highest level built and runnable, the baseline when that is v2.
  NnIsa best = NnIsa::Builtin;
  for (NnIsa isa : {NnIsa::V3, NnIsa::V4})
    if (nn_isa_built(isa) && nn_isa_runs_here(isa)) best = isa;
  EXPECT_EQ(select_nn_kernels("", "", dirs, log).isa, best);
  EXPECT_EQ(select_nn_kernels("best", "v2", dirs, log).isa, best);
  for (NnIsa isa : {NnIsa::V3, NnIsa::V4})
    if (nn_isa_runs_here(isa) && nn_isa_built(isa)) {
      EXPECT_EQ(select_nn_kernels(nn_isa_name(isa), "", dirs, log).isa, isa);
    }
  EXPECT_EQ(log.str(), "") << "nothing to report when every object loads";
}

TEST(NnIsa, BadOverrideIsOneLineError) {
  std::ostringstream log;
  try {
    select_nn_kernels("avx9", "", nn_kernel_dirs(), log);
    FAIL() << "accepted avx9";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "WDT_NN_ISA: avx9: unknown kernel level (expected v2, v3, v4, builtin or best)");
  }
  for (NnIsa isa : {NnIsa::V3, NnIsa::V4}) {
    if (nn_isa_runs_here(isa)) continue;  // only a CPU without the level can refuse it
    try {
      select_nn_kernels(nn_isa_name(isa), "", nn_kernel_dirs(), log);
      FAIL() << "ran " << nn_isa_name(isa) << " on a CPU without it";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("this CPU cannot run x86-64-"), std::string::npos) << e.what();
    }
  }
}

TEST(NnIsa, DefaultFollowsTheEnvironment) {
  // ctest runs this binary once per WDT_NN_ISA value (tests/nn/CMakeLists.txt).
  const char* env = std::getenv("WDT_NN_ISA");
  if (env && *env && std::string(env) != "best") {
    const auto isa = parse_nn_isa(env);
    ASSERT_TRUE(isa) << env;
    if (!nn_isa_runs_here(*isa)) GTEST_SKIP() << "CPU lacks " << env;
    EXPECT_EQ(default_nn_kernels().isa, *isa);
  } else {
    std::ostringstream log;
    EXPECT_EQ(default_nn_kernels().isa, select_nn_kernels("", "", nn_kernel_dirs(), log).isa);
  }
  Evaluator ev(load_model(nn_data("mlp.wdtm")));
  EXPECT_EQ(ev.kernels().table, default_nn_kernels().table);
}

// Falls back to the baseline, says so in one line containing `expect`, and the baseline works.
void expect_fallback(const fs::path& dir, const std::string& expect) {
  std::ostringstream log;
  const NnKernelSet set = select_nn_kernels("v2", "", {dir}, log);
  EXPECT_EQ(set.isa, NnIsa::Builtin);
  const std::string msg = log.str();
  ASSERT_FALSE(msg.empty());
  EXPECT_EQ(msg.find('\n'), msg.size() - 1) << "one line: " << msg;
  EXPECT_EQ(msg.rfind("wdt: nn kernels v2: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(expect), std::string::npos) << msg;
  EXPECT_NE(msg.find("; using the built-in baseline"), std::string::npos) << msg;
  EXPECT_LT(test::replay_error(load_model(nn_data("gru_ac.wdtm")), golden("gru_ac"), false, &set), kTol);
}

TEST(NnIsa, MissingObjectFallsBack) {
  const fs::path dir = scratch_dir("missing");
  expect_fallback(dir, "wdt_nn_kernels_v2.so: not found in " + dir.string());
}

TEST(NnIsa, CorruptObjectFallsBack) {
  const fs::path dir = scratch_dir("corrupt");
  std::ofstream(dir / "wdt_nn_kernels_v2.so") << "not an ELF object\n";
  expect_fallback(dir, (dir / "wdt_nn_kernels_v2.so").string() + ": cannot be loaded (");

  // The real object with its ELF class byte flipped to 32-bit, then cut to a partial header.
  const fs::path real = object_path(NnIsa::V2);
  ASSERT_FALSE(real.empty());
  std::ifstream in(real, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 64u);
  ASSERT_EQ(bytes.substr(0, 5),
            "\x7f"
            "ELF\x02");
  auto write = [&](const std::string& b) {
    std::ofstream(dir / "wdt_nn_kernels_v2.so", std::ios::binary | std::ios::trunc) << b;
  };
  write(bytes.substr(0, 4) + '\x01' + bytes.substr(5));
  expect_fallback(dir, "cannot be loaded (");
  write(bytes.substr(0, 40));
  expect_fallback(dir, "cannot be loaded (");
}

TEST(NnIsa, ObjectOfAnotherLevelIsRefused) {
  // Calling the v3 entry point is only safe where v3 runs.
  if (!nn_isa_built(NnIsa::V3) || !nn_isa_runs_here(NnIsa::V3)) GTEST_SKIP() << "no v3 here";
  const fs::path dir = scratch_dir("wrong_level");
  fs::copy_file(object_path(NnIsa::V3), dir / "wdt_nn_kernels_v2.so");
  expect_fallback(dir, "built for v3, not v2");
}

TEST(NnIsa, ObjectWithoutEntryPointIsRefused) {
  // Any shared object without the symbol: the C library itself.
  const fs::path dir = scratch_dir("no_entry");
  fs::path libm;
  for (const char* p :
       {"/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6", "/lib64/libm.so.6"})
    if (fs::exists(p)) libm = p;
  if (libm.empty()) GTEST_SKIP() << "no libm.so.6 found";
  fs::copy_file(libm, dir / "wdt_nn_kernels_v2.so");
  expect_fallback(dir, "no entry point wdt_nn_kernels");
}

}  // namespace
}  // namespace wdt
