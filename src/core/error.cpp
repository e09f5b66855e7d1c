#include "wdt/core/error.hpp"

namespace wdt {
namespace {
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}
std::string join(const std::string& file, const std::string& field, const std::string& problem) {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!field.empty()) out += field + ": ";
  return out + problem;
}
}  // namespace

Error::Error(const std::string& message) : std::runtime_error(one_line(message)) {}
Error::Error(const std::string& file, const std::string& field, const std::string& problem)
    : std::runtime_error(one_line(join(file, field, problem))) {}

}  // namespace wdt
