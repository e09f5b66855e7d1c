#pragma once
/// The decision step's execution layer (docs/simulator.md "Decision step"): a heading relative to
/// the robot's estimated heading becomes a subgoal on the robot's own map and is walked to by
/// primitive actions. World::step_heading runs it, so the vector environment (training) and every
/// navigator that issues headings (the benchmark's learned ones) execute decisions with one code.
///
/// With a map, the layer never drives into what the map holds as occupied: the subgoal is moved
/// back along the heading to the farthest point whose straight line from the robot crosses only
/// cells free for the local planner, and a heading with less than one forward step of free line is
/// reported as blocked and answered by the minimal action (one turn toward the heading). Without a
/// map (mapping off) the walk is the plain straight line that stops at the first collision.
#include <functional>

#include "wdt/planning/bump_memory.hpp"
#include "wdt/planning/local_planner.hpp"
#include "wdt/sim/config.hpp"

namespace wdt {

/// Where a heading leads on the robot's map (odometry frame).
struct SubgoalChoice {
  Vec2 subgoal{0.0, 0.0};   ///< along the heading, `distance` from the estimated position
  double distance = 0.0;    ///< m, <= SimConfig::subgoal_distance
  bool shortened = false;   ///< an occupied cell on the line moved the subgoal closer
  bool blocked = false;     ///< less than steps.forward of free line along the heading
  bool around = false;      ///< the subgoal lies beyond an obstacle on the line (subgoal_detour_ratio):
                            ///< the planner's walk goes round it
  bool lax = false;         ///< chosen (and walked) without the inflation (subgoal_lax_retry)
};

/// What the robot reports after one primitive action.
struct PrimitiveFeedback {
  Pose2 estimate;           ///< its pose estimate after the action, odometry frame
  bool collided = false;    ///< the forward was blocked (bumper)
  bool done = false;        ///< the episode ended (success or horizon)
};

/// What one decision step did.
struct DecisionOutcome {
  int primitives = 0;       ///< primitive actions taken (>= 1)
  bool collided = false;    ///< any forward of the step was blocked
  bool blocked = false;     ///< the heading was blocked on the map: only the minimal action ran
  SubgoalChoice choice;     ///< the subgoal walked to (mapping off: the unshortened one)
};

/// One per robot (holds the local planner and its per-episode collision overlay); not thread-safe.
class DecisionExecutor {
 public:
  /// Primitive action runner: applies the action to the robot and reports back.
  using PrimitiveFn = std::function<PrimitiveFeedback(Action)>;

  /// Uses config.steps, subgoal_distance and decision_max_primitives.
  explicit DecisionExecutor(const SimConfig& config, const LocalPlannerOptions& planner = {});
  /// New episode: forgets the planner's collision overlay and the bumps.
  void reset();

  /// The subgoal of a heading relative to estimate.phi on the map: the farthest point (at most
  /// subgoal_distance) along it whose straight line from the robot stays on cells free for the
  /// planner. The robot's own cell and the inflated cells around it are crossed (it may stand in
  /// an obstacle's inflation after a bump) until the line first reaches a free cell; an obstacle
  /// cell, an inflated cell after that, or the map's edge ends the line. With
  /// SimConfig::subgoal_detour_ratio r > 0, a line ended by an obstacle keeps its subgoal at the
  /// farthest free point beyond it (at most subgoal_distance) when the planner's path there is at
  /// most r * subgoal_distance: the heading is walked round the obstacle instead of stopping at it.
  /// With SimConfig::subgoal_lax_retry, a heading blocked so is chosen again by the planner
  /// without the inflation (SubgoalChoice::lax).
  SubgoalChoice choose_subgoal(const Pose2& estimate, const MapView& map, double relative_heading);

  /// One decision step from `estimate`. map: the robot's map, updated in place by `primitive`
  /// (null: mapping off). With a map: the planner's A* walk to choose_subgoal's subgoal, then,
  /// if it took no action, a straight walk that refuses any forward whose segment crosses an
  /// obstacle cell, then, if still nothing ran (blocked), one turn toward the heading (left for 0
  /// and pi). Neither walk repeats a forward that bumped from the same spot (bumps_). Stops at reached, success/horizon (feedback.done) or decision_max_primitives.
  DecisionOutcome execute(const Pose2& estimate, const MapView* map, double relative_heading,
                          const PrimitiveFn& primitive);

  const LocalPlanner& planner() const { return planner_; }

  /// The inflation of the lax retry's planner (m): below half a cell, so it inflates no cell.
  static constexpr double kLaxInflation = 0.1;

 private:
  /// choose_subgoal's line on one planner's map, with the way round up to detour_ratio (0: none).
  SubgoalChoice choose_on(LocalPlanner& planner, const Pose2& estimate, const MapView& map,
                          double relative_heading, double detour_ratio);
  void walk_straight(Pose2 estimate, const MapView* map, DecisionOutcome& out, const PrimitiveFn& primitive,
                     bool& done);
  bool forward_free(const Pose2& estimate, const MapView& map) const;

  /// Takes the forward unless a bump from the same spot forbids it (see bumps_).
  bool forward_allowed(const Pose2& estimate);

  ActionSteps steps_;
  double subgoal_distance_;
  double detour_ratio_;
  int max_primitives_;
  LocalPlanner planner_;
  bool lax_retry_;
  LocalPlanner lax_planner_;  ///< planner_'s options without the inflation (subgoal_lax_retry)
  /// Forwards that bumped, by estimated pose: a forward from the same spot within 30 deg of one is
  /// not taken again. The overlay cell the planner marks can miss what the robot hit (the odometry
  /// estimate drifts by tens of cm; a corner the line only clips), and a policy that keeps its
  /// heading then bumped hundreds of times in one spot.
  BumpMemory bumps_;
};

}  // namespace wdt
