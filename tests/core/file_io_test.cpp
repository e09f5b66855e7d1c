#include <gtest/gtest.h>

#include <filesystem>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {
namespace {

TEST(FileIo, AtomicWriteAndRead) {
  const auto dir = std::filesystem::path(WDT_BINARY_DIR) / "file_io_test" / "nested";
  std::filesystem::remove_all(dir);
  write_file_atomic(dir / "a.txt", "hello");
  EXPECT_EQ(read_file(dir / "a.txt"), "hello");
  write_file_atomic(dir / "a.txt", "second");
  EXPECT_EQ(read_file(dir / "a.txt"), "second");
  // No temporary files are left behind.
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(read_file(dir / "missing.txt"), Error);
}

TEST(FileIo, HashIsXxh64) {
  // Reference values of XXH64 with seed 0.
  EXPECT_EQ(hash64("", 0), 0xef46db3751d8e999ULL);
  EXPECT_EQ(hex64(hash64("abc")), "44bc2cf5ad770999");
  EXPECT_NE(hash64("abc", 1), hash64("abc", 0));
}

TEST(Error, OneLineWithParts) {
  const Error e("maps/A.yaml", "start.x", "must be finite\nreally");
  EXPECT_STREQ(e.what(), "maps/A.yaml: start.x: must be finite really");
}

}  // namespace
}  // namespace wdt
