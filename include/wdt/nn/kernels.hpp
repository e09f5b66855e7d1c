#pragma once
/// Which numeric kernels the runtime uses (docs/wdtm_format.md "Kernels by ISA"). The matrix work
/// of an Evaluator (Linear, GRUCell, Conv2d, activations, input normalisation) runs through a
/// table of kernels: the x86-64-v2 baseline compiled into the library, or one of the shared
/// objects wdt_nn_kernels_v2/v3/v4.so (x86-64-v2, v3 = AVX2+FMA, v4 = AVX-512) loaded at run time
/// when the CPU has the instructions. One binary therefore runs everywhere and uses AVX where it
/// exists; results are per ISA (FMA and wider packets round differently, within 1e-5 of PyTorch).
///
/// The process-wide choice (default_nn_kernels) is made once, on first use:
///  - WDT_NN_ISA = v2 | v3 | v4 | builtin | best; unset = the default set by set_default_nn_isa
///    (wdt_bench: v2, so its records are the same on every machine), else best;
///  - best = the highest level this CPU runs (and this build has);
///  - a requested level the CPU cannot run, or an unknown value, is a wdt::Error;
///  - a kernel object that is missing or cannot be loaded falls back to the built-in baseline,
///    with one line on stderr, never a crash.
/// Kernel objects are looked for in WDT_NN_KERNEL_DIR when set, else beside the executable or
/// shared library holding the runtime (an install, the Python package), then in the build tree.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

struct WdtNnKernels;  // src/nn/kernel_abi.hpp

namespace wdt {

/// Kernel levels: the baseline inside the library, or an object per x86-64 micro-architecture level.
enum class NnIsa { Builtin, V2, V3, V4 };

/// "builtin", "v2", "v3", "v4".
const char* nn_isa_name(NnIsa isa);

/// The level named s (as nn_isa_name spells it), or nullopt.
std::optional<NnIsa> parse_nn_isa(std::string_view s);

/// Whether this CPU (and OS) can run the level's instructions. Builtin and V2 always can.
bool nn_isa_runs_here(NnIsa isa);

/// Whether this build has the level's kernel object (V4 needs a compiler with -march=x86-64-v4).
bool nn_isa_built(NnIsa isa);

/// A kernel table and where it came from.
struct NnKernelSet {
  const WdtNnKernels* table = nullptr;
  NnIsa isa = NnIsa::Builtin;
  std::string origin;  ///< "built-in" or the object's path
  /// The instruction sets Eigen vectorised the kernels for, e.g. "FMA AVX2 AVX SSE4.2".
  std::string simd() const;
};

/// The baseline compiled into the library.
NnKernelSet builtin_nn_kernels();

/// Where kernel objects are looked for: WDT_NN_KERNEL_DIR alone when set, else the folder of the
/// executable or shared library holding this code, then the build tree's kernel folder.
std::vector<std::filesystem::path> nn_kernel_dirs();

/// Loads the object of `isa` (V2..V4) from the first of `dirs` that has the file
/// wdt_nn_kernels_<isa>.so. On failure returns nullopt and sets *why to one line (the path and
/// the problem: not found, not a loadable object, no entry point, wrong ABI or level). Does not
/// check that the CPU runs it.
std::optional<NnKernelSet> load_nn_kernels(NnIsa isa, const std::vector<std::filesystem::path>& dirs,
                                           std::string* why);

/// The selection rule above for a WDT_NN_ISA value (`setting`; empty = unset, then `unset_default`,
/// "" meaning best). Throws wdt::Error "WDT_NN_ISA: ..." for an unknown value or a level the CPU
/// cannot run; writes one line to `log` when an object cannot be loaded and the baseline is used.
NnKernelSet select_nn_kernels(std::string_view setting, std::string_view unset_default,
                              const std::vector<std::filesystem::path>& dirs, std::ostream& log);

/// The process-wide kernels of every Evaluator built without explicit kernels: select_nn_kernels
/// with the environment and std::cerr, once (thread-safe). Throws as select_nn_kernels does.
const NnKernelSet& default_nn_kernels();

/// What an unset WDT_NN_ISA means in this process ("v2", ..., or "best"); call before the first
/// Evaluator. Programs whose output must match across machines (wdt_bench) pin "v2".
void set_default_nn_isa(std::string_view setting);

}  // namespace wdt
