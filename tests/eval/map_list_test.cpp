#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "wdt/core/error.hpp"
#include "wdt/eval/map_list.hpp"

namespace wdt {
namespace {

using V = std::vector<std::string>;

TEST(MapList, RangesListsAndSplits) {
  EXPECT_EQ(parse_map_list("P..U"), (V{"P", "Q", "R", "S", "T", "U"}));
  EXPECT_EQ(parse_map_list("A,C,F"), (V{"A", "C", "F"}));
  EXPECT_EQ(parse_map_list("test"), (V{"P", "Q", "R", "S", "T", "U"}));
  EXPECT_EQ(parse_map_list("train").size(), 15u);
  EXPECT_EQ(parse_map_list("all").size(), 21u);
  EXPECT_EQ(parse_map_list("A..C, T"), (V{"A", "B", "C", "T"}));
  EXPECT_EQ(parse_map_list("P,P..Q"), (V{"P", "Q"}));
  EXPECT_EQ(parse_map_list("my_flat.yaml"), (V{"my_flat.yaml"}));
}

// Paths with spaces and commas: whole arguments, repeated --maps, or quoted inside a list.
TEST(MapList, PathsWithSpacesAndCommas) {
  const std::filesystem::path dir =
      std::filesystem::path(WDT_BINARY_DIR) / "test_tmp" / "map list, with spaces";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "my flat, v2.yaml").string();
  std::ofstream(file) << "wdt_map: 1\n";
  EXPECT_EQ(parse_map_args({file}), (V{file}));
  EXPECT_EQ(parse_map_args({"P..Q", file, "A,C", "P"}), (V{"P", "Q", file, "A", "C"}));
  EXPECT_EQ(parse_map_list("P,\"" + file + "\", T"), (V{"P", file, "T"}));
  EXPECT_EQ(parse_map_list("\"dir with space/a.yaml\""), (V{"dir with space/a.yaml"}));
  // Spaces inside an unquoted entry are kept (they belong to a path), around it dropped.
  EXPECT_EQ(parse_map_list(" my dir/a.yaml , P"), (V{"my dir/a.yaml", "P"}));
  EXPECT_THROW(parse_map_list("P,\"open"), Error);
  EXPECT_THROW(parse_map_list("P,x\"a\""), Error);
  EXPECT_THROW(parse_map_args({"P", ""}), Error);
}

TEST(MapList, BadInputIsRejectedClearly) {
  for (const char* bad : {"", "P..", "..U", "U..P", "a..c", "P,,Q", "A..Z"}) {
    try {
      parse_map_list(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--maps"), std::string::npos) << e.what();
    }
  }
}

TEST(TargetList, Parses) {
  EXPECT_EQ(parse_target_list("all").size(), 10u);
  EXPECT_EQ(parse_target_list("1..3,7"), (std::vector<int>{1, 2, 3, 7}));
  EXPECT_THROW(parse_target_list("0"), Error);
  EXPECT_THROW(parse_target_list("11"), Error);
  EXPECT_THROW(parse_target_list("3..1"), Error);
  EXPECT_THROW(parse_target_list("x"), Error);
}

}  // namespace
}  // namespace wdt
