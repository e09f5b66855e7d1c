#include "wdt/planning/global_goal.hpp"

#include <cmath>
#include <limits>
#include <queue>

#include "planning/map_cost.hpp"

namespace wdt {

double visible_unknown_area(const MapView& map, const Vec2& p, double range, int rays, double obstacle_threshold) {
  const GridSpec& s = map.spec;
  // Each ray steps half a cell at a time; a cell crossed by several rays counts once.
  std::vector<std::uint8_t> seen(s.size(), 0);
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
      if (seen[i] != 0) continue;
      seen[i] = 1;
      if (!map.is_explored(i)) ++unknown;
    }
  }
  return unknown * s.cell * s.cell;
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Dijkstra path lengths (m) from the robot's cell through explored cells clear of inflated
// obstacles, 8-connected without corner cutting (the frontier choice's metric).
std::vector<double> path_lengths(const MapView& map, const Vec2& from, const GlobalGoalOptions& o) {
  const GridSpec& s = map.spec;
  std::vector<double> dist(s.size(), kInf);
  if (!s.contains(s.cell_of(from))) return dist;
  const auto offsets = detail::inflation_offsets(o.inflation_radius, s.cell);
  std::vector<std::int8_t> ok(s.size(), -1);
  auto passable = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= s.width || y >= s.height) return false;
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(x);
    if (ok[i] < 0) {
      bool good = map.is_explored(i);
      for (const auto& [dx, dy] : offsets) {
        if (!good) break;
        const int a = x + dx, b = y + dy;
        if (a >= 0 && b >= 0 && a < s.width && b < s.height && detail::map_obstacle(map, a, b, o.obstacle_threshold))
          good = false;
      }
      ok[i] = good ? 1 : 0;
    }
    return ok[i] == 1;
  };
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t start = s.linear(s.cell_of(from));
  dist[start] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const GridIndex g = s.unlinear(i);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !passable(g.ix + dx, g.iy + dy)) continue;
        if (dx != 0 && dy != 0 && (!passable(g.ix + dx, g.iy) || !passable(g.ix, g.iy + dy))) continue;
        const std::size_t j = s.linear({g.ix + dx, g.iy + dy});
        const double nd = d + s.cell * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        if (nd < dist[j]) {
          dist[j] = nd;
          open.push({nd, j});
        }
      }
    }
  }
  return dist;
}
}  // namespace

std::vector<GlobalGoal> score_global_goals(const std::vector<FrontierCluster>& clusters, const Pose2& pose,
                                           const MapView& map, const GlobalGoalOptions& options) {
  const GridSpec& s = map.spec;
  const std::vector<double> dist = path_lengths(map, pose.position(), options);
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
    g.new_area = visible_unknown_area(map, g.target, options.view_range, options.view_rays, options.obstacle_threshold);
    g.score = g.new_area / (g.path_length + options.cost_overhead);
  }
  return out;
}

std::optional<GlobalGoal> choose_global_goal(const std::vector<FrontierCluster>& clusters, const Pose2& pose,
                                             const MapView& map, const GlobalGoalOptions& options) {
  std::optional<GlobalGoal> best;
  for (const GlobalGoal& g : score_global_goals(clusters, pose, map, options))
    if (g.score > 0.0 && (!best || g.score > best->score)) best = g;
  return best;
}

}  // namespace wdt
