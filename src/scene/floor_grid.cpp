#include "wdt/scene/floor_grid.hpp"

#include <array>
#include <cmath>
#include <deque>
#include <string>

#include "wdt/core/error.hpp"

namespace wdt {
namespace {

constexpr int kRingDirections = 16;

/// What a cell holds at robot height, by ray casts against the mesh.
CellState classify_cell(const Scene& scene, const Vec2& c, const FloorGridOptions& o) {
  const double z_floor = o.floor_z;
  const double z_top = o.floor_z + o.robot_height;
  const double z_clear = o.floor_z + o.floor_clearance;
  const Vec3 down(0, 0, -1);
  // 1. Floor under the centre: the first surface below robot height must be the floor.
  const RayHit h = scene.intersect(Vec3(c.x(), c.y(), z_top), down, 0.0, o.robot_height + 0.5);
  if (!h.hit) return CellState::kOutside;
  const double z_hit = z_top - h.t;
  if (z_hit < z_floor - 0.1) return CellState::kOutside;  // a hole or a lower level
  if (z_hit > z_clear) return CellState::kObstacle;
  // Inside a closed solid (a thick wall) the horizontal probes see back faces first. Faces of
  // abutting boxes can be coplanar, so vote over four directions.
  int back_faces = 0;
  for (int k = 0; k < 4; ++k) {
    const double a = 0.5 * kPi * k + 0.1;  // off-axis, to avoid running along a face
    const Vec3 d(std::cos(a), std::sin(a), 0);
    const RayHit side = scene.intersect(Vec3(c.x(), c.y(), 0.5 * (z_clear + z_top)), d);
    back_faces += side.hit && side.normal.dot(d) > 0.0 ? 1 : 0;
  }
  if (back_faces >= 2) return CellState::kObstacle;
  // 2. The robot's body: vertical probes over its disc and horizontal probes to its rim.
  const double span = z_top - z_clear;
  for (double r : {0.5 * o.robot_radius, o.robot_radius}) {
    for (int k = 0; k < kRingDirections; ++k) {
      const double a = 2.0 * kPi * k / kRingDirections;
      const Vec3 p(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z_top);
      if (scene.occluded(p, down, 0.0, span)) return CellState::kObstacle;
    }
  }
  for (double z : {z_clear + 0.02, 0.5 * (z_clear + z_top), z_top - 0.02}) {
    for (int k = 0; k < kRingDirections; ++k) {
      const double a = 2.0 * kPi * k / kRingDirections;
      if (scene.occluded(Vec3(c.x(), c.y(), z), Vec3(std::cos(a), std::sin(a), 0), 0.0, o.robot_radius))
        return CellState::kObstacle;
    }
  }
  return CellState::kFree;
}

}  // namespace

FloorGrid FloorGrid::build(const Scene& scene, const FloorGridOptions& options) {
  if (!(options.cell > 0.0) || !(options.robot_radius >= 0.0) || !(options.robot_height > 0.0))
    throw Error("floor grid: cell, robot_radius and robot_height must be positive");
  const Aabb3& b = scene.bounds();
  GridSpec spec;
  spec.cell = options.cell;
  spec.origin = Vec2(std::floor(b.lo.x() / options.cell) * options.cell,
                     std::floor(b.lo.y() / options.cell) * options.cell);
  spec.width = static_cast<int>(std::ceil((b.hi.x() - spec.origin.x()) / options.cell));
  spec.height = static_cast<int>(std::ceil((b.hi.y() - spec.origin.y()) / options.cell));
  if (spec.width <= 0 || spec.height <= 0 || spec.size() > 16'000'000)
    throw Error("", "grid",
                "the mesh's horizontal extent gives " + std::to_string(spec.width) + " x " +
                    std::to_string(spec.height) + " cells (at most 16 million; check units and up_axis)");
  Grid2D<CellState> cells(spec, CellState::kOutside);
  for (int iy = 0; iy < spec.height; ++iy)
    for (int ix = 0; ix < spec.width; ++ix)
      cells.at(ix, iy) = classify_cell(scene, spec.center({ix, iy}), options);
  return FloorGrid(std::move(cells), options);
}

std::size_t FloorGrid::free_count() const {
  std::size_t n = 0;
  for (CellState s : cells_.data()) n += s == CellState::kFree ? 1 : 0;
  return n;
}

bool FloorGrid::segment_free(const Vec2& a, const Vec2& b) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
  for (int i = 0; i <= steps; ++i) {
    if (!free(Vec2(a + (b - a) * (static_cast<double>(i) / steps)))) return false;
  }
  return true;
}

Grid2D<std::uint8_t> FloorGrid::reachable_from(GridIndex start) const {
  Grid2D<std::uint8_t> seen(spec(), 0);
  if (!free(start)) return seen;
  std::deque<GridIndex> queue{start};
  seen(start) = 1;
  static constexpr std::array<std::array<int, 2>, 8> kNbr = {
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  while (!queue.empty()) {
    const GridIndex g = queue.front();
    queue.pop_front();
    for (const auto& d : kNbr) {
      const GridIndex n{g.ix + d[0], g.iy + d[1]};
      if (!free(n) || seen(n)) continue;
      if (d[0] != 0 && d[1] != 0 && (!free(GridIndex{g.ix + d[0], g.iy}) || !free(GridIndex{g.ix, g.iy + d[1]})))
        continue;  // no corner cutting
      seen(n) = 1;
      queue.push_back(n);
    }
  }
  return seen;
}

}  // namespace wdt
