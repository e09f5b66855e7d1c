#pragma once
// Shared cell tests on the robot's map for the local planner and the frontier choice.
#include <cmath>
#include <utility>
#include <vector>

#include "wdt/planning/map_view.hpp"

namespace wdt::detail {

// Offsets (dx, dy) of the cells whose square lies within radius of a cell's centre: a cell is
// inflated when any of them is an obstacle.
inline std::vector<std::pair<int, int>> inflation_offsets(double radius, double cell) {
  std::vector<std::pair<int, int>> out;
  const int r = static_cast<int>(std::ceil(radius / cell)) + 1;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const double ex = std::max(0.0, std::abs(dx) - 0.5), ey = std::max(0.0, std::abs(dy) - 0.5);
      if (cell * std::hypot(ex, ey) <= radius + 1e-12) out.emplace_back(dx, dy);
    }
  }
  return out;
}

inline bool map_obstacle(const MapView& m, int ix, int iy, double threshold) {
  const std::size_t i = static_cast<std::size_t>(iy) * static_cast<std::size_t>(m.spec.width) +
                        static_cast<std::size_t>(ix);
  return m.is_explored(i) && m.obstacle[i] > threshold;
}

}  // namespace wdt::detail
