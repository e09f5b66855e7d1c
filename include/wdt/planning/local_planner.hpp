#pragma once
/// The shared local planner: A* on the robot's own map from the estimated pose to a subgoal, turned
/// into one primitive action per call (docs/planning.md "Local planner").
#include <cstdint>
#include <limits>
#include <vector>

#include "wdt/planning/actions.hpp"
#include "wdt/planning/map_view.hpp"

namespace wdt {

struct LocalPlannerOptions {
  double obstacle_threshold = 0.5;   ///< explored cells with obstacle prob > this are obstacles
  double inflation_radius = 0.15;    ///< m; cells whose centre is within this of an obstacle cell
                                     ///< (as a square) are blocked too (the robot radius)
  bool unknown_traversable = true;   ///< plan through unexplored cells ...
  double unknown_cost = 2.0;         ///< ... at this cost multiplier per metre
  double goal_tolerance = 0.25;      ///< m; "reached" when the position is this close
  double lookahead = 1.0;            ///< m; farthest path point steered at (line of sight)
  int max_collisions = 6;            ///< collisions per subgoal before "blocked"
  /// m; a subgoal whose cell is blocked (obstacle or inflated) is moved to the nearest free cell
  /// within this radius (nearest to the subgoal, then to the robot); 0: such a subgoal is blocked.
  double goal_snap_radius = 0.0;
  /// Calls between forced A* re-plans. In between, the last path is reused while the subgoal is the
  /// same, the robot's cell is on it and none of its remaining cells has become blocked; 1 re-plans
  /// on every call.
  int replan_every = 1;
  /// m; > 0: a heading error is left uncorrected while going straight on still passes within
  /// this of the waypoint (each correction is a whole turn action; heading noise crosses the
  /// half-turn band every few steps). 0: correct whenever the error exceeds the band.
  double miss_tolerance = 0.0;
};

enum class PlannerStatus : std::uint8_t {
  kAct = 0,      ///< take `action`
  kReached = 1,  ///< within goal_tolerance of the subgoal
  kBlocked = 2,  ///< no path on the map, or too many collisions for this subgoal
};

struct PlannerDecision {
  PlannerStatus status = PlannerStatus::kBlocked;
  Action action = Action::kForward;  ///< meaningful when status == kAct
  double path_length = 0.0;          ///< m, of the A* path (0 unless kAct)
};

/// One per robot (holds the collision overlay of the episode); not thread-safe, cheap to copy.
class LocalPlanner {
 public:
  explicit LocalPlanner(const LocalPlannerOptions& options = {});
  /// New episode: forgets the collision overlay and counters.
  void reset();

  /// Plans from the estimated pose to the subgoal (both odometry frame, m) on the map and returns
  /// the next action: turn toward the next waypoint while the heading error exceeds half a turn
  /// step (steps.turn / 2; a full step to reverse the previous turn), else forward. steps: the
  /// robot's action sizes (SimConfig::steps). Re-plans as options.replan_every says.
  PlannerDecision next_action(const Pose2& pose, const MapView& map, const Vec2& subgoal, const ActionSteps& steps);

  /// The robot's forward from `pose` failed (collision flag): marks the first map cell ahead of
  /// it as an obstacle in the planner's overlay (kept until reset()) and counts the failure;
  /// the next next_action() turns rather than drives into it. Uses the spec of the last
  /// next_action() call; ignored before the first.
  void report_collision(const Pose2& pose);

  /// Binds the planner to the map's geometry (a new spec clears the collision overlay);
  /// next_action() does it too. Call before the cell tests below.
  void bind(const MapView& map);
  /// The cell is an obstacle for the planner: explored with obstacle probability above
  /// obstacle_threshold, or in the collision overlay. c must lie on the bound map.
  bool obstacle_cell(const MapView& map, GridIndex c) const { return hard_obstacle(map, c.ix, c.iy); }
  /// The cell is not traversable for the planner: an obstacle cell within inflation_radius (the
  /// cell itself included), or unexplored while unknown_traversable is off. c on the bound map.
  bool blocked_cell(const MapView& map, GridIndex c) const { return blocked(map, c.ix, c.iy); }

  /// Length (m, along the cells) of the A* path from `from` to `to` on the map, +inf where there
  /// is none or where it is longer than max_length (the search stops once no path that short
  /// can remain). Runs a fresh search; the next next_action() walks that path when it is the next
  /// call and plans from the same cell to the same goal (the search it would run), else re-plans.
  double path_length(const MapView& map, const Vec2& from, const Vec2& to,
                     double max_length = std::numeric_limits<double>::infinity());
  /// Cells of the last A* path, start first (a reused path keeps its original start).
  const std::vector<GridIndex>& path() const { return path_; }
  /// A* searches run since construction (for profiling and tests).
  std::int64_t plans() const { return plans_; }
  /// The subgoal actually planned to by the last next_action (after snapping), odometry frame.
  const Vec2& planned_goal() const { return planned_goal_; }
  const LocalPlannerOptions& options() const { return options_; }

 private:
  bool blocked(const MapView& map, int ix, int iy) const;
  bool hard_obstacle(const MapView& map, int ix, int iy) const;
  /// A* from start to goal into path_; false where there is none of cost (in cells, unknown cells
  /// at unknown_cost) at most max_cost.
  bool plan(const MapView& map, GridIndex start, GridIndex goal,
            float max_cost = std::numeric_limits<float>::infinity());
  bool line_free(const MapView& map, const Vec2& a, const Vec2& b, GridIndex start) const;
  bool snap_goal(const MapView& map, const Vec2& pos, Vec2& goal) const;
  bool reuse_path(const MapView& map, GridIndex start, GridIndex goal);

  LocalPlannerOptions options_;
  GridSpec spec_;
  std::vector<std::uint8_t> overlay_;
  std::vector<std::pair<int, int>> inflate_offsets_;
  int collisions_ = 0;
  bool collision_pending_ = false;
  bool have_subgoal_ = false;
  Vec2 last_subgoal_{0.0, 0.0};
  std::vector<GridIndex> path_;
  std::size_t path_at_ = 0;        ///< index of the robot's cell in path_ at the last call
  int since_plan_ = 0;             ///< calls since the last A* search
  int last_turn_ = 0;              ///< +1 the last action was kLeft, -1 kRight, 0 forward
  std::int64_t plans_ = 0;
  bool probed_ = false;            ///< path_ is path_length()'s search, not yet walked
  Vec2 planned_goal_{0.0, 0.0};
  // A* scratch, reused between calls.
  std::vector<float> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> passable_;  ///< a cell's traversability this search, valid where stamp_ = gen_
  std::vector<std::uint32_t> memo_stamp_;
  std::vector<std::pair<float, std::uint32_t>> open_;  ///< the A* heap (f, cell)
  std::uint32_t gen_ = 0;
};

}  // namespace wdt
