#pragma once
// Hand-made floor grids for the planning tests and benchmarks.
#include <string>
#include <vector>

#include "wdt/scene/floor_grid.hpp"

namespace wdt::test {

// rows[0] is the top row (largest iy); '.' free, '#' obstacle, ' ' outside. Cell 0.25 m,
// origin (0, 0), so cell (ix, iy) has its centre at (0.25 ix + 0.125, 0.25 iy + 0.125).
inline FloorGrid grid_from_rows(const std::vector<std::string>& rows, double cell = 0.25) {
  GridSpec spec;
  spec.cell = cell;
  spec.height = static_cast<int>(rows.size());
  spec.width = static_cast<int>(rows.front().size());
  Grid2D<CellState> cells(spec, CellState::kOutside);
  for (int iy = 0; iy < spec.height; ++iy) {
    const std::string& row = rows[static_cast<std::size_t>(spec.height - 1 - iy)];
    for (int ix = 0; ix < spec.width && ix < static_cast<int>(row.size()); ++ix) {
      const char c = row[static_cast<std::size_t>(ix)];
      cells.at(ix, iy) = c == '.' ? CellState::kFree : (c == '#' ? CellState::kObstacle : CellState::kOutside);
    }
  }
  FloorGridOptions o;
  o.cell = cell;
  return FloorGrid(std::move(cells), o);
}

// An n x n free room surrounded by one ring of obstacle cells.
inline FloorGrid open_room(int n) {
  std::vector<std::string> rows(static_cast<std::size_t>(n + 2), std::string(static_cast<std::size_t>(n + 2), '.'));
  for (auto& r : rows) r.front() = r.back() = '#';
  rows.front() = rows.back() = std::string(static_cast<std::size_t>(n + 2), '#');
  return grid_from_rows(rows);
}

// A 96 x 96 (24 x 24 m) floor: rooms separated by walls with doors, like the generated maps.
inline FloorGrid office_floor() {
  std::vector<std::string> rows(96, std::string(96, '.'));
  auto wall_x = [&](int ix, int y0, int y1) {
    for (int y = y0; y <= y1; ++y) rows[static_cast<std::size_t>(95 - y)][static_cast<std::size_t>(ix)] = '#';
  };
  auto wall_y = [&](int iy, int x0, int x1) {
    for (int x = x0; x <= x1; ++x) rows[static_cast<std::size_t>(95 - iy)][static_cast<std::size_t>(x)] = '#';
  };
  wall_x(0, 0, 95); wall_x(95, 0, 95); wall_y(0, 0, 95); wall_y(95, 0, 95);
  // Vertical walls at x = 24, 48, 72 cells with 4-cell doors at alternating heights.
  for (int k = 1; k <= 3; ++k) {
    wall_x(24 * k, 0, 95);
    const int door = (k % 2 == 1) ? 80 : 12;
    for (int y = door; y < door + 4; ++y) rows[static_cast<std::size_t>(95 - y)][static_cast<std::size_t>(24 * k)] = '.';
  }
  // A horizontal wall in each column of rooms, door at one end.
  for (int k = 0; k < 4; ++k) {
    wall_y(48, 24 * k, 24 * k + 24);
    for (int x = 24 * k + 10; x < 24 * k + 14; ++x) rows[static_cast<std::size_t>(95 - 48)][static_cast<std::size_t>(x)] = '.';
  }
  return grid_from_rows(rows);
}

}  // namespace wdt::test
