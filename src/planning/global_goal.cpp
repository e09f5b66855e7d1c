#include "wdt/planning/global_goal.hpp"

#include <cmath>
#include <limits>
#include <queue>

#include "planning/map_cost.hpp"

namespace wdt {

double visible_unknown_area(const MapView& map, const Vec2& p, double range, int rays,
                            double obstacle_threshold, const std::vector<std::uint8_t>* seen_by) {
  const GridSpec& s = map.spec;
  // Each ray steps half a cell at a time; a cell crossed by several rays counts once.
  std::vector<std::uint8_t> counted(s.size(), 0);
  const double step = 0.5 * s.cell;
  const int n_steps = static_cast<int>(range / step);
  int unknown = 0;
  for (int r = 0; r < rays; ++r) {
    const double a = 2.0 * kPi * r / rays;
    const Vec2 d(std::cos(a), std::sin(a));
    for (int k = 1; k <= n_steps; ++k) {
      const GridIndex g = s.cell_of(p + (k * step) * d);
      if (!s.contains(g)) break;
      if (detail::map_obstacle(map, g.ix, g.iy, obstacle_threshold)) break;
      const std::size_t i = s.linear(g);
      if (counted[i] != 0) continue;
      counted[i] = 1;
      if (!map.is_explored(i) || (seen_by != nullptr && (*seen_by)[i] == 0)) ++unknown;
    }
  }
  return unknown * s.cell * s.cell;
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::vector<GlobalGoal> score_global_goals(const std::vector<FrontierCluster>& clusters, const Pose2& pose,
                                           const MapView& map, const GlobalGoalOptions& options,
                                           const std::vector<std::uint8_t>* seen) {
  const GridSpec& s = map.spec;
  const std::vector<double> dist =
      explored_path_lengths(map, pose.position(), options.inflation_radius, options.obstacle_threshold);
  bool any_large = false;
  for (const FrontierCluster& c : clusters) any_large = any_large || static_cast<int>(c.size()) >= options.min_size;
  std::vector<GlobalGoal> out(clusters.size());
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    GlobalGoal& g = out[k];
    g.cluster = k;
    g.path_length = kInf;
    g.score = -1.0;
    const FrontierCluster& c = clusters[k];
    if (any_large && static_cast<int>(c.size()) < options.min_size) continue;
    GridIndex at{};
    for (const GridIndex& cell : c.cells) {
      const double d = s.contains(cell) ? dist[s.linear(cell)] : kInf;
      if (d < g.path_length) {
        g.path_length = d;
        at = cell;
      }
    }
    if (!std::isfinite(g.path_length)) continue;
    g.target = s.center(at);
    g.new_area = visible_unknown_area(map, g.target, options.view_range, options.view_rays,
                                      options.obstacle_threshold, seen);
    const Vec2 to = g.target - pose.position();
    const double turn =
        to.squaredNorm() > 0.0 ? std::abs(angle_diff(std::atan2(to.y(), to.x()), pose.phi)) : 0.0;
    g.score = g.new_area / (g.path_length + options.cost_overhead + options.turn_cost * turn);
  }
  return out;
}

std::optional<GlobalGoal> choose_global_goal(const std::vector<FrontierCluster>& clusters, const Pose2& pose,
                                             const MapView& map, const GlobalGoalOptions& options,
                                             const std::vector<std::uint8_t>* seen) {
  std::optional<GlobalGoal> best;
  for (const GlobalGoal& g : score_global_goals(clusters, pose, map, options, seen))
    if (g.score > 0.0 && (!best || g.score > best->score)) best = g;
  return best;
}

}  // namespace wdt
