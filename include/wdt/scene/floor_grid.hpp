#pragma once
/// The floor grid: 2D occupancy truth at robot height, derived by casting rays against the mesh
/// (so any user mesh gets one). A cell is free when a floor surface lies under its centre and no
/// geometry lies within the robot's radius between the floor clearance and the robot's height.
/// Horizontal probes run along the spokes and the rim of the 16-gon circumscribed about the robot's
/// disc, so every box reaching inside the disc is seen, however thin (a 10 mm glass pane, a 40 mm
/// door leaf); geometry between the radius and the 16-gon (at most 2 % farther) may block too.
#include <cstdint>
#include <optional>
#include <vector>

#include "wdt/geometry/grid2d.hpp"
#include "wdt/scene/scene.hpp"

namespace wdt {

struct FloorGridOptions {
  double cell = 0.25;           ///< m
  double robot_radius = 0.15;   ///< m
  double robot_height = 1.2;    ///< m above the floor; obstacles below this block the robot
  double floor_clearance = 0.05;///< m; geometry lower than this above the floor is floor
  double floor_z = 0.0;         ///< m, height of the walkable floor
};

enum class CellState : std::uint8_t { kOutside = 0, kObstacle = 1, kFree = 2 };

class FloorGrid {
 public:
  FloorGrid() = default;
  FloorGrid(Grid2D<CellState> cells, FloorGridOptions options)
      : cells_(std::move(cells)), options_(options) {}

  /// Ray-casts the grid over the scene's horizontal bounds.
  static FloorGrid build(const Scene& scene, const FloorGridOptions& options);

  const GridSpec& spec() const { return cells_.spec(); }
  const Grid2D<CellState>& cells() const { return cells_; }
  const FloorGridOptions& options() const { return options_; }
  bool free(GridIndex g) const { return cells_.contains(g) && cells_(g) == CellState::kFree; }
  bool free(const Vec2& p) const { return free(spec().cell_of(p)); }
  std::size_t free_count() const;

  /// The motion rule shared by the simulator and every planner: a straight move a -> b is
  /// collision-free when every point sampled along it (every 0.05 m, both ends included) lies in a
  /// free cell. Free cells already keep the robot's radius from obstacles.
  bool segment_free(const Vec2& a, const Vec2& b) const;

  /// 8-connected flood fill from a cell: true per cell reachable through free cells (diagonal moves
  /// need both side cells free).
  Grid2D<std::uint8_t> reachable_from(GridIndex start) const;

 private:
  Grid2D<CellState> cells_;
  FloorGridOptions options_;
};

}  // namespace wdt
