#pragma once
// A hand-made robot map (2 x W x H buffer as OccupancyMap::project writes) for planner tests.
#include <string>
#include <vector>

#include "wdt/planning/map_view.hpp"

namespace wdt::test {

// rows[0] is the top row. '.' explored free (p = 0.2), '#' explored obstacle (p = 0.9),
// '?' unexplored. Cell 0.25 m, origin (0, 0).
struct RobotMap {
  GridSpec spec;
  std::vector<float> data;
  explicit RobotMap(const std::vector<std::string>& rows) {
    spec.cell = 0.25;
    spec.height = static_cast<int>(rows.size());
    spec.width = static_cast<int>(rows.front().size());
    data.assign(2 * spec.size(), 0.0f);
    for (int iy = 0; iy < spec.height; ++iy) {
      for (int ix = 0; ix < spec.width; ++ix) {
        const char c = rows[static_cast<std::size_t>(spec.height - 1 - iy)][static_cast<std::size_t>(ix)];
        const std::size_t i = spec.linear({ix, iy});
        if (c == '?') continue;
        data[i] = c == '#' ? 0.9f : 0.2f;
        data[spec.size() + i] = 1.0f;
      }
    }
  }
  MapView view() const { return MapView::from_buffer(spec, data.data()); }
  bool obstacle(const Vec2& p) const {
    const GridIndex g = spec.cell_of(p);
    return !spec.contains(g) || data[spec.linear(g)] > 0.5f;
  }
};

}  // namespace wdt::test
