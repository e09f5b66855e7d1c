// The message of the wdt::Error a callable throws, for tests that check what an error says.
#pragma once

#include <string>

#include "wdt/core/error.hpp"

namespace wdt::test {

/// f()'s wdt::Error message, or "(no error)" when it returns normally.
inline std::string error_of(const auto& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace wdt::test
