#include "wdt/sim/decision_executor.hpp"

#include <cmath>

namespace wdt {

namespace {
// The lax retry's planner: no inflated cells, and only cells the robot has seen free (walking
// that close to a known wall is safe only where the map has seen the way).
LocalPlannerOptions lax_options(LocalPlannerOptions o, double radius) {
  o.inflation_radius = radius;
  o.unknown_traversable = false;
  return o;
}
}  // namespace

DecisionExecutor::DecisionExecutor(const SimConfig& config, const LocalPlannerOptions& planner)
    : steps_(config.steps),
      subgoal_distance_(config.subgoal_distance),
      detour_ratio_(config.subgoal_detour_ratio),
      max_primitives_(config.decision_max_primitives),
      planner_(planner),
      lax_retry_(config.subgoal_lax_retry),
      lax_planner_(lax_options(planner, kLaxInflation)),
      bumps_(BumpMemory::for_steps(config.steps)) {}

void DecisionExecutor::reset() {
  planner_.reset();
  lax_planner_.reset();
  bumps_.clear();
}

bool DecisionExecutor::forward_allowed(const Pose2& estimate) {
  bumps_.forget_far_from(estimate);
  return !bumps_.blocks(estimate);
}

SubgoalChoice DecisionExecutor::choose_subgoal(const Pose2& estimate, const MapView& map, double relative_heading) {
  SubgoalChoice out = choose_on(planner_, estimate, map, relative_heading, detour_ratio_);
  if (out.blocked && lax_retry_) {
    // Only a line that passes straight, its full length on cells seen free: one that ends at an
    // obstacle would only bring the robot into its inflation, up against a wall, and a way round
    // on the lax map hugs the obstacle (so none is searched).
    SubgoalChoice lax = choose_on(lax_planner_, estimate, map, relative_heading, /*detour_ratio=*/0.0);
    if (!lax.blocked && !lax.shortened) {
      lax.lax = true;
      out = lax;
    }
  }
  return out;
}

SubgoalChoice DecisionExecutor::choose_on(LocalPlanner& planner, const Pose2& estimate, const MapView& map,
                                          double relative_heading, double detour_ratio) {
  planner.bind(map);
  const GridSpec& spec = map.spec;
  const Vec2 pos = estimate.position();
  const double a = estimate.phi + relative_heading;
  const Vec2 dir(std::cos(a), std::sin(a));
  const GridIndex own = spec.cell_of(pos);
  // Samples a quarter cell apart, so the line cannot hop over a cell.
  const double step = 0.25 * spec.cell;
  const int n = std::max(1, static_cast<int>(std::ceil(subgoal_distance_ / step)));
  double free = 0.0;
  bool left_start_zone = false;
  int stopped_at = 0;  // the sample an obstacle ended the line at (0: none, or the map's edge)
  for (int i = 1; i <= n; ++i) {
    const double t = std::min(subgoal_distance_, i * step);
    const GridIndex c = spec.cell_of(Vec2(pos + t * dir));
    if (!spec.contains(c)) break;
    if (c != own && planner.obstacle_cell(map, c)) {
      stopped_at = i;
      break;
    }
    if (planner.blocked_cell(map, c)) {
      if (left_start_zone) {
        stopped_at = i;
        break;
      }
      continue;  // still in the inflation the robot stands in: crossing it is leaving it
    }
    left_start_zone = true;
    free = t;
  }
  SubgoalChoice out;
  out.blocked = free < steps_.forward - 1e-9;
  out.distance = out.blocked ? 0.0 : free;
  out.shortened = out.distance < subgoal_distance_ - 1e-9;
  out.subgoal = pos + out.distance * dir;
  if (detour_ratio > 0.0 && stopped_at > 0) {
    // Beyond the obstacle: the farthest sample that lies on the map and is free for the planner.
    for (int i = n; i > stopped_at; --i) {
      const double t = std::min(subgoal_distance_, i * step);
      const Vec2 p = pos + t * dir;
      const GridIndex c = spec.cell_of(p);
      if (!spec.contains(c) || planner.blocked_cell(map, c)) continue;
      // Round the obstacle only where that is a short walk (not through the next door).
      const double bound = detour_ratio * subgoal_distance_;
      if (planner.path_length(map, pos, p, bound) <= bound) {
        out.subgoal = p;
        out.distance = t;
        out.blocked = out.shortened = false;
        out.around = true;
      }
      break;
    }
  }
  return out;
}

bool DecisionExecutor::forward_free(const Pose2& estimate, const MapView& map) const {
  const GridSpec& spec = map.spec;
  const Vec2 pos = estimate.position();
  const Vec2 dir(std::cos(estimate.phi), std::sin(estimate.phi));
  const GridIndex own = spec.cell_of(pos);
  const double step = 0.25 * spec.cell;
  const int n = std::max(1, static_cast<int>(std::ceil(steps_.forward / step)));
  for (int i = 1; i <= n; ++i) {
    const GridIndex c = spec.cell_of(Vec2(pos + std::min(steps_.forward, i * step) * dir));
    if (c != own && spec.contains(c) && planner_.obstacle_cell(map, c)) return false;
  }
  return true;
}

void DecisionExecutor::walk_straight(Pose2 estimate, const MapView* map, DecisionOutcome& out,
                                     const PrimitiveFn& primitive, bool& done) {
  const Vec2 goal = out.choice.subgoal;
  while (out.primitives < max_primitives_ && !done) {
    const Vec2 d = goal - estimate.position();
    if (d.norm() <= 0.5 * steps_.forward) break;  // reached
    const double diff = angle_diff(azimuth(d), estimate.phi);
    Action act = Action::kForward;
    if (std::abs(diff) > 0.5 * steps_.turn) act = diff > 0 ? Action::kLeft : Action::kRight;
    if (act == Action::kForward && map != nullptr && !forward_free(estimate, *map)) break;  // known obstacle
    if (act == Action::kForward && map != nullptr && !forward_allowed(estimate)) break;    // bumped here
    const Pose2 before = estimate;
    const PrimitiveFeedback fb = primitive(act);
    ++out.primitives;
    estimate = fb.estimate;
    done = fb.done;
    if (fb.collided) {
      out.collided = true;
      if (map != nullptr) bumps_.add(before);
      break;  // blocked
    }
  }
}

DecisionOutcome DecisionExecutor::execute(const Pose2& estimate, const MapView* map, double relative_heading,
                                          const PrimitiveFn& primitive) {
  DecisionOutcome out;
  bool done = false;
  if (map == nullptr) {
    const double a = estimate.phi + relative_heading;
    out.choice.distance = subgoal_distance_;
    out.choice.subgoal = estimate.position() + subgoal_distance_ * Vec2(std::cos(a), std::sin(a));
    walk_straight(estimate, nullptr, out, primitive, done);
  } else {
    out.choice = choose_subgoal(estimate, *map, relative_heading);
    if (!out.choice.blocked) {
      LocalPlanner& walker = out.choice.lax ? lax_planner_ : planner_;
      Pose2 est = estimate;
      while (out.primitives < max_primitives_ && !done) {
        const PlannerDecision dec = walker.next_action(est, *map, out.choice.subgoal, steps_);
        if (dec.status != PlannerStatus::kAct) break;  // reached or blocked
        if (dec.action == Action::kForward && !forward_allowed(est)) break;  // bumped here before
        const Pose2 before = est;
        const PrimitiveFeedback fb = primitive(dec.action);
        ++out.primitives;
        est = fb.estimate;
        done = fb.done;
        if (fb.collided) {
          out.collided = true;
          planner_.report_collision(est);  // an obstacle the map did not hold yet
          lax_planner_.report_collision(est);
          bumps_.add(before);
        }
      }
      // No A* path from where the robot stands (e.g. inside an obstacle's inflation): the line
      // choose_subgoal checked, walked straight, never stepping onto an obstacle cell.
      if (out.primitives == 0) walk_straight(est, map, out, primitive, done);
    }
  }
  if (out.primitives == 0 && !done) {
    // Blocked at once: the minimal action, one turn toward the heading, so that every decision
    // step takes a primitive (the horizon ends every episode) and the robot's view changes.
    out.blocked = true;
    const Action turn = relative_heading >= 0.0 ? Action::kLeft : Action::kRight;
    primitive(turn);
    out.primitives = 1;
  }
  return out;
}

}  // namespace wdt
