#pragma once
/// The command-line side of the error policy (docs/errors.md), shared by every tool:
/// - run_tool runs the tool's body and turns a wdt::Error (or any other exception) into
///   "<tool>: error: <message>" on stderr and exit status 2;
/// - parse_command_line does the same for CLI11's parse errors (CLI11 would exit 104..114);
/// - BoundedOptions registers numeric options with a lower and an upper bound, so that every tool
///   rejects "--threads -1" the same way ("--threads: must be in 0..256 (got -1)") instead of
///   letting CLI11 wrap a negative number into a huge unsigned one.
/// Header-only; the tools link CLI11.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "wdt/core/error.hpp"

namespace wdt {

/// Returns body()'s status, or 2 after printing the one-line error.
inline int run_tool(const char* tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory (reduce --seeds, --targets or --maps)\n", tool);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
  }
  return 2;
}

/// Parses the command line. nullopt: go on. Otherwise the tool's exit status: 0 after --help,
/// 2 after printing "<tool>: error: <CLI11's message>" (one line) for any parse error.
inline std::optional<int> parse_command_line(CLI::App& app, const char* tool, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::fprintf(stderr, "%s: error: %s\n", tool, msg.c_str());
    return 2;
  }
  return std::nullopt;
}

/// The message of an out-of-range option, the same for every tool: "must be in lo..hi (got v)".
inline Error out_of_range_error(const std::string& option, const std::string& lo, const std::string& hi,
                                const std::string& got) {
  return Error("", option, "must be in " + lo + ".." + hi + " (got " + got + ")");
}

namespace detail {
inline std::string number_text(long long v) { return std::to_string(v); }
inline std::string number_text(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
}  // namespace detail

/// Throws out_of_range_error unless lo <= value <= hi (and value is finite).
inline void check_in_range(const std::string& option, long long value, long long lo, long long hi) {
  if (value < lo || value > hi)
    throw out_of_range_error(option, detail::number_text(lo), detail::number_text(hi),
                             detail::number_text(value));
}
inline void check_in_range(const std::string& option, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi)
    throw out_of_range_error(option, detail::number_text(lo), detail::number_text(hi),
                             detail::number_text(value));
}

/// Numeric options with bounds. add() registers the option on the app, read into a wide signed
/// (or double) value so that "-1" stays -1; check() (call it inside run_tool, after parsing)
/// throws the first out-of-range value and otherwise stores every value into its variable.
class BoundedOptions {
 public:
  template <class T>
  CLI::Option* add(CLI::App& app, const std::string& name, T& value, T lo, T hi, const std::string& help) {
    static_assert(std::is_arithmetic_v<T>, "numeric options only");
    using Wide = std::conditional_t<std::is_floating_point_v<T>, double, long long>;
    auto wide = std::make_shared<Wide>(static_cast<Wide>(value));
    CLI::Option* opt = app.add_option(name, *wide,
                                      help + " [" + detail::number_text(static_cast<Wide>(lo)) + ".." +
                                          detail::number_text(static_cast<Wide>(hi)) + "]");
    opt->default_str(detail::number_text(static_cast<Wide>(value)));
    const std::string option = opt->get_name();  // "--threads"
    checks_.push_back([wide, &value, lo, hi, option] {
      check_in_range(option, *wide, static_cast<Wide>(lo), static_cast<Wide>(hi));
      value = static_cast<T>(*wide);
    });
    return opt;
  }
  /// Checks every registered option (in the order added) and stores the values.
  void check() const {
    for (const auto& c : checks_) c();
  }

 private:
  std::vector<std::function<void()>> checks_;
};

/// The bounds every tool uses for the options they share.
inline constexpr long long kMaxThreads = 256;     ///< --threads 0..256 (0 = all cores)
inline constexpr long long kMaxSeeds = 100000;    ///< --seeds 1..100000
inline constexpr long long kMaxHorizon = 100000;  ///< --horizon 1..100000 primitive actions

}  // namespace wdt
