#pragma once
/// Error policy (docs/errors.md):
///  - programmer bugs -> assert (on in RelWithDebInfo builds);
///  - bad files, bad arguments, bad configuration -> throw wdt::Error, whose what() is one line
///    naming the file (when there is one), the field and the problem;
///  - command-line tools catch wdt::Error in main, print "<tool>: error: <what>" and exit 2;
///  - the Python bindings turn wdt::Error into wdt.WdtError (a ValueError);
///  - the library never calls exit().
#include <stdexcept>
#include <string>

namespace wdt {

/// The one exception type for bad input. The message is a single line.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message);
  /// "<file>: <field>: <problem>", with empty parts left out.
  Error(const std::string& file, const std::string& field, const std::string& problem);
};

/// Throws Error(file, field, problem) unless cond holds.
inline void require(bool cond, const std::string& file, const std::string& field,
                    const std::string& problem) {
  if (!cond) throw Error(file, field, problem);
}

}  // namespace wdt
