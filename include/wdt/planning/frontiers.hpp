#pragma once
/// Frontier detection and choice on the robot's map (docs/planning.md "Frontiers").
#include <optional>
#include <vector>

#include "wdt/planning/map_view.hpp"

namespace wdt {

/// 8-connected group of frontier cells: explored, not obstacle (prob <= threshold), 4-adjacent to an
/// unexplored cell inside the map.
struct FrontierCluster {
  std::vector<GridIndex> cells;  ///< in discovery order
  Vec2 centroid{0.0, 0.0};       ///< mean of the cells' centres, odometry frame, m
  std::size_t size() const { return cells.size(); }
};

/// All frontier clusters of the map, ordered by their first cell in row-major order.
std::vector<FrontierCluster> frontiers(const MapView& map, double obstacle_threshold = 0.5);

/// True while some cell within one cell of p is still a frontier cell (explored, free, 4-adjacent
/// to an unexplored cell): an exploration goal there is worth walking on to.
bool near_frontier(const MapView& map, const Vec2& p);

enum class FrontierMetric : std::uint8_t {
  kPathCost = 0,   ///< Dijkstra distance through explored, non-inflated cells
  kEuclidean = 1,  ///< straight-line distance
};

struct FrontierChoiceOptions {
  FrontierMetric metric = FrontierMetric::kPathCost;
  double size_bonus = 0.1;   ///< m subtracted from the cost per cell of the cluster ...
  int size_cap = 20;         ///< ... counting at most this many cells
  int min_size = 3;          ///< smaller clusters are used only when no larger one qualifies
  double obstacle_threshold = 0.5;
  double inflation_radius = 0.15;  ///< m, as LocalPlannerOptions
};

struct FrontierChoice {
  std::size_t cluster = 0;  ///< index into the clusters passed in
  Vec2 target{0.0, 0.0};    ///< the cluster cell nearest the robot by the metric (its centre)
  double cost = 0.0;        ///< m, metric distance from the robot to target
  double score = 0.0;       ///< cost - size_bonus * min(size, size_cap); the minimum wins
};

/// Picks the frontier to explore next from the robot's estimated pose (odometry frame). With
/// kPathCost, clusters no explored path reaches are skipped; if none is reachable the choice falls
/// back to kEuclidean. nullopt when there are no clusters.
/// Dijkstra path lengths (m) from from's cell through explored cells clear of obstacles inflated by
/// inflation_radius, 8-connected without corner cutting (the path metric of the frontier and
/// global-goal choices); +inf where unreachable, everywhere if from is off the map.
std::vector<double> explored_path_lengths(const MapView& map, const Vec2& from, double inflation_radius,
                                          double obstacle_threshold);

std::optional<FrontierChoice> choose_frontier(const std::vector<FrontierCluster>& clusters,
                                              const Pose2& pose, const MapView& map,
                                              const FrontierChoiceOptions& options = {});

}  // namespace wdt
