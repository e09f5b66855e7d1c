#include "wdt/planning/frontiers.hpp"

#include <cmath>
#include <deque>
#include <limits>
#include <queue>

#include "planning/map_cost.hpp"

namespace wdt {

std::vector<FrontierCluster> frontiers(const MapView& map, double obstacle_threshold) {
  const GridSpec& s = map.spec;
  const int w = s.width, h = s.height;
  std::vector<std::uint8_t> is_frontier(s.size(), 0);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy * w + ix);
      if (!map.is_explored(i) || map.obstacle[i] > obstacle_threshold) continue;
      const int nx[4] = {ix + 1, ix - 1, ix, ix}, ny[4] = {iy, iy, iy + 1, iy - 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
        if (!map.is_explored(static_cast<std::size_t>(ny[k] * w + nx[k]))) {
          is_frontier[i] = 1;
          break;
        }
      }
    }
  }
  std::vector<FrontierCluster> out;
  std::deque<GridIndex> q;
  for (std::size_t i0 = 0; i0 < s.size(); ++i0) {
    if (is_frontier[i0] != 1) continue;
    FrontierCluster c;
    is_frontier[i0] = 2;
    q.push_back(s.unlinear(i0));
    Vec2 sum(0.0, 0.0);
    while (!q.empty()) {
      const GridIndex g = q.front();
      q.pop_front();
      c.cells.push_back(g);
      sum += s.center(g);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const GridIndex n{g.ix + dx, g.iy + dy};
          if (!s.contains(n) || is_frontier[s.linear(n)] != 1) continue;
          is_frontier[s.linear(n)] = 2;
          q.push_back(n);
        }
      }
    }
    c.centroid = sum / static_cast<double>(c.cells.size());
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<double> explored_path_lengths(const MapView& map, const Vec2& from, double inflation_radius,
                                          double obstacle_threshold) {
  const GridSpec& s = map.spec;
  std::vector<double> dist(s.size(), std::numeric_limits<double>::infinity());
  if (!s.contains(s.cell_of(from))) return dist;
  const auto offsets = detail::inflation_offsets(inflation_radius, s.cell);
  std::vector<std::int8_t> ok(s.size(), -1);
  auto passable = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= s.width || y >= s.height) return false;
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(x);
    if (ok[i] < 0) {
      bool good = map.is_explored(i);
      for (const auto& [dx, dy] : offsets) {
        if (!good) break;
        const int a = x + dx, b = y + dy;
        if (a >= 0 && b >= 0 && a < s.width && b < s.height && detail::map_obstacle(map, a, b, obstacle_threshold))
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

std::optional<FrontierChoice> choose_frontier(const std::vector<FrontierCluster>& clusters,
                                              const Pose2& pose, const MapView& map,
                                              const FrontierChoiceOptions& options) {
  if (clusters.empty()) return std::nullopt;
  const GridSpec& s = map.spec;
  const Vec2 pos = pose.position();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist;
  if (options.metric == FrontierMetric::kPathCost && s.contains(s.cell_of(pos))) {
    dist = explored_path_lengths(map, pos, options.inflation_radius, options.obstacle_threshold);
  }
  auto evaluate = [&](bool use_path, int min_size) {
    std::optional<FrontierChoice> best;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
      const FrontierCluster& c = clusters[k];
      if (static_cast<int>(c.size()) < min_size) continue;
      double cost = kInf;
      GridIndex at{};
      for (const GridIndex& g : c.cells) {
        const double d = use_path ? (s.contains(g) ? dist[s.linear(g)] : kInf) : (s.center(g) - pos).norm();
        if (d < cost) {
          cost = d;
          at = g;
        }
      }
      if (!std::isfinite(cost)) continue;
      const double score =
          cost - options.size_bonus * static_cast<double>(std::min<std::size_t>(c.size(), static_cast<std::size_t>(options.size_cap)));
      if (!best || score < best->score) best = FrontierChoice{k, s.center(at), cost, score};
    }
    return best;
  };
  if (!dist.empty()) {
    if (auto b = evaluate(true, options.min_size)) return b;
    if (auto b = evaluate(true, 0)) return b;
  }
  if (auto b = evaluate(false, options.min_size)) return b;
  if (auto b = evaluate(false, 0)) return b;
  return std::nullopt;
}

bool near_frontier(const MapView& map, const Vec2& p) {
  const GridSpec& s = map.spec;
  const GridIndex g = s.cell_of(p);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const GridIndex c{g.ix + dx, g.iy + dy};
      if (!s.contains(c)) continue;
      const std::size_t i = s.linear(c);
      if (!map.is_explored(i) || map.obstacle[i] > 0.5f) continue;
      const GridIndex n[4] = {{c.ix + 1, c.iy}, {c.ix - 1, c.iy}, {c.ix, c.iy + 1}, {c.ix, c.iy - 1}};
      for (const GridIndex& k : n)
        if (s.contains(k) && !map.is_explored(s.linear(k))) return true;
    }
  }
  return false;
}

}  // namespace wdt
