#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wdt/scene/floor_grid.hpp"
#include "wdt/scene/mesh.hpp"

namespace wdt {
namespace {

const std::string kDir = std::string(WDT_TEST_DATA) + "/scene/";

/// Distance from a point to an axis-aligned rectangle (0 inside).
double rect_distance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

/// The closed-form truth for the fixture room (make_fixtures.py): free iff the centre is inside
/// the room's interior [0,4]x[0,3] at least r from every wall and from the pillar.
CellState expected(const Vec2& c, double r) {
  const bool inside_outer = c.x() > -0.2 && c.x() < 4.2 && c.y() > -0.2 && c.y() < 3.2;
  if (!inside_outer) return CellState::kOutside;
  const bool clear_walls = c.x() >= r && c.x() <= 4.0 - r && c.y() >= r && c.y() <= 3.0 - r;
  const bool clear_pillar = rect_distance(c, Vec2(1.75, 1.25), Vec2(2.25, 1.75)) >= r;
  return clear_walls && clear_pillar ? CellState::kFree : CellState::kObstacle;
}

TEST(FloorGrid, HandMadeRoomMatchesClosedForm) {
  MeshImportOptions o;
  const Scene scene(load_mesh(kDir + "room.ply", o));
  FloorGridOptions g;
  const FloorGrid grid = FloorGrid::build(scene, g);
  EXPECT_DOUBLE_EQ(grid.spec().origin.x(), -0.25);
  EXPECT_DOUBLE_EQ(grid.spec().origin.y(), -0.25);
  EXPECT_EQ(grid.spec().width, 18);   // [-0.25, 4.25)
  EXPECT_EQ(grid.spec().height, 14);  // [-0.25, 3.25)
  int mismatches = 0;
  for (int iy = 0; iy < grid.spec().height; ++iy)
    for (int ix = 0; ix < grid.spec().width; ++ix) {
      const Vec2 c = grid.spec().center({ix, iy});
      const CellState want = expected(c, g.robot_radius);
      // Cells over the outer walls are "obstacle" to the grid (floor slab under a wall); the
      // closed form calls them obstacle too since they lie within the outer box.
      if (grid.cells().at(ix, iy) != want) {
        ++mismatches;
        ADD_FAILURE() << "cell (" << ix << "," << iy << ") centre (" << c.x() << "," << c.y() << ")";
      }
    }
  EXPECT_EQ(mismatches, 0);
  // 14 x 10 interior cells minus the pillar's 4 x 4 footprint less its 4 corner cells.
  EXPECT_EQ(grid.free_count(), 140u - 12u);
}

TEST(FloorGrid, RobotRadiusMatters) {
  const Scene scene(load_mesh(kDir + "room.ply", {}));
  FloorGridOptions thin;
  thin.robot_radius = 0.05;
  const FloorGrid grid = FloorGrid::build(scene, thin);
  // With r = 0.05 the cells at 0.125 m from the walls become free: 16 x 12 minus pillar 2x2... 
  // pillar blocks centres within 0.05 of [1.75,2.25]x[1.25,1.75]: x in {1.875, 2.125}, y {1.375, 1.625}.
  EXPECT_EQ(grid.free_count(), 16u * 12u - 4u);
}

TEST(FloorGrid, ThinBoxesBlockEveryCellWithinTheRadiusWhereverTheyLie) {
  // A glass pane (10 mm), a window pane unit (24 mm) and a door leaf (40 mm), tall and alone on a
  // floor slab, at many offsets against the cell lattice: every cell whose centre lies within the
  // robot's radius of the box is blocked (the probes' rim closes the gaps between their spokes),
  // and every cell beyond the circumscribed probe polygon is free.
  const FloorGridOptions o;
  const double rim = o.robot_radius / std::cos(kPi / 16.0);
  int checked_near = 0;
  for (double t : {0.010, 0.024, 0.040}) {
    for (int i = 0; i < 15; ++i) {
      for (int j = 0; j < 14; ++j) {
        const Vec2 lo(0.6 + 0.017 * i, 0.5 + 0.019 * j);
        const Vec2 hi = lo + Vec2(t, 0.9);
        TriangleMesh mesh;
        mesh.add_box(Vec3(-0.5, -0.5, -0.2), Vec3(2.5, 2.5, 0.0), Material::kConcrete);
        mesh.add_box(Vec3(lo.x(), lo.y(), 0.0), Vec3(hi.x(), hi.y(), 2.0), Material::kWoodDoor);
        const FloorGrid grid = FloorGrid::build(Scene(std::move(mesh)), o);
        for (int iy = 0; iy < grid.spec().height; ++iy)
          for (int ix = 0; ix < grid.spec().width; ++ix) {
            const Vec2 c = grid.spec().center({ix, iy});
            if (c.x() < -0.4 || c.x() > 2.4 || c.y() < -0.4 || c.y() > 2.4) continue;  // slab edge
            const double d = rect_distance(c, lo, hi);
            if (d < o.robot_radius) {
              ++checked_near;
              EXPECT_FALSE(grid.free(GridIndex{ix, iy}))
                  << "t " << t << " box at " << lo.transpose() << ": cell " << c.transpose() << " at " << d
                  << " m is free";
            } else if (d > rim + 1e-6) {
              EXPECT_TRUE(grid.free(GridIndex{ix, iy}))
                  << "t " << t << ": cell " << c.transpose() << " at " << d;
            }
          }
      }
    }
  }
  EXPECT_GT(checked_near, 3 * 15 * 14 * 4);  // the sweep did test near cells
}

TEST(FloorGrid, ReachabilityAndSegments) {
  // A 6 x 3 grid with a wall column at ix = 3 except a gap at iy = 2.
  GridSpec spec;
  spec.width = 6;
  spec.height = 3;
  Grid2D<CellState> cells(spec, CellState::kFree);
  cells.at(3, 0) = CellState::kObstacle;
  cells.at(3, 1) = CellState::kObstacle;
  FloorGrid grid(cells, {});
  auto reach = grid.reachable_from({0, 0});
  EXPECT_TRUE(reach.at(5, 0));
  cells.at(3, 2) = CellState::kObstacle;
  FloorGrid closed(cells, {});
  reach = closed.reachable_from({0, 0});
  EXPECT_FALSE(reach.at(5, 0));
  EXPECT_TRUE(reach.at(2, 2));
  // Segment rule: crossing the wall column is blocked, staying left of it is free.
  EXPECT_FALSE(grid.segment_free(spec.center({2, 0}), spec.center({4, 0})));
  EXPECT_TRUE(grid.segment_free(spec.center({0, 0}), spec.center({2, 1})));
  EXPECT_TRUE(grid.segment_free(spec.center({2, 2}), spec.center({4, 2})));
}

}  // namespace
}  // namespace wdt
