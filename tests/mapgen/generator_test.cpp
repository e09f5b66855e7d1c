// Generator properties: determinism, variety, sizes, doors, and (through the real loader) a
// connected, closed free floor with free, spread targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "wdt/core/error.hpp"
#include "wdt/mapgen/generator.hpp"
#include "wdt/mapgen/map_writer.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;

std::vector<Topology> all_topologies() {
  std::vector<Topology> t;
  for (int i = 0; i < kTopologyCount; ++i) t.push_back(static_cast<Topology>(i));
  return t;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::path(WDT_BINARY_DIR) / "tests" / "mapgen_tmp" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(MapgenNames, TopologyNamesRoundTrip) {
  std::set<std::string> names;
  for (Topology t : all_topologies()) {
    const std::string n(topology_name(t));
    EXPECT_EQ(topology_from_name(n), t);
    names.insert(n);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kTopologyCount));
  EXPECT_FALSE(topology_from_name("tower").has_value());
}

TEST(MapgenDeterminism, SameSeedGivesIdenticalFiles) {
  for (Topology t : all_topologies()) {
    const GeneratedMap a = generate_map(7, t, "X");
    const GeneratedMap b = generate_map(7, t, "X");
    EXPECT_EQ(map_to_obj(a, "X.mtl"), map_to_obj(b, "X.mtl")) << topology_name(t);
    EXPECT_EQ(map_spec_to_yaml(map_to_spec(a, "/tmp/a")), map_spec_to_yaml(map_to_spec(b, "/tmp/a")));
    EXPECT_EQ(map_to_png(a), map_to_png(b)) << topology_name(t);
  }
}

TEST(MapgenVariety, TopologiesAndSeedsDiffer) {
  std::set<std::string> objs;
  for (Topology t : all_topologies()) objs.insert(map_to_obj(generate_map(7, t, "X"), "X.mtl"));
  EXPECT_EQ(objs.size(), static_cast<std::size_t>(kTopologyCount));
  EXPECT_NE(map_to_obj(generate_map(7, Topology::kHall, "X"), "X.mtl"),
            map_to_obj(generate_map(8, Topology::kHall, "X"), "X.mtl"));
  // Rooms: the room counts of different topologies are not all the same either.
  std::set<std::size_t> rooms;
  for (Topology t : all_topologies()) rooms.insert(generate_map(3, t).rooms.size());
  EXPECT_GE(rooms.size(), 3u);
}

TEST(MapgenStructure, SizesDoorsWallsAndMaterials) {
  for (Topology t : all_topologies()) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const GeneratedMap m = generate_map(seed, t);
      SCOPED_TRACE(std::string(topology_name(t)) + " seed " + std::to_string(seed));
      EXPECT_GE(m.width, 18000);
      EXPECT_LE(m.width, 26000);
      EXPECT_GE(m.depth, 18000);
      EXPECT_LE(m.depth, 26000);
      ASSERT_FALSE(m.doors.empty());
      for (const MapDoor& d : m.doors) {
        EXPECT_GE(d.width, MapgenLimits::kDoorMin);
        EXPECT_LE(d.width, MapgenLimits::kDoorMax);
      }
      std::set<Material> mats;
      std::set<int> wall_thickness;
      for (const MapBox& b : m.boxes) {
        for (int k = 0; k < 3; ++k) EXPECT_LT(b.lo[k], b.hi[k]);
        mats.insert(b.material);
        if (b.kind == BoxKind::kWall) {
          EXPECT_LE(b.hi[2], MapgenLimits::kWallHeight);
          wall_thickness.insert(std::min(b.hi[0] - b.lo[0], b.hi[1] - b.lo[1]));
        }
        if (b.kind == BoxKind::kFurniture && b.material == Material::kWoodShell) {
          EXPECT_GE(b.hi[2], 500);
          EXPECT_LE(b.hi[2], 1000);
        }
      }
      EXPECT_TRUE(mats.count(Material::kConcrete));
      EXPECT_TRUE(mats.count(Material::kCeilingBoard));
      EXPECT_TRUE(mats.count(Material::kWoodShell));
      EXPECT_TRUE(mats.count(Material::kDoubleGlazing));
      EXPECT_TRUE(mats.count(Material::kDrywallPartition));
      EXPECT_TRUE(mats.count(Material::kWoodDoor));
      // The homogeneous stand-ins of the old generator are gone: walls, glass and furniture are
      // built assemblies now.
      EXPECT_FALSE(mats.count(Material::kPlasterboard));
      EXPECT_FALSE(mats.count(Material::kGlass));
      EXPECT_FALSE(mats.count(Material::kWood));
      EXPECT_TRUE(wall_thickness.count(MapgenLimits::kOuterWall));
      EXPECT_LT(map_to_obj(m, "X.mtl").size(), 300u * 1024u);
      // Targets: ten, spaced at least 3 m from each other and from the start.
      ASSERT_EQ(m.targets.size(), static_cast<std::size_t>(MapgenLimits::kTargetCount));
      std::vector<Vec2> pts{m.start.position()};
      pts.insert(pts.end(), m.targets.begin(), m.targets.end());
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t j = i + 1; j < pts.size(); ++j) EXPECT_GE((pts[i] - pts[j]).norm(), 3.0);
    }
  }
}

/// Two boxes whose side faces (normal along x or y) lie in one plane, face the same way and
/// overlap with positive area: the ray tracer would see two surfaces at one place.
int coplanar_side_overlaps(const GeneratedMap& m) {
  int bad = 0;
  for (std::size_t i = 0; i < m.boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < m.boxes.size(); ++j) {
      const MapBox& a = m.boxes[i];
      const MapBox& b = m.boxes[j];
      for (int k = 0; k < 2; ++k) {
        const int u = 1 - k;  // the other horizontal axis
        const bool overlap = std::max(a.lo[u], b.lo[u]) < std::min(a.hi[u], b.hi[u]) &&
                             std::max(a.lo[2], b.lo[2]) < std::min(a.hi[2], b.hi[2]);
        if (overlap && (a.lo[k] == b.lo[k] || a.hi[k] == b.hi[k])) ++bad;
      }
    }
  }
  return bad;
}

TEST(MapgenStructure, NoCoplanarOverlappingWallFaces) {
  GeneratedMap probe;  // an L corner done wrong: both walls run over the corner square
  probe.boxes.push_back({{-150, -150, 0}, {5000, 150, 3000}, Material::kConcrete, BoxKind::kWall});
  probe.boxes.push_back({{-150, -150, 0}, {150, 5000, 3000}, Material::kConcrete, BoxKind::kWall});
  EXPECT_EQ(coplanar_side_overlaps(probe), 2);
  for (Topology t : all_topologies()) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
      EXPECT_EQ(coplanar_side_overlaps(generate_map(seed, t)), 0) << topology_name(t) << " seed " << seed;
    }
  }
}

TEST(MapgenTopology, TestLayoutsAreNotRectangularOrRegular) {
  // l_shape / u_shape footprints are several blocks; the training layouts are one rectangle.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    EXPECT_EQ(generate_map(seed, Topology::kLShape).footprint.size(), 2u);
    EXPECT_EQ(generate_map(seed, Topology::kUShape).footprint.size(), 3u);
    for (Topology t : {Topology::kCorridor, Topology::kOffices, Topology::kOpenPlan, Topology::kHall})
      EXPECT_EQ(generate_map(seed, t).footprint.size(), 1u);
  }
}

/// Loads a generated map with the scene module and checks the free floor.
void check_loaded(const GeneratedMap& m, const fs::path& dir) {
  const MapFiles f = write_map_files(m, dir);
  const FloorPlan plan = load_floor_plan(f.yaml);  // throws if start/targets are not free+reachable
  const FloorGrid& g = plan.grid;
  const std::size_t free_cells = g.free_count();
  ASSERT_GT(free_cells, 2000u);
  const auto reach = static_cast<std::size_t>(std::count(plan.reachable.data().begin(), plan.reachable.data().end(), 1));
  EXPECT_GE(static_cast<double>(reach), 0.98 * static_cast<double>(free_cells));
  // The generator's own raster (same cell lattice) agrees with the ray-cast grid within 2 %.
  EXPECT_NEAR(static_cast<double>(m.free_cells), static_cast<double>(free_cells), 0.02 * static_cast<double>(free_cells));
  // Closed walls: no free cell on the grid border or next to a cell outside the building.
  for (int iy = 0; iy < g.spec().height; ++iy) {
    for (int ix = 0; ix < g.spec().width; ++ix) {
      if (!g.free(GridIndex{ix, iy})) continue;
      ASSERT_TRUE(ix > 0 && iy > 0 && ix + 1 < g.spec().width && iy + 1 < g.spec().height);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          ASSERT_NE(g.cells().at(ix + dx, iy + dy), CellState::kOutside) << "free cell " << ix << "," << iy;
    }
  }
  // Targets sit in open space: their 8 neighbours are free too.
  for (const Target& t : plan.spec.targets) {
    const GridIndex c = g.spec().cell_of(t.position);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) EXPECT_TRUE(g.free(GridIndex{c.ix + dx, c.iy + dy}));
  }
}

TEST(MapgenLoad, EveryTopologyLoadsConnectedAndClosed) {
  const fs::path dir = temp_dir("load");
  for (Topology t : all_topologies()) {
    for (std::uint64_t seed : {11u, 12u}) {
      SCOPED_TRACE(std::string(topology_name(t)) + " seed " + std::to_string(seed));
      check_loaded(generate_map(seed, t, std::string(topology_name(t)) + "_" + std::to_string(seed)), dir);
    }
  }
}

TEST(MapgenCatalog, SplitsNamesAndLists) {
  const auto& c = map_catalog();
  ASSERT_EQ(c.size(), 21u);
  std::set<Topology> train, test;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].name, std::string(1, static_cast<char>('A' + i)));
    EXPECT_EQ(c[i].split, i < 15 ? "train" : "test");
    (i < 15 ? train : test).insert(c[i].topology);
  }
  for (Topology t : test) EXPECT_FALSE(train.count(t)) << "test topology also in training: " << topology_name(t);
  EXPECT_EQ(test.size(), 3u);
  EXPECT_EQ(train.size(), 4u);
  EXPECT_EQ(parse_map_list("A..U").size(), 21u);
  EXPECT_EQ(parse_map_list("P..U"), (std::vector<std::string>{"P", "Q", "R", "S", "T", "U"}));
  EXPECT_EQ(parse_map_list("A,C,F"), (std::vector<std::string>{"A", "C", "F"}));
  EXPECT_EQ(parse_map_list("A..C, B, P"), (std::vector<std::string>{"A", "B", "C", "P"}));
  EXPECT_THROW(parse_map_list("A..Z"), Error);
  EXPECT_THROW(parse_map_list("U..A"), Error);
  EXPECT_THROW(parse_map_list(""), Error);
  EXPECT_THROW(parse_map_list("A,,B"), Error);
  const GeneratedMap p = generate_catalog_map("P");
  EXPECT_EQ(p.split, "test");
  EXPECT_EQ(p.topology, Topology::kLShape);
  EXPECT_EQ(p.seed, 201u);
}

}  // namespace
}  // namespace wdt
