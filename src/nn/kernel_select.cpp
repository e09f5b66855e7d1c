// Choosing the runtime's kernels: CPU detection, the WDT_NN_ISA override, and dlopen of the
// per-ISA kernel objects with a fall-back to the built-in baseline (include/wdt/nn/kernels.hpp).
#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

#include "nn/kernel_abi.hpp"
#include "wdt/core/error.hpp"
#include "wdt/nn/kernels.hpp"

namespace wdt {
namespace {

std::mutex g_default_mutex;
std::string g_unset_default;  // set_default_nn_isa; "" = best

std::string object_name(NnIsa isa) { return std::string("wdt_nn_kernels_") + nn_isa_name(isa) + ".so"; }

// The folder of the executable or shared object that contains this function: for the main
// program dladdr has no path of its own, so /proc/self/exe names it.
std::filesystem::path own_folder() {
  Dl_info info{};
  link_map* map = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&own_folder), &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) ==
      0)
    return {};
  std::error_code ec;
  std::filesystem::path file = (map && map->l_name && map->l_name[0])
                                   ? std::filesystem::path(map->l_name)
                                   : std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || file.empty()) return {};
  return std::filesystem::weakly_canonical(file, ec).parent_path();
}

}  // namespace

const char* nn_isa_name(NnIsa isa) {
  switch (isa) {
    case NnIsa::Builtin:
      return "builtin";
    case NnIsa::V2:
      return "v2";
    case NnIsa::V3:
      return "v3";
    case NnIsa::V4:
      return "v4";
  }
  return "?";
}

std::optional<NnIsa> parse_nn_isa(std::string_view s) {
  for (NnIsa isa : {NnIsa::Builtin, NnIsa::V2, NnIsa::V3, NnIsa::V4})
    if (s == nn_isa_name(isa)) return isa;
  return std::nullopt;
}

bool nn_isa_runs_here(NnIsa isa) {
#if defined(__x86_64__)
  // GCC knows the psABI levels as a whole (AVX, AVX2, BMI1/2, F16C, FMA, LZCNT, MOVBE, XSAVE for
  // v3; AVX512F/BW/CD/DQ/VL for v4, with the OS's register support); clang 14 only single
  // features, so it checks those the compiler emits for Eigen's kernels.
  switch (isa) {
    case NnIsa::Builtin:
      return true;
#if defined(__clang__)
    case NnIsa::V2:
      return __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt");
    case NnIsa::V3:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
    case NnIsa::V4:
      return nn_isa_runs_here(NnIsa::V3) && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512cd") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
    case NnIsa::V2:
      return __builtin_cpu_supports("x86-64-v2");
    case NnIsa::V3:
      return __builtin_cpu_supports("x86-64-v3");
    case NnIsa::V4:
      return __builtin_cpu_supports("x86-64-v4");
#endif
  }
#endif
  return isa == NnIsa::Builtin;
}

bool nn_isa_built(NnIsa isa) {
  switch (isa) {
    case NnIsa::Builtin:
      return true;
    case NnIsa::V2:
      return WDT_NN_KERNEL_HAVE_V2;  // src/nn/kernels.cmake
    case NnIsa::V3:
      return WDT_NN_KERNEL_HAVE_V3;
    case NnIsa::V4:
      return WDT_NN_KERNEL_HAVE_V4;
  }
  return false;
}

std::string NnKernelSet::simd() const { return table ? table->simd : ""; }

NnKernelSet builtin_nn_kernels() { return {wdt_nn_builtin_kernels(), NnIsa::Builtin, "built-in"}; }

std::vector<std::filesystem::path> nn_kernel_dirs() {
  if (const char* dir = std::getenv("WDT_NN_KERNEL_DIR"); dir && *dir) return {dir};
  std::vector<std::filesystem::path> dirs;
  if (auto own = own_folder(); !own.empty()) dirs.push_back(own);
  dirs.emplace_back(WDT_NN_KERNEL_BUILD_DIR);
  return dirs;
}

std::optional<NnKernelSet> load_nn_kernels(NnIsa isa, const std::vector<std::filesystem::path>& dirs,
                                           std::string* why) {
  auto fail = [&](const std::string& problem) {
    if (why) *why = problem;
    return std::nullopt;
  };
  if (isa == NnIsa::Builtin) return builtin_nn_kernels();
  const std::string name = object_name(isa);
  std::filesystem::path path;
  std::error_code ec;
  for (const auto& dir : dirs)
    if (std::filesystem::exists(dir / name, ec)) {
      path = dir / name;
      break;
    }
  if (path.empty()) {
    std::string where;
    for (const auto& dir : dirs) where += (where.empty() ? "" : ", ") + dir.string();
    return fail(name + ": not found in " + (where.empty() ? "(no folder)" : where));
  }
  // RTLD_LOCAL: the object's symbols (all hidden but the entry point) never serve anyone else.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    return fail(path.string() + ": cannot be loaded (" + (err ? err : "unknown error") + ")");
  }
  auto entry = reinterpret_cast<WdtNnKernelsEntry>(dlsym(handle, WDT_NN_KERNEL_ENTRY));
  const WdtNnKernels* table = entry ? entry() : nullptr;
  std::string problem;
  if (!entry)
    problem = "no entry point " WDT_NN_KERNEL_ENTRY;
  else if (!table || table->abi != WDT_NN_KERNEL_ABI || table->size != sizeof(WdtNnKernels))
    problem = "kernel ABI " + std::to_string(table ? table->abi : 0) + ", expected " +
              std::to_string(WDT_NN_KERNEL_ABI);
  else if (std::strcmp(table->isa, nn_isa_name(isa)) != 0)
    problem = std::string("built for ") + table->isa + ", not " + nn_isa_name(isa);
  if (!problem.empty()) {
    dlclose(handle);
    return fail(path.string() + ": " + problem);
  }
  // The handle stays open for the life of the process: tables handed out point into it.
  return NnKernelSet{table, isa, path.string()};
}

NnKernelSet select_nn_kernels(std::string_view setting, std::string_view unset_default,
                              const std::vector<std::filesystem::path>& dirs, std::ostream& log) {
  const std::string_view wanted = setting.empty() ? unset_default : setting;
  NnIsa isa = NnIsa::Builtin;
  if (wanted.empty() || wanted == "best") {
    // Without AVX2 the baseline is the v2 code already, no object needed.
    for (NnIsa up : {NnIsa::V3, NnIsa::V4})
      if (nn_isa_built(up) && nn_isa_runs_here(up)) isa = up;
  } else {
    const auto parsed = parse_nn_isa(wanted);
    if (!parsed)
      throw Error("WDT_NN_ISA", std::string(wanted),
                  "unknown kernel level (expected v2, v3, v4, builtin or best)");
    isa = *parsed;
    if (!nn_isa_runs_here(isa))
      throw Error("WDT_NN_ISA", std::string(wanted),
                  "this CPU cannot run x86-64-" + std::string(wanted) + " code");
  }
  if (isa == NnIsa::Builtin) return builtin_nn_kernels();
  std::string why;
  if (auto set = load_nn_kernels(isa, dirs, &why)) return *set;
  log << "wdt: nn kernels " << nn_isa_name(isa) << ": " << why << "; using the built-in baseline\n"
      << std::flush;
  return builtin_nn_kernels();
}

void set_default_nn_isa(std::string_view setting) {
  std::lock_guard lock(g_default_mutex);
  g_unset_default = setting;
}

const NnKernelSet& default_nn_kernels() {
  static const NnKernelSet chosen = [] {
    const char* env = std::getenv("WDT_NN_ISA");
    std::string unset_default;
    {
      std::lock_guard lock(g_default_mutex);
      unset_default = g_unset_default;
    }
    return select_nn_kernels(env ? env : "", unset_default, nn_kernel_dirs(), std::cerr);
  }();
  return chosen;
}

}  // namespace wdt
