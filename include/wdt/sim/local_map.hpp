#pragma once
/// The policy's view of the robot's own map (observation group local_map, layout and geometry in
/// wdt/sim/observation.hpp): an egocentric crop of the projected OctoMap map around the pose
/// estimate, rotated to the estimated heading. Only what the robot built: its map, in its odometry
/// frame, read at its estimated pose. The vector environment and the learned navigator both call it.
#include <optional>

#include "wdt/geometry/types.hpp"
#include "wdt/mapping/occupancy_map.hpp"
#include "wdt/planning/map_view.hpp"

namespace wdt {

/// Writes the kLocalMapFeatures floats of local_map into out. Each crop cell takes the map cell
/// under its centre (nearest neighbour, no interpolation: a crop cell reads exactly one map cell):
/// occupied = explored and obstacle probability > 0.5 (the local planner's threshold), free =
/// explored and <= 0.5; crop cells off the map, and every cell when map is null (mapping off),
/// read 0 in both channels (unknown).
void write_local_map(const MapView* map, const Pose2& estimated_pose, float* out);

/// The view of a world's projected map (World::occupancy_map, World::map_data); nullopt when
/// mapping is off (map null).
inline std::optional<MapView> projected_map_view(const OccupancyMap* map, const float* data) {
  if (map == nullptr || data == nullptr) return std::nullopt;
  return MapView::from_buffer(map->spec(), data);
}

}  // namespace wdt
