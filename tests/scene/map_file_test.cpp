#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "wdt/core/error.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = fs::path(WDT_TEST_DATA) / "scene";

/// Writes a map file next to a copy of the fixture room and returns its path.
fs::path write_map(const std::string& name, const std::string& body) {
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "map_file_test";
  fs::create_directories(dir);
  for (const char* f : {"room.obj", "room.mtl"}) fs::copy_file(kDir / f, dir / f, fs::copy_options::overwrite_existing);
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << body;
  return p;
}

const std::string kHead =
    "wdt_map: 1\nname: room\nmesh: room.obj\nmaterials: {floor_tile: concrete, ceiling_tile: ceiling_board, "
    "wall_paint: plasterboard, pillar_wood: wood}\n";

/// Expects load_floor_plan to throw an Error whose message holds every given fragment.
void expect_error(const fs::path& p, std::initializer_list<std::string> fragments) {
  try {
    load_floor_plan(p);
    ADD_FAILURE() << "no error for " << p;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message must be one line";
    EXPECT_NE(msg.find(p.filename().string()), std::string::npos) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
  }
}

TEST(MapFile, LoadsTheFixtureRoom) {
  const FloorPlan plan = load_floor_plan(kDir / "room.yaml");
  EXPECT_EQ(plan.spec.name, "room");
  ASSERT_EQ(plan.spec.targets.size(), 2u);
  EXPECT_EQ(plan.spec.targets[0].category, TargetCategory::kLos);
  EXPECT_EQ(plan.spec.targets[1].category, TargetCategory::kCandidate);
  EXPECT_NEAR(plan.spec.start.phi, kPi / 2, 1e-12);
  EXPECT_EQ(plan.grid.free_count(), 128u);
  EXPECT_DOUBLE_EQ(plan.spec.tx_height, 1.5);
  EXPECT_DOUBLE_EQ(plan.spec.rx_height, 1.0);
}

TEST(MapFile, YamlRoundTrip) {
  MapSpec spec = load_map_spec(kDir / "room.yaml");
  const fs::path p = write_map("roundtrip", "");
  spec.file = p;
  spec.mesh = p.parent_path() / "room.obj";
  std::ofstream(p) << map_spec_to_yaml(spec);
  const MapSpec again = load_map_spec(p);
  EXPECT_EQ(map_spec_to_yaml(again), map_spec_to_yaml(spec));
  EXPECT_EQ(again.targets.size(), 2u);
  EXPECT_EQ(again.import.material_map.size(), 4u);
}

TEST(MapFile, EveryMalformedCaseNamesFileFieldAndProblem) {
  const std::string start = "start: {x: 0.6, y: 0.6}\n";
  const std::string targets = "targets:\n  - {id: 1, x: 3.4, y: 2.4}\n";
  expect_error(write_map("bad_yaml", "wdt_map: 1\nname: [unclosed\n"), {"malformed YAML", "line"});
  expect_error(write_map("no_name", "wdt_map: 1\nmesh: room.obj\n" + start + targets), {"name", "missing"});
  expect_error(write_map("no_mesh", kHead.substr(0, kHead.find("mesh")) + "mesh: gone.obj\n" + start + targets),
               {"mesh", "not found"});
  expect_error(write_map("bad_version", "wdt_map: 7\nname: x\n"), {"wdt_map", "version"});
  expect_error(write_map("unknown_field", kHead + "colour: red\n" + start + targets), {"colour", "unknown field"});
  expect_error(write_map("bad_material", "wdt_map: 1\nname: r\nmesh: room.obj\nmaterials: {wall_paint: cheese}\n" +
                                             start + targets),
               {"materials.wall_paint", "cheese"});
  expect_error(write_map("unmapped_material", "wdt_map: 1\nname: r\nmesh: room.obj\n" + start + targets),
               {"unknown material", "floor_tile"});
  expect_error(write_map("nan_start", kHead + "start: {x: .nan, y: 1}\n" + targets), {"start.x", "finite"});
  expect_error(write_map("text_number", kHead + "start: {x: left, y: 1}\n" + targets), {"start.x", "number"});
  expect_error(write_map("start_in_pillar", kHead + "start: {x: 2.0, y: 1.5}\n" + targets), {"start", "obstacle"});
  expect_error(write_map("start_outside", kHead + "start: {x: 9.0, y: 1.5}\n" + targets), {"start", "outside"});
  expect_error(write_map("target_in_wall", kHead + start + "targets:\n  - {id: 1, x: 4.1, y: 1.0}\n"),
               {"targets[0]", "obstacle"});
  expect_error(write_map("target_outside", kHead + start + "targets:\n  - {id: 1, x: -3, y: 1.0}\n"),
               {"targets[0]", "outside"});
  expect_error(write_map("dup_target", kHead + start + "targets:\n  - {id: 1, x: 3, y: 2}\n  - {id: 1, x: 1, y: 2}\n"),
               {"targets[1].id", "duplicate"});
  expect_error(write_map("bad_category", kHead + start + "targets:\n  - {id: 1, x: 3, y: 2, category: far}\n"),
               {"category", "far"});
  expect_error(write_map("no_targets", kHead + start + "targets: []\n"), {"targets", "non-empty"});
  expect_error(write_map("bad_units", kHead + "units: furlong\n" + start + targets), {"units", "furlong"});
}

// A folder given as a map, and a mesh in the wrong units (a huge grid): one line naming the file.
TEST(MapFile, FoldersAndHugeGridsNameTheFile) {
  const fs::path folder = fs::path(WDT_BINARY_DIR) / "map_file_test" / "folder.yaml";
  fs::create_directories(folder);
  try {
    load_floor_plan(folder);
    ADD_FAILURE() << "a folder loaded as a map";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), folder.string() + ": is a folder, not a map file (give a .yaml file)");
  }
  const fs::path parent = folder.parent_path();
  try {
    resolve_map(parent.string(), kDir);
    ADD_FAILURE() << "a folder resolved as a map";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(parent.string() + ": is a folder, not a map"), std::string::npos)
        << e.what();
  }
  // A grid of 0.5 mm cells over the 4 x 3 m room: 48 million cells.
  const fs::path huge =
      write_map("huge", kHead + "grid: {cell: 0.0005}\nstart: {x: 0.6, y: 0.6, heading_deg: 0}\n" +
                            "targets: [{id: 1, x: 3.4, y: 2.4}]\n");
  expect_error(huge, {"grid", "cells (at most 16 million; check units and up_axis)"});
}

TEST(MapFile, UnreachableTargetIsRejected) {
  // The fixture room plus a full-height wall across it at x in [2.9, 3.1]: the right part is
  // cut off from the start.
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "map_file_test";
  fs::create_directories(dir);
  fs::copy_file(kDir / "room.mtl", dir / "room.mtl", fs::copy_options::overwrite_existing);
  std::ifstream in(kDir / "room.obj");
  std::stringstream obj;
  obj << in.rdbuf();
  const double lo[3] = {2.9, 0.0, 0.0}, hi[3] = {3.1, 3.0, 2.5};
  for (int i = 0; i < 8; ++i)
    obj << "v " << ((i & 1) ? hi[0] : lo[0]) << " " << ((i & 2) ? hi[1] : lo[1]) << " " << ((i & 4) ? hi[2] : lo[2]) << "\n";
  obj << "usemtl wall_paint\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    obj << "f " << 57 + q[0] << " " << 57 + q[1] << " " << 57 + q[2] << "\n";
    obj << "f " << 57 + q[0] << " " << 57 + q[2] << " " << 57 + q[3] << "\n";
  }
  std::ofstream(dir / "split.obj") << obj.str();
  std::string head = kHead;
  head.replace(head.find("room.obj"), 8, "split.obj");
  std::ofstream(dir / "split.yaml") << head << "start: {x: 0.6, y: 0.6}\ntargets:\n  - {id: 1, x: 1.0, y: 2.4}\n"
                                    << "  - {id: 2, x: 3.6, y: 2.4}\n";
  expect_error(dir / "split.yaml", {"targets[1] (id 2)", "not reachable"});
}

TEST(MapFile, MeshWithoutTrianglesIsRejected) {
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "map_file_test";
  fs::create_directories(dir);
  std::ofstream(dir / "empty.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  std::ofstream(dir / "empty.yaml") << "wdt_map: 1\nname: e\nmesh: empty.obj\nstart: {x: 0, y: 0}\ntargets:\n  - {id: 1, x: 1, y: 1}\n";
  expect_error(dir / "empty.yaml", {"empty.obj"});
}

TEST(MapFile, ResolveMapNames) {
  EXPECT_EQ(resolve_map("room", kDir), kDir / "room.yaml");
  EXPECT_THROW(resolve_map("nosuchmap", kDir), Error);
}

}  // namespace
}  // namespace wdt
