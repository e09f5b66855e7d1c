#pragma once
/// Active Neural SLAM's global goal on the robot's map (docs/planning.md "Global goal"): among the
/// frontier clusters, the one whose nearest reachable cell promises the most new area per metre
/// of path. The new area is the unexplored area a sensor of range `view_range` would see from
/// that cell (rays stopped by known obstacles); the cost is the Dijkstra path length through
/// explored, non-inflated cells plus a fixed overhead (turning on the spot, re-planning).
#include <cstdint>
#include <optional>
#include <vector>

#include "wdt/planning/frontiers.hpp"

namespace wdt {

struct GlobalGoalOptions {
  double view_range = 3.2;          ///< m, the depth fan's range: what arriving there can reveal
  int view_rays = 72;               ///< rays of the visibility fan (5 deg apart)
  double cost_overhead = 1.0;       ///< m added to every path length (a goal next to the robot
                                    ///< is not free: it still needs turns and a new plan)
  /// m added per rad between the robot's heading and the bearing to the goal (0: off). Turning
  /// costs actions as walking does: forward / turn = 0.25 m / 10 deg = 1.43 m per rad counts a
  /// turn like a step, so a goal behind the robot pays for the 18 turns that face it.
  double turn_cost = 0.0;
  int min_size = 3;                 ///< clusters smaller than this are noise unless none is larger
  double obstacle_threshold = 0.5;
  double inflation_radius = 0.15;   ///< m, as LocalPlannerOptions
};

struct GlobalGoal {
  std::size_t cluster = 0;   ///< index into the clusters passed in
  Vec2 target{0.0, 0.0};     ///< the cluster cell nearest the robot by path (its centre)
  double path_length = 0.0;  ///< m, Dijkstra distance from the robot to target
  double new_area = 0.0;     ///< m^2 of unexplored cells visible from target within view_range
  double score = 0.0;        ///< new_area / (path_length + cost_overhead + turn_cost * |turn|); the
                             ///< maximum wins
};

/// Unexplored area (m^2) visible from p on the map within `range`: cells crossed by `rays` rays
/// from p, each stopped at the first known obstacle cell or the map's edge. With `seen` (one flag
/// per map cell, e.g. what a camera has looked at), an explored cell not seen counts as well.
double visible_unknown_area(const MapView& map, const Vec2& p, double range, int rays,
                            double obstacle_threshold = 0.5, const std::vector<std::uint8_t>* seen = nullptr);

/// Every cluster's score (same order as `clusters`; unreachable or too-small clusters have
/// score -1 and path_length inf).
std::vector<GlobalGoal> score_global_goals(const std::vector<FrontierCluster>& clusters, const Pose2& pose,
                                           const MapView& map, const GlobalGoalOptions& options = {},
                                           const std::vector<std::uint8_t>* seen = nullptr);

/// The best global goal, or nullopt when no cluster is reachable through explored cells.
std::optional<GlobalGoal> choose_global_goal(const std::vector<FrontierCluster>& clusters, const Pose2& pose,
                                             const MapView& map, const GlobalGoalOptions& options = {},
                                             const std::vector<std::uint8_t>* seen = nullptr);

}  // namespace wdt
