#include "wdt/geometry/raster.hpp"

#include <cstdlib>

namespace wdt {

std::vector<GridIndex> line_cells(GridIndex a, GridIndex b) {
  std::vector<GridIndex> out;
  int x = a.ix, y = a.iy;
  const int dx = std::abs(b.ix - a.ix), dy = -std::abs(b.iy - a.iy);
  const int sx = a.ix < b.ix ? 1 : -1, sy = a.iy < b.iy ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    out.push_back({x, y});
    if (x == b.ix && y == b.iy) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
  return out;
}

}  // namespace wdt
