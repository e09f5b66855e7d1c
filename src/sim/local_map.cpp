#include "wdt/sim/local_map.hpp"

#include <algorithm>
#include <cmath>

#include "wdt/sim/observation.hpp"

namespace wdt {

void write_local_map(const MapView* map, const Pose2& estimated_pose, float* out) {
  constexpr int s = kLocalMapCells;
  float* occupied = out + obs::kLocalOccupied;
  float* free = out + obs::kLocalFree;
  std::fill(out, out + kLocalMapFeatures, 0.0f);
  if (map == nullptr) return;
  const double c = std::cos(estimated_pose.phi), sn = std::sin(estimated_pose.phi);
  const double half = 0.5 * s - 0.5;
  for (int i = 0; i < s; ++i) {
    const double ahead = (half - i) * kLocalMapCell;
    for (int j = 0; j < s; ++j) {
      const double left = (half - j) * kLocalMapCell;
      const Vec2 p(estimated_pose.x + c * ahead - sn * left, estimated_pose.y + sn * ahead + c * left);
      const GridIndex g = map->spec.cell_of(p);
      if (!map->spec.contains(g)) continue;
      const std::size_t k = map->spec.linear(g);
      if (!map->is_explored(k)) continue;
      const bool obstacle = map->obstacle[k] > 0.5f;
      occupied[i * s + j] = obstacle ? 1.0f : 0.0f;
      free[i * s + j] = obstacle ? 0.0f : 1.0f;
    }
  }
}

}  // namespace wdt
