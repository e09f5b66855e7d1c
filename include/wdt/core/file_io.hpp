#pragma once
/// File helpers: whole-file reads, atomic writes (temporary file in the same folder, then rename,
/// so a crash or Ctrl-C never leaves a half-written result), and content hashing (xxHash64).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wdt {

/// Reads a whole file; throws Error naming the path if it cannot.
std::string read_file(const std::filesystem::path& path);

/// Writes data to path atomically (tmp + rename); creates parent folders; throws Error on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view data);

/// xxHash64 of bytes.
std::uint64_t hash64(const void* data, std::size_t size, std::uint64_t seed = 0);
inline std::uint64_t hash64(std::string_view s, std::uint64_t seed = 0) {
  return hash64(s.data(), s.size(), seed);
}
/// 16 lowercase hex digits.
std::string hex64(std::uint64_t v);

}  // namespace wdt
