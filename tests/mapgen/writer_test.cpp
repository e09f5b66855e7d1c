// The writer's exact output on a hand-made one-box map.
#include <gtest/gtest.h>

#include <filesystem>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/mapgen/map_writer.hpp"

namespace wdt {
namespace {

GeneratedMap one_box() {
  GeneratedMap m;
  m.name = "T";
  m.seed = 5;
  m.topology = Topology::kHall;
  m.width = 2000;
  m.depth = 1000;
  m.footprint = {{0, 0, 2000, 1000}};
  m.boxes.push_back({{-150, 0, 0}, {1250, 2500, 3000}, Material::kBrick, BoxKind::kWall});
  m.start = {0.125, 0.375, kPi / 2};
  m.targets = {Vec2(1.125, 0.625)};
  return m;
}

TEST(MapgenWriter, ObjTextIsExact) {
  const std::string obj = map_to_obj(one_box(), "T.mtl");
  const std::string expected =
      "# WDT floor plan T (wdt_mapgen, topology hall, seed 5): metres, z up, one box per wall segment\n"
      "mtllib T.mtl\n"
      "o T\n"
      "v -0.150 0.000 0.000\nv 1.250 0.000 0.000\nv -0.150 2.500 0.000\nv 1.250 2.500 0.000\n"
      "v -0.150 0.000 3.000\nv 1.250 0.000 3.000\nv -0.150 2.500 3.000\nv 1.250 2.500 3.000\n"
      "usemtl brick\n"
      "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
      "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  EXPECT_EQ(obj, expected);
}

TEST(MapgenWriter, ObjTrianglesFaceOutward) {
  // Same corner/face layout as TriangleMesh::add_box, whose normals point out of the box.
  const GeneratedMap m = one_box();
  const TriangleMesh mesh = m.to_mesh();
  ASSERT_EQ(mesh.triangle_count(), 12u);
  const Eigen::Vector3f centre = (mesh.vertices[0] + mesh.vertices[7]) / 2.0f;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3f n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
    EXPECT_GT(n.dot(a - centre), 0.0f);
  }
}

TEST(MapgenWriter, SpecAndFiles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "tests" / "mapgen_tmp" / "writer";
  fs::remove_all(dir);
  const MapFiles f = write_map_files(one_box(), dir);
  const std::string yaml = read_file(f.yaml);
  EXPECT_NE(yaml.find("mesh: T.obj\n"), std::string::npos);
  EXPECT_NE(yaml.find("topology: hall\n"), std::string::npos);
  EXPECT_NE(yaml.find("generator_seed: 5\n"), std::string::npos);
  EXPECT_NE(yaml.find("  brick: brick\n"), std::string::npos);
  EXPECT_NE(yaml.find("start: {x: 0.125, y: 0.375, heading_deg: 90.000}"), std::string::npos);
  EXPECT_NE(yaml.find("  - {id: 1, x: 1.125, y: 0.625, category: candidate}"), std::string::npos);
  const MapSpec spec = load_map_spec(f.yaml);
  EXPECT_EQ(spec.mesh, fs::absolute(f.obj).lexically_normal());
  // Only the materials the map uses: the YAML maps brick, the MTL defines brick and nothing else.
  ASSERT_EQ(spec.import.material_map.size(), 1u);
  EXPECT_EQ(spec.import.material_map.at("brick"), Material::kBrick);
  const std::string mtl = read_file(f.mtl);
  EXPECT_NE(mtl.find("newmtl brick\n"), std::string::npos);
  EXPECT_EQ(mtl.find("newmtl concrete\n"), std::string::npos);
  GeneratedMap two = one_box();
  two.boxes.push_back({{0, 0, 0}, {40, 900, 2000}, Material::kWoodDoor, BoxKind::kDoor});
  two.boxes.push_back({{500, 500, 0}, {900, 900, 750}, Material::kWoodShell, BoxKind::kFurniture});
  EXPECT_EQ(materials_used(two),
            (std::vector<Material>{Material::kBrick, Material::kWoodDoor, Material::kWoodShell}));
  const std::string mtl2 = map_mtl(two);
  std::size_t defs = 0;
  for (std::size_t at = mtl2.find("newmtl "); at != std::string::npos; at = mtl2.find("newmtl ", at + 1))
    ++defs;
  EXPECT_EQ(defs, 3u);
  EXPECT_NE(mtl2.find("newmtl wood_door\n"), std::string::npos);
  EXPECT_NE(mtl2.find("newmtl wood_shell\n"), std::string::npos);
  EXPECT_NE(map_to_obj(two, "T.mtl").find("usemtl wood_door\n"), std::string::npos);
  const std::string png = read_file(f.png);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  GeneratedMap bad = one_box();
  bad.name = "../x";
  EXPECT_THROW(write_map_files(bad, dir), Error);
}

}  // namespace
}  // namespace wdt
