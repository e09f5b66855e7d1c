#include "wdt/sim/task.hpp"

#include <cmath>
#include <limits>
#include <queue>

#include "wdt/core/error.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/sim/config.hpp"

namespace wdt {

std::uint64_t Task::stream_seed(const char* purpose) const {
  return derive_seed({std::string_view(plan->spec.name), target().id, seed, purpose});
}

void Task::validate() const {
  require(plan != nullptr, "", "task.plan", "missing floor plan");
  const std::string file = plan->spec.file.string();
  require(field != nullptr, file, "task.field", "missing wireless field");
  require(target_index >= 0 && static_cast<std::size_t>(target_index) < plan->spec.targets.size(),
          file, "task.target_index",
          "target index " + std::to_string(target_index) + " out of range (" +
              std::to_string(plan->spec.targets.size()) + " targets)");
  require(field->spec() == plan->grid.spec(), file, "task.field",
          "the field's grid differs from the plan's floor grid");
}

double TaskGeometry::geodesic_at(const Vec2& p) const {
  const GridIndex g = geodesic.spec().cell_of(p);
  if (!geodesic.contains(g)) return std::numeric_limits<double>::infinity();
  return geodesic(g);
}

std::shared_ptr<const TaskGeometry> make_task_geometry(const FloorPlan& plan, int target_index) {
  require(target_index >= 0 && static_cast<std::size_t>(target_index) < plan.spec.targets.size(),
          plan.spec.file.string(), "target_index", "out of range");
  const FloorGrid& grid = plan.grid;
  const GridSpec& spec = grid.spec();
  const Vec2 target = plan.spec.targets[static_cast<std::size_t>(target_index)].position;
  const GridIndex t = spec.cell_of(target);
  require(grid.free(t), plan.spec.file.string(),
          "targets[" + std::to_string(target_index) + "]", "target cell is not free");

  auto geo = std::make_shared<TaskGeometry>();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  geo->geodesic = Grid2D<float>(spec, kInf);
  std::vector<double> dist(spec.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[spec.linear(t)] = 0.0;
  open.push({0.0, spec.linear(t)});
  const double straight = spec.cell, diagonal = spec.cell * std::sqrt(2.0);
  while (!open.empty()) {
    const auto [d, li] = open.top();
    open.pop();
    if (d > dist[li]) continue;
    const GridIndex g = spec.unlinear(li);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const GridIndex n{g.ix + dx, g.iy + dy};
        if (!grid.free(n)) continue;
        // Diagonals need both side cells free, as FloorGrid::reachable_from.
        if (dx != 0 && dy != 0 &&
            (!grid.free(GridIndex{g.ix + dx, g.iy}) || !grid.free(GridIndex{g.ix, g.iy + dy})))
          continue;
        const double nd = d + ((dx != 0 && dy != 0) ? diagonal : straight);
        const std::size_t ni = spec.linear(n);
        if (nd < dist[ni]) {
          dist[ni] = nd;
          open.push({nd, ni});
        }
      }
    }
  }
  for (std::size_t i = 0; i < dist.size(); ++i) geo->geodesic.data()[i] = static_cast<float>(dist[i]);
  return geo;
}

void SimConfig::validate() const {
  auto nonneg = [](double v, const char* field) {
    require(std::isfinite(v) && v >= 0.0, "", field, "must be a finite value >= 0");
  };
  steps.validate("sim");
  nonneg(actuation.forward, "sim.actuation.forward");
  nonneg(actuation.lateral, "sim.actuation.lateral");
  nonneg(actuation.heading, "sim.actuation.heading");
  nonneg(odometry.forward, "sim.odometry.forward");
  nonneg(odometry.lateral, "sim.odometry.lateral");
  nonneg(odometry.heading, "sim.odometry.heading");
  nonneg(wireless.snr_db, "sim.wireless.snr_db");
  nonneg(wireless.angle_los, "sim.wireless.angle_los");
  nonneg(wireless.angle_nlos, "sim.wireless.angle_nlos");
  require(depth.beams >= 1, "", "sim.depth.beams", "must be >= 1");
  require(depth.fov >= 0.0 && depth.fov < 2.0 * kPi, "", "sim.depth.fov", "must be in [0, 2 pi)");
  require(depth.max_range > 0.0, "", "sim.depth.max_range", "must be > 0");
  require(camera.width >= 8 && camera.height >= 8, "", "sim.camera", "image must be >= 8 x 8");
  require(camera.hfov > 0.0 && camera.hfov < kPi, "", "sim.camera.hfov", "must be in (0, pi)");
  require(camera.marker_radius > 0.0, "", "sim.camera.marker_radius", "must be > 0");
  require(success_radius > 0.0, "", "sim.success_radius", "must be > 0");
  require(horizon >= 1, "", "sim.horizon", "must be >= 1");
  require(subgoal_distance > 0.0, "", "sim.subgoal_distance", "must be > 0");
  require(decision_max_primitives >= 1, "", "sim.decision_max_primitives", "must be >= 1");
  require(subgoal_detour_ratio == 0.0 || subgoal_detour_ratio >= 1.0, "", "sim.subgoal_detour_ratio",
          "must be 0 (off) or >= 1");
}

}  // namespace wdt
