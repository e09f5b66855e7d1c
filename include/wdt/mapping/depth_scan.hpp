#pragma once
/// One horizontal depth fan, as the simulator's depth sensor reports it.
#include <cstdint>
#include <vector>

namespace wdt {

/// A horizontal fan of range beams taken from the robot at one instant. Beam i leaves the sensor
/// at azimuth (robot heading + angles[i]); angles are relative to the robot heading, in radians,
/// counter-clockwise positive. ranges[i] is the distance to the first hit in metres; a beam that hits
/// nothing within max_range reports ranges[i] == max_range and hit[i] == 0.
struct DepthScan {
  std::vector<double> angles;       ///< rad, relative to the robot heading, CCW positive
  std::vector<double> ranges;       ///< m, in [0, max_range]
  std::vector<std::uint8_t> hit;    ///< 1 if beam i hit a surface, 0 if it saw nothing (no-hit)
  double max_range = 3.2;           ///< m, the sensor's range (docs/simulator.md)

  std::size_t size() const { return angles.size(); }
  /// Appends one beam; a no-hit beam stores max_range whatever range is passed.
  void add(double angle, double range, bool has_hit) {
    angles.push_back(angle);
    ranges.push_back(has_hit ? range : max_range);
    hit.push_back(has_hit ? 1 : 0);
  }
};

}  // namespace wdt
