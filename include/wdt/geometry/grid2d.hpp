#pragma once
/// A 2D grid of cells over the horizontal plane: cell (ix, iy) covers
/// [origin.x + ix*cell, origin.x + (ix+1)*cell) x [origin.y + iy*cell, ...). Row-major, iy outer.
#include <cassert>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "wdt/geometry/types.hpp"

namespace wdt {

struct GridIndex {
  int ix = 0, iy = 0;
  bool operator==(const GridIndex&) const = default;
};

/// Geometry of a grid, without data.
struct GridSpec {
  Vec2 origin{0.0, 0.0};  ///< world position of the lower-left corner of cell (0, 0), m
  double cell = 0.25;     ///< cell size, m
  int width = 0;          ///< cells along x
  int height = 0;         ///< cells along y

  std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool contains(GridIndex g) const { return g.ix >= 0 && g.iy >= 0 && g.ix < width && g.iy < height; }
  std::size_t linear(GridIndex g) const {
    assert(contains(g));
    return static_cast<std::size_t>(g.iy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(g.ix);
  }
  GridIndex unlinear(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width)), static_cast<int>(i / static_cast<std::size_t>(width))};
  }
  /// Cell containing a world point (may be outside the grid; check contains()).
  GridIndex cell_of(const Vec2& p) const {
    return {static_cast<int>(std::floor((p.x() - origin.x()) / cell)),
            static_cast<int>(std::floor((p.y() - origin.y()) / cell))};
  }
  /// World position of a cell's centre.
  Vec2 center(GridIndex g) const {
    return {origin.x() + (g.ix + 0.5) * cell, origin.y() + (g.iy + 0.5) * cell};
  }
  bool operator==(const GridSpec&) const = default;
};

/// A grid with one value of type T per cell.
template <typename T>
class Grid2D {
 public:
  Grid2D() = default;
  Grid2D(const GridSpec& spec, T fill = T{}) : spec_(spec), data_(spec.size(), fill) {}
  const GridSpec& spec() const { return spec_; }
  int width() const { return spec_.width; }
  int height() const { return spec_.height; }
  bool contains(GridIndex g) const { return spec_.contains(g); }
  T& operator()(GridIndex g) { return data_[spec_.linear(g)]; }
  const T& operator()(GridIndex g) const { return data_[spec_.linear(g)]; }
  T& at(int ix, int iy) { return (*this)(GridIndex{ix, iy}); }
  const T& at(int ix, int iy) const { return (*this)(GridIndex{ix, iy}); }
  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }

 private:
  GridSpec spec_;
  std::vector<T> data_;
};

}  // namespace wdt
