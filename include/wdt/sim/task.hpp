#pragma once
/// A navigation task (docs/simulator.md): a floor plan, the wireless field of its target's transmitter,
/// which target, and the seed that fixes every random draw of the episode.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "wdt/geometry/grid2d.hpp"
#include "wdt/rf/field.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {

/// One episode's definition. The plan and field are shared, immutable, and outlive the task.
struct Task {
  std::shared_ptr<const FloorPlan> plan;
  std::shared_ptr<const WirelessField> field;  ///< traced for this target's Tx
  int target_index = 0;                        ///< 0-based index into plan->spec.targets
  std::uint64_t seed = 0;                      ///< episode seed (see stream_seed)
  /// The episode's start pose; none: the plan's (the benchmark's fixed start). Training may draw
  /// others (VecEnv::set_random_starts).
  std::optional<Pose2> start = std::nullopt;

  /// Where the episode starts: `start`, else the plan's start.
  const Pose2& start_pose() const { return start ? *start : plan->spec.start; }

  /// The target (asserts a valid index).
  const Target& target() const { return plan->spec.targets[static_cast<std::size_t>(target_index)]; }
  /// Seed of one random stream of this episode: derive_seed({map name, target id, seed, purpose}),
  /// purposes "actuation", "odometry", "wireless".
  std::uint64_t stream_seed(const char* purpose) const;
  /// Throws Error if the plan or field is missing, the index is out of range or the field's grid
  /// differs from the plan's floor grid.
  void validate() const;
};

/// Per-(plan, target) data computed once and shared by every episode of it.
struct TaskGeometry {
  /// Geodesic distance (m) from each floor-grid cell centre to the target's cell centre over free
  /// cells, 8-connected (steps 0.25 m and 0.25 sqrt 2 m; a diagonal needs both side cells free,
  /// as FloorGrid::reachable_from); +inf where unreachable or not free. Same spec as the grid.
  Grid2D<float> geodesic;
  /// Geodesic distance at a world position: the value of its cell (inf outside the grid).
  double geodesic_at(const Vec2& p) const;
};

/// Dijkstra from the target's cell. Throws Error if the target's cell is not free.
std::shared_ptr<const TaskGeometry> make_task_geometry(const FloorPlan& plan, int target_index);

}  // namespace wdt
