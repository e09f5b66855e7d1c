#pragma once
/// The command-line side of the error policy (docs/errors.md), shared by every tool: run the
/// tool's body, turn a wdt::Error (or any other exception) into "<tool>: error: <message>" on
/// stderr and exit status 2.
#include <cstdio>
#include <exception>
#include <functional>

#include "wdt/core/error.hpp"

namespace wdt {

/// Returns body()'s status, or 2 after printing the one-line error.
inline int run_tool(const char* tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
  }
  return 2;
}

}  // namespace wdt
