#include <gtest/gtest.h>

#include <map>

#include "wdt/core/error.hpp"
#include "wdt/scene/mesh.hpp"
#include "wdt/scene/scene.hpp"

namespace wdt {
namespace {

const std::string kDir = std::string(WDT_TEST_DATA) + "/scene/";

MeshImportOptions obj_options() {
  MeshImportOptions o;
  o.material_map = {{"floor_tile", Material::kConcrete},
                    {"ceiling_tile", Material::kCeilingBoard},
                    {"wall_paint", Material::kPlasterboard},
                    {"pillar_wood", Material::kWood}};
  return o;
}

std::map<Material, int> count_materials(const TriangleMesh& m) {
  std::map<Material, int> c;
  for (Material x : m.materials) ++c[x];
  return c;
}

void expect_room_bounds(const TriangleMesh& m) {
  const Aabb3 b = m.bounds();
  EXPECT_NEAR(b.lo.x(), -0.2, 1e-5);
  EXPECT_NEAR(b.lo.y(), -0.2, 1e-5);
  EXPECT_NEAR(b.lo.z(), -0.1, 1e-5);
  EXPECT_NEAR(b.hi.x(), 4.2, 1e-5);
  EXPECT_NEAR(b.hi.y(), 3.2, 1e-5);
  EXPECT_NEAR(b.hi.z(), 2.6, 1e-5);
}

TEST(Mesh, ObjWithMappedMaterials) {
  const TriangleMesh m = load_mesh(kDir + "room.obj", obj_options());
  EXPECT_EQ(m.triangle_count(), 7u * 12u);
  expect_room_bounds(m);
  auto c = count_materials(m);
  EXPECT_EQ(c[Material::kConcrete], 12);
  EXPECT_EQ(c[Material::kCeilingBoard], 12);
  EXPECT_EQ(c[Material::kPlasterboard], 48);
  EXPECT_EQ(c[Material::kWood], 12);
}

TEST(Mesh, ObjUnknownMaterialNamesTheMaterial) {
  MeshImportOptions o = obj_options();
  o.material_map.erase("pillar_wood");
  try {
    load_mesh(kDir + "room.obj", o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pillar_wood"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("room.obj"), std::string::npos) << e.what();
  }
}

TEST(Mesh, PlyWithoutMaterialsGetsThemByRule) {
  MeshImportOptions o;
  o.rules = {Material::kConcrete, Material::kCeilingBoard, Material::kBrick};
  const TriangleMesh m = load_mesh(kDir + "room.ply", o);
  EXPECT_EQ(m.triangle_count(), 84u);
  expect_room_bounds(m);
  auto c = count_materials(m);
  // Upward faces low in the mesh: the floor slab's top (2 triangles) plus the pillar's and walls'
  // bottoms are downward; floor slab top only is "floor". Downward faces high up: the ceiling's
  // bottom. Everything else is wall.
  EXPECT_EQ(c[Material::kConcrete], 2);
  EXPECT_EQ(c[Material::kCeilingBoard], 2);
  EXPECT_EQ(c[Material::kBrick], 80);
}

TEST(Mesh, GltfYUpIsRotatedToZUp) {
  MeshImportOptions o;
  o.y_up = true;
  const TriangleMesh m = load_mesh(kDir + "room.gltf", o);
  EXPECT_EQ(m.triangle_count(), 84u);
  expect_room_bounds(m);
  // Same geometry as the OBJ: the scene answers the same ray the same way.
  const Scene a(load_mesh(kDir + "room.obj", obj_options()));
  const Scene b(m);
  const RayHit ha = a.intersect(Vec3(1.0, 1.5, 1.0), Vec3(1, 0, 0));
  const RayHit hb = b.intersect(Vec3(1.0, 1.5, 1.0), Vec3(1, 0, 0));
  ASSERT_TRUE(ha.hit);
  ASSERT_TRUE(hb.hit);
  EXPECT_NEAR(ha.t, 0.75, 1e-5);  // the pillar's face at x = 1.75
  EXPECT_NEAR(hb.t, ha.t, 1e-5);
}

TEST(Mesh, ScaleConvertsUnits) {
  MeshImportOptions o = obj_options();
  o.scale = 0.01;
  const TriangleMesh m = load_mesh(kDir + "room.obj", o);
  EXPECT_NEAR(m.bounds().hi.x(), 0.042, 1e-6);
}

TEST(Mesh, MissingAndBrokenFilesGiveErrors) {
  EXPECT_THROW(load_mesh(kDir + "nope.obj", {}), Error);
  const std::string broken = std::string(WDT_BINARY_DIR) + "/broken_mesh.obj";
  FILE* f = std::fopen(broken.c_str(), "w");
  std::fputs("v 0 0 0\nv 1 0 0\n", f);  // vertices, no faces
  std::fclose(f);
  try {
    load_mesh(broken, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken_mesh.obj"), std::string::npos) << e.what();
  }
  const std::string nan = std::string(WDT_BINARY_DIR) + "/nan_mesh.ply";
  f = std::fopen(nan.c_str(), "w");
  std::fputs("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n", f);
  std::fclose(f);
  try {
    load_mesh(nan, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
}

TEST(Scene, BoxRaysAndOcclusion) {
  TriangleMesh m;
  m.add_box(Vec3(1, -1, -1), Vec3(2, 1, 1), Material::kMetal);
  const Scene s(m);
  const RayHit h = s.intersect(Vec3(0, 0, 0), Vec3(1, 0, 0));
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 1.0, 1e-6);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-9);  // outward normal of the x = lo face
  EXPECT_EQ(h.material, Material::kMetal);
  EXPECT_FALSE(s.intersect(Vec3(0, 0, 0), Vec3(-1, 0, 0)).hit);
  EXPECT_TRUE(s.occluded(Vec3(0, 0, 0), Vec3(1, 0, 0)));
  EXPECT_FALSE(s.occluded(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.0, 0.9));
  EXPECT_TRUE(s.segment_blocked(Vec3(0, 0, 0), Vec3(3, 0, 0)));
  EXPECT_FALSE(s.segment_blocked(Vec3(0, 0, 0), Vec3(0.5, 0, 0)));
  // Content hash changes with any material.
  TriangleMesh m2 = m;
  m2.materials[0] = Material::kGlass;
  EXPECT_NE(Scene(m2).content_hash(), s.content_hash());
  EXPECT_EQ(Scene(m).content_hash(), s.content_hash());
}

TEST(Scene, RejectsEmptyAndNonFinite) {
  EXPECT_THROW(Scene(TriangleMesh{}), Error);
  TriangleMesh m;
  m.add_box(Vec3(0, 0, 0), Vec3(1, 1, 1), Material::kWood);
  m.vertices[3].x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(Scene{m}, Error);
}

}  // namespace
}  // namespace wdt
