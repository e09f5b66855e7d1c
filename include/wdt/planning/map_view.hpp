#pragma once
/// A read-only view of the robot's 2-channel map (the layout OccupancyMap::project writes):
/// data[c * W * H + iy * W + ix], channel 0 obstacle probability, channel 1 explored (0/1), cells
/// as spec (odometry frame). planning does not depend on mapping; this view is the contract.
#include "wdt/geometry/grid2d.hpp"

namespace wdt {

struct MapView {
  GridSpec spec;                    ///< geometry of the map, odometry frame
  const float* obstacle = nullptr;  ///< W*H obstacle probabilities; not owned
  const float* explored = nullptr;  ///< W*H explored flags (>= 0.5 means explored); not owned

  /// View over a 2 x W x H buffer (not owned; must outlive the view).
  static MapView from_buffer(const GridSpec& spec, const float* data) {
    return {spec, data, data + spec.size()};
  }
  bool is_explored(std::size_t i) const { return explored[i] >= 0.5f; }
};

}  // namespace wdt
