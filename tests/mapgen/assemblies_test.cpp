// The shipped floors as built (maps/README.md): stud partitions, masonry only where the topology
// has it, glazing assemblies, door leaves standing open in the doorways to rooms, wood-shell
// furniture; and, through the real loader and floor grid, that the leaves keep every floor
// connected and that no free cell lies within the robot's radius of any box.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "wdt/mapgen/generator.hpp"
#include "wdt/mapgen/map_writer.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;
using L = MapgenLimits;

const std::vector<GeneratedMap>& catalog_maps() {
  static const std::vector<GeneratedMap> maps = [] {
    std::vector<GeneratedMap> v;
    for (const CatalogEntry& e : map_catalog()) v.push_back(generate_catalog_map(e.name));
    return v;
  }();
  return maps;
}

/// The catalog maps written and loaded by the scene module (mesh -> Embree -> floor grid).
const std::vector<FloorPlan>& catalog_plans() {
  static const std::vector<FloorPlan> plans = [] {
    // ctest runs every test case as its own process, two at a time: each writes its own folder,
    // or one process's remove_all deletes the maps the other is loading.
    const fs::path dir = fs::path(WDT_BINARY_DIR) / "tests" / "mapgen_tmp" /
                         ("assemblies_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<FloorPlan> v;
    for (const GeneratedMap& m : catalog_maps()) v.push_back(load_floor_plan(write_map_files(m, dir).yaml));
    return v;
  }();
  return plans;
}

int thickness(const MapBox& b) { return std::min(b.hi[0] - b.lo[0], b.hi[1] - b.lo[1]); }
/// A wall piece's thickness is one of its horizontal sides (a short piece may be shorter than thick).
bool has_thickness(const MapBox& b, int t) { return b.hi[0] - b.lo[0] == t || b.hi[1] - b.lo[1] == t; }
int length(const MapBox& b) { return std::max(b.hi[0] - b.lo[0], b.hi[1] - b.lo[1]); }
bool footprint_within(const MapBox& in, const MapRect& r) {
  return in.lo[0] >= r.x0 && in.hi[0] <= r.x1 && in.lo[1] >= r.y0 && in.hi[1] <= r.y1;
}
bool volumes_overlap(const MapBox& a, const MapBox& b) {
  for (int k = 0; k < 3; ++k)
    if (!(a.lo[k] < b.hi[k] && b.lo[k] < a.hi[k])) return false;
  return true;
}
/// Horizontal gap between two footprints (0 when they touch or overlap), mm.
double footprint_gap(const MapBox& a, const MapBox& b) {
  const double dx = std::max({a.lo[0] - b.hi[0], 0, b.lo[0] - a.hi[0]});
  const double dy = std::max({a.lo[1] - b.hi[1], 0, b.lo[1] - a.hi[1]});
  return std::hypot(dx, dy);
}

TEST(MapgenAssemblies, WallsArePartitionsMasonryOrGlazing) {
  int open_plan_glass = 0, meeting_glass = 0;
  for (const GeneratedMap& m : catalog_maps()) {
    SCOPED_TRACE("map " + m.name);
    std::map<Material, int> count;
    for (const MapBox& b : m.boxes) {
      if (b.kind != BoxKind::kWall && b.kind != BoxKind::kLintel) continue;
      ++count[b.material];
      switch (b.material) {
        case Material::kConcrete:
          EXPECT_TRUE(has_thickness(b, L::kOuterWall));
          break;
        case Material::kDrywallPartition:
          EXPECT_TRUE(has_thickness(b, L::kPartition));
          break;
        case Material::kSingleGlazing:
          EXPECT_TRUE(has_thickness(b, L::kSingleGlazingPane));
          break;
        case Material::kBrick:
          EXPECT_TRUE(has_thickness(b, L::kMasonry));
          // Masonry only where the topology has it: party walls, an open plan's core.
          EXPECT_TRUE(m.topology == Topology::kApartment || m.topology == Topology::kOpenPlan);
          break;
        default:
          ADD_FAILURE() << "wall of " << material_name(b.material);
      }
      // Glass walls: meeting-room fronts run full height (wall) or over their doors (lintel);
      // free-standing open-plan screens are walls in open-plan maps.
      if (b.material == Material::kSingleGlazing)
        ++(m.topology == Topology::kOpenPlan ? open_plan_glass : meeting_glass);
    }
    EXPECT_GT(count[Material::kDrywallPartition], 0);
    EXPECT_GT(count[Material::kConcrete], 0);
    if (m.topology == Topology::kApartment) {
      EXPECT_GT(count[Material::kBrick], 0) << "party walls";
    }
  }
  EXPECT_GT(open_plan_glass, 0);
  EXPECT_GT(meeting_glass, 0);
}

TEST(MapgenAssemblies, WindowsAreDoubleGlazedPanesAboveConcreteSills) {
  int panes = 0;
  for (const GeneratedMap& m : catalog_maps()) {
    SCOPED_TRACE("map " + m.name);
    for (const MapBox& b : m.boxes) {
      if (b.material == Material::kDoubleGlazing) {
        EXPECT_EQ(b.kind, BoxKind::kWindowGlass);
      }
      if (b.kind != BoxKind::kWindowGlass) continue;
      ++panes;
      EXPECT_EQ(b.material, Material::kDoubleGlazing);
      EXPECT_EQ(thickness(b), L::kDoubleGlazingPane);
      EXPECT_EQ(b.lo[2], 900);
      EXPECT_EQ(b.hi[2], L::kDoorHeight);
      // The sill under the pane is the facade's full thickness, so the floor grid keeps the
      // robot off the pane through the sill whatever the pane's thickness.
      const bool sill = std::any_of(m.boxes.begin(), m.boxes.end(), [&](const MapBox& s) {
        return s.material == Material::kConcrete && s.hi[2] == b.lo[2] && s.lo[2] == 0 &&
               footprint_within(b, MapRect{s.lo[0], s.lo[1], s.hi[0], s.hi[1]});
      });
      EXPECT_TRUE(sill) << "pane at " << b.lo[0] << "," << b.lo[1];
    }
  }
  EXPECT_GT(panes, 21 * 5);
}

TEST(MapgenAssemblies, FurnitureIsWoodShellOrMetal) {
  for (const GeneratedMap& m : catalog_maps()) {
    int shells = 0;
    for (const MapBox& b : m.boxes) {
      if (b.kind != BoxKind::kFurniture) continue;
      EXPECT_TRUE(b.material == Material::kWoodShell || b.material == Material::kMetal)
          << "map " << m.name << ": furniture of " << material_name(b.material);
      shells += b.material == Material::kWoodShell ? 1 : 0;
    }
    EXPECT_GT(shells, 0) << "map " << m.name;
  }
}

TEST(MapgenAssemblies, DoorLeavesStandOpenInsideRooms) {
  int doors = 0, leaves = 0;
  for (const GeneratedMap& m : catalog_maps()) {
    SCOPED_TRACE("map " + m.name);
    int map_leaves = 0;
    for (const MapDoor& d : m.doors) {
      ++doors;
      if (d.leaf < 0) continue;
      ++map_leaves;
      ASSERT_LT(static_cast<std::size_t>(d.leaf), m.boxes.size());
      const MapBox& b = m.boxes[static_cast<std::size_t>(d.leaf)];
      EXPECT_EQ(b.kind, BoxKind::kDoor);
      EXPECT_EQ(b.material, Material::kWoodDoor);
      EXPECT_EQ(thickness(b), L::kDoorLeaf);
      EXPECT_EQ(length(b), d.width) << "leaf as wide as the opening";
      EXPECT_EQ(b.lo[2], 0);
      EXPECT_GE(b.hi[2], 2000);
      EXPECT_LE(b.hi[2], 2100);
      // Open at 90 degrees: the leaf runs across the wall, beside one jamb, outside the opening,
      // starting at the wall's face plus the hinge gap (walls are 10, 100 or 200 mm thick).
      const int along = d.along_x ? 0 : 1, across = 1 - along;
      const int centre = d.along_x ? d.x : d.y, wall = d.along_x ? d.y : d.x;
      EXPECT_EQ(b.hi[along] - b.lo[along], L::kDoorLeaf);
      EXPECT_TRUE(b.hi[along] == centre - d.width / 2 || b.lo[along] == centre + d.width / 2);
      const int near = b.lo[across] > wall ? b.lo[across] - wall : wall - b.hi[across];
      EXPECT_TRUE(near == L::kHingeGap + L::kPartition / 2 || near == L::kHingeGap + L::kMasonry / 2 ||
                  near == L::kHingeGap + L::kSingleGlazingPane / 2)
          << near;
      // Inside a room (never in a corridor or an open area).
      const bool in_room = std::any_of(m.rooms.begin(), m.rooms.end(), [&](const MapRoom& r) {
        return !r.circulation && footprint_within(b, r.rect);
      });
      EXPECT_TRUE(in_room);
      // Nothing else occupies it, and furniture keeps 300 mm from it.
      for (std::size_t k = 0; k < m.boxes.size(); ++k) {
        if (static_cast<int>(k) == d.leaf) continue;
        EXPECT_FALSE(volumes_overlap(b, m.boxes[k])) << "box " << k << " overlaps the leaf " << d.leaf;
        if (m.boxes[k].kind == BoxKind::kFurniture) {
          EXPECT_GE(footprint_gap(b, m.boxes[k]), 300.0);
        }
      }
    }
    // Most doorways lead into a room whose leaf fits; the rest stay bare openings.
    EXPECT_GE(2 * map_leaves, static_cast<int>(m.doors.size()));
    leaves += map_leaves;
    int kind_door = 0;
    for (const MapBox& b : m.boxes) kind_door += b.kind == BoxKind::kDoor ? 1 : 0;
    EXPECT_EQ(kind_door, map_leaves) << "every door box belongs to a doorway";
  }
  RecordProperty("doorways", doors);
  RecordProperty("leaves", leaves);
  std::printf("catalog A..U: %d doorways, %d with a door leaf\n", doors, leaves);
}

TEST(MapgenAssemblies, LeavesKeepEveryFloorConnectedAndEveryRoomReachable) {
  const auto& maps = catalog_maps();
  const auto& plans = catalog_plans();
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const GeneratedMap& m = maps[i];
    const FloorPlan& p = plans[i];
    SCOPED_TRACE("map " + m.name);
    const std::size_t free_cells = p.grid.free_count();
    const auto reach =
        static_cast<std::size_t>(std::count(p.reachable.data().begin(), p.reachable.data().end(), 1));
    EXPECT_EQ(reach, free_cells) << "one connected free region";
    // The ray-cast grid and the generator's own raster agree cell for cell in number.
    EXPECT_EQ(free_cells, m.free_cells);
    // Every room with a doorway (all of them) has reachable floor.
    for (const MapRoom& r : m.rooms) {
      std::size_t n = 0;
      for (int iy = 0; iy < p.grid.spec().height; ++iy)
        for (int ix = 0; ix < p.grid.spec().width; ++ix) {
          const Vec2 c = p.grid.spec().center({ix, iy});
          if (c.x() * 1000 > r.rect.x0 && c.x() * 1000 < r.rect.x1 && c.y() * 1000 > r.rect.y0 &&
              c.y() * 1000 < r.rect.y1 && p.reachable.at(ix, iy))
            ++n;
        }
      EXPECT_GT(n, 0u) << room_use_name(r.use) << " at " << r.rect.x0 << "," << r.rect.y0;
    }
  }
}

TEST(MapgenAssemblies, NoFreeCellWithinTheRobotRadiusOfAnyBox) {
  // The thin boxes (10 mm glass, 24 mm panes, 40 mm leaves) must block the robot like walls do:
  // compare every free cell of the ray-cast floor grid with every box in millimetres.
  const auto& maps = catalog_maps();
  const auto& plans = catalog_plans();
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const GeneratedMap& m = maps[i];
    const FloorGrid& g = plans[i].grid;
    const FloorGridOptions& o = g.options();
    const double r_mm = o.robot_radius * 1000.0;
    const int z_clear = static_cast<int>(std::lround(o.floor_clearance * 1000.0));
    const int z_top = static_cast<int>(std::lround(o.robot_height * 1000.0));
    int too_close = 0;
    for (int iy = 0; iy < g.spec().height; ++iy) {
      for (int ix = 0; ix < g.spec().width; ++ix) {
        if (!g.free(GridIndex{ix, iy})) continue;
        const Vec2 c = g.spec().center({ix, iy});
        const double cx = c.x() * 1000.0, cy = c.y() * 1000.0;
        for (const MapBox& b : m.boxes) {
          if (b.kind == BoxKind::kFloor || b.kind == BoxKind::kCeiling) continue;
          if (b.lo[2] >= z_top || b.hi[2] <= z_clear) continue;  // above or under the robot
          const double dx = std::max({b.lo[0] - cx, 0.0, cx - b.hi[0]});
          const double dy = std::max({b.lo[1] - cy, 0.0, cy - b.hi[1]});
          if (std::hypot(dx, dy) < r_mm) {
            if (++too_close <= 3)
              ADD_FAILURE() << "map " << m.name << ": free cell (" << cx << ", " << cy << ") mm is "
                            << std::hypot(dx, dy) << " mm from a " << material_name(b.material) << " box";
          }
        }
      }
    }
    EXPECT_EQ(too_close, 0) << "map " << m.name;
  }
}

}  // namespace
}  // namespace wdt
