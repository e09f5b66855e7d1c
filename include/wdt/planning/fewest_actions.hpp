#pragma once
/// Fewest primitive actions from a start pose to the goal disk on the true floor grid: the
/// denominator of NPL (docs/metrics.md). The exact definition and its approximation are in
/// docs/planning.md "Fewest actions".
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "wdt/geometry/grid2d.hpp"
#include "wdt/planning/actions.hpp"
#include "wdt/scene/floor_grid.hpp"

namespace wdt {

struct FewestActionsOptions {
  double goal_radius = 0.5;        ///< m; success = position within this of the target
  /// m; states whose positions share a square of this size (and a heading) are merged: the
  /// search's one approximation. 0.05 m gave the same counts as 0.03 and 0.02 m on the test
  /// floors at 1/6 of the time (docs/planning.md).
  double position_quantum = 0.05;
  std::size_t max_states = 30'000'000;  ///< safety bound on stored states (about 32 B each)
  /// Optional path-length estimate to the target per floor cell (m; e.g. TaskGeometry's geodesic,
  /// octile through cell centres). The heuristic then also takes (hint / 1.0824 - one cell
  /// diagonal - goal_radius) / forward, which stops the Euclidean flood of every room a detour
  /// passes (a 1.8 M-state search takes a few thousand). The hint can overestimate where the
  /// cell path must staircase, so the count may then exceed the optimum by a few actions: for
  /// re-planning (the oracle), never for the NPL denominator. Not part of the cache key.
  const Grid2D<float>* distance_hint = nullptr;
  /// Weighted A*: the heuristic times this (>= 1). Above 1 the count can exceed the optimum (by
  /// this factor at worst) and the search visits far fewer states; 1 for the NPL denominator.
  double heuristic_weight = 1.0;
};

/// A shortest action sequence. Every forward in it satisfies grid.segment_free(from, to) and its
/// last pose (or the start, for count 0) lies within goal_radius of the target.
struct FewestActionsResult {
  int count = 0;                 ///< number of primitive actions, turns included
  std::vector<Action> actions;   ///< count actions, in order
  std::size_t states = 0;        ///< states stored by the search (for reports)
};

/// Fewest F/L/R actions from start to any pose within goal_radius of target (world frame, m),
/// with the robot's exact kinematics (apply_action with `steps`, the simulator's
/// SimConfig::steps) and grid.segment_free as the motion rule. A* over (position quantised to
/// position_quantum, heading index 0..steps.heading_count()-1) with unit costs, the consistent
/// heuristic ceil((|p - target| - goal_radius) / steps.forward) and the goal test on expansion,
/// so the count equals BFS's on the same quantised state graph. nullopt when no pose within
/// goal_radius of the target is reachable. Throws Error if the search exceeds max_states or the
/// options or steps are invalid. Thread-safe (no shared state).
std::optional<FewestActionsResult> fewest_actions(const FloorGrid& grid, const Pose2& start,
                                                  const Vec2& target, const ActionSteps& steps,
                                                  const FewestActionsOptions& options = {});

/// Replays actions from start on the grid: true iff every forward is segment_free and the final
/// position is within goal_radius of target. Used to validate cached results and in tests.
bool replay_reaches(const FloorGrid& grid, const Pose2& start, const Vec2& target,
                    const std::vector<Action>& actions, const ActionSteps& steps, double goal_radius);

/// Cache key: xxHash64 of the grid (spec, options, cells), start, target, steps and the options.
std::uint64_t fewest_actions_key(const FloorGrid& grid, const Pose2& start, const Vec2& target,
                                 const ActionSteps& steps, const FewestActionsOptions& options);

/// Memoises fewest_actions in memory and, when given a folder, on disk (one small text file per
/// key, written atomically, ending in a checksum over the record). A file that does not parse,
/// fails its checksum, names another key or whose actions do not replay on the true grid to
/// within goal_radius of the target is recomputed with a warning and rewritten. A folder that
/// cannot be written gives one warning and memory-only caching. Thread-safe.
class FewestActionsCache {
 public:
  /// dir empty: memory only. The folder is created on first write.
  explicit FewestActionsCache(std::filesystem::path dir = {});
  std::optional<FewestActionsResult> get(const FloorGrid& grid, const Pose2& start,
                                         const Vec2& target, const ActionSteps& steps,
                                         const FewestActionsOptions& options = {});
  std::size_t hits() const;       ///< answers from memory or disk
  std::size_t computed() const;   ///< answers that ran the search

 private:
  std::filesystem::path dir_;
  mutable std::mutex mutex_;
  std::unordered_map<std::uint64_t, std::optional<FewestActionsResult>> memory_;
  std::size_t hits_ = 0, computed_ = 0;
  std::atomic<bool> write_warned_{false};
};

}  // namespace wdt
