#include "wdt/planning/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/map_cost.hpp"

namespace wdt {

namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

LocalPlanner::LocalPlanner(const LocalPlannerOptions& options) : options_(options) {}

void LocalPlanner::reset() {
  std::fill(overlay_.begin(), overlay_.end(), std::uint8_t{0});
  collisions_ = 0;
  collision_pending_ = false;
  have_subgoal_ = false;
  path_.clear();
  path_at_ = 0;
  since_plan_ = 0;
  last_turn_ = 0;
}

bool LocalPlanner::hard_obstacle(const MapView& map, int ix, int iy) const {
  return overlay_[static_cast<std::size_t>(iy * spec_.width + ix)] != 0 ||
         detail::map_obstacle(map, ix, iy, options_.obstacle_threshold);
}

bool LocalPlanner::blocked(const MapView& map, int ix, int iy) const {
  for (const auto& [dx, dy] : inflate_offsets_) {
    const int x = ix + dx, y = iy + dy;
    if (x < 0 || y < 0 || x >= spec_.width || y >= spec_.height) continue;
    if (hard_obstacle(map, x, y)) return true;
  }
  if (!options_.unknown_traversable &&
      !map.is_explored(static_cast<std::size_t>(iy * spec_.width + ix)))
    return true;
  return false;
}

bool LocalPlanner::snap_goal(const MapView& map, const Vec2& pos, Vec2& goal) const {
  const GridIndex g = spec_.cell_of(goal);
  const int r = static_cast<int>(std::ceil(options_.goal_snap_radius / spec_.cell));
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  Vec2 out = goal;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const GridIndex c{g.ix + dx, g.iy + dy};
      if (!spec_.contains(c)) continue;
      const Vec2 centre = spec_.center(c);
      const double d = (centre - goal).norm();
      if (d > options_.goal_snap_radius + 1e-9 || blocked(map, c.ix, c.iy)) continue;
      // Nearest to the subgoal; among equals (within a tenth of a cell) nearest to the robot.
      const double key = d + 0.1 * spec_.cell * std::min(1.0, (centre - pos).norm() / (options_.goal_snap_radius + spec_.cell));
      if (key < best) {
        best = key;
        out = centre;
        found = true;
      }
    }
  }
  if (found) goal = out;
  return found;
}

bool LocalPlanner::reuse_path(const MapView& map, GridIndex start, GridIndex goal) {
  if (path_.size() < 2 || path_.back() != goal || since_plan_ + 1 >= options_.replan_every) return false;
  // The robot's cell must be on the rest of the path (a small look-ahead window from the last one).
  std::size_t at = path_.size();
  for (std::size_t i = path_at_; i < path_.size() && i < path_at_ + 6; ++i) {
    if (path_[i] == start) {
      at = i;
      break;
    }
  }
  if (at >= path_.size() - 1) return false;
  for (std::size_t i = at + 1; i + 1 < path_.size(); ++i)
    if (blocked(map, path_[i].ix, path_[i].iy)) return false;
  if (hard_obstacle(map, goal.ix, goal.iy)) return false;
  path_at_ = at;
  ++since_plan_;
  return true;
}

bool LocalPlanner::plan(const MapView& map, GridIndex start, GridIndex goal, float max_cost) {
  ++plans_;
  since_plan_ = 0;
  path_at_ = 0;
  const std::size_t n = spec_.size();
  if (g_.size() != n) {
    g_.assign(n, 0.0f);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    passable_.assign(n, 0);
    memo_stamp_.assign(n, 0);
    gen_ = 0;
  }
  if (++gen_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    std::fill(memo_stamp_.begin(), memo_stamp_.end(), 0u);
    gen_ = 1;
  }
  // Cell traversability, computed lazily once per search (memo_stamp_ marks this search's entries).
  const auto si = spec_.linear(start), gi = spec_.linear(goal);
  auto passable = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= spec_.width || y >= spec_.height) return false;
    const std::size_t i = static_cast<std::size_t>(y * spec_.width + x);
    if (i == si) return true;
    if (i == gi) return !hard_obstacle(map, x, y);
    if (memo_stamp_[i] != gen_) {
      memo_stamp_[i] = gen_;
      passable_[i] = blocked(map, x, y) ? 0 : 1;
    }
    return passable_[i] == 1;
  };
  auto h = [&](int x, int y) {
    const double dx = std::abs(x - goal.ix), dy = std::abs(y - goal.iy);
    return static_cast<float>(std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  // A min-heap on (f, cell) kept between searches (std::push_heap / pop_heap, as
  // std::priority_queue with std::greater does: the same order of expansion).
  using Entry = std::pair<float, std::uint32_t>;
  std::vector<Entry>& open = open_;
  open.clear();
  const auto push = [&open](Entry e) {
    open.push_back(e);
    std::push_heap(open.begin(), open.end(), std::greater<>());
  };
  g_[si] = 0.0f;
  parent_[si] = -1;
  stamp_[si] = gen_;
  push({h(start.ix, start.iy), static_cast<std::uint32_t>(si)});
  const float unknown = static_cast<float>(options_.unknown_cost);
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>());
    const auto [f, cur] = open.back();
    open.pop_back();
    const GridIndex c = spec_.unlinear(cur);
    if (f > g_[cur] + h(c.ix, c.iy) + 1e-4f) continue;  // stale
    if (f > max_cost) break;  // the heuristic is admissible: no path within the budget is left
    if (cur == gi) {
      path_.clear();
      for (std::int32_t k = static_cast<std::int32_t>(gi); k >= 0; k = parent_[static_cast<std::size_t>(k)])
        path_.push_back(spec_.unlinear(static_cast<std::size_t>(k)));
      std::reverse(path_.begin(), path_.end());
      return true;
    }
    for (int d = 0; d < 8; ++d) {
      const int x = c.ix + kDx[d], y = c.iy + kDy[d];
      if (!passable(x, y)) continue;
      if (d >= 4 && (!passable(c.ix + kDx[d], c.iy) || !passable(c.ix, c.iy + kDy[d]))) continue;
      const std::size_t ni = static_cast<std::size_t>(y * spec_.width + x);
      const float step = d >= 4 ? 1.41421356f : 1.0f;
      const float g = g_[cur] + step * (map.is_explored(ni) ? 1.0f : unknown);
      if (stamp_[ni] == gen_ && g_[ni] <= g) continue;
      stamp_[ni] = gen_;
      g_[ni] = g;
      parent_[ni] = static_cast<std::int32_t>(cur);
      push({g + h(x, y), static_cast<std::uint32_t>(ni)});
    }
  }
  path_.clear();
  return false;
}

bool LocalPlanner::line_free(const MapView& map, const Vec2& a, const Vec2& b, GridIndex start) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.25 * spec_.cell))));
  for (int i = 1; i <= steps; ++i) {
    const GridIndex c = spec_.cell_of(a + (b - a) * (static_cast<double>(i) / steps));
    if (!spec_.contains(c)) return false;
    if (c == start) continue;
    if (blocked(map, c.ix, c.iy)) return false;
  }
  return true;
}

void LocalPlanner::bind(const MapView& map) {
  if (map.spec == spec_) return;
  spec_ = map.spec;
  overlay_.assign(spec_.size(), 0);
  inflate_offsets_ = detail::inflation_offsets(options_.inflation_radius, spec_.cell);
  g_.clear();
}

PlannerDecision LocalPlanner::next_action(const Pose2& pose, const MapView& map, const Vec2& subgoal_in,
                                          const ActionSteps& steps) {
  bind(map);
  if (!have_subgoal_ || (subgoal_in - last_subgoal_).norm() > options_.goal_tolerance) {
    collisions_ = 0;  // a new subgoal gets a fresh collision budget
    have_subgoal_ = true;
    last_subgoal_ = subgoal_in;
  }
  PlannerDecision out;
  const bool probe_pending = probed_;
  probed_ = false;  // only the very next call may walk a probe's path
  const Vec2 pos = pose.position();
  Vec2 subgoal = subgoal_in;
  if (options_.goal_snap_radius > 0.0) {
    const GridIndex g = spec_.cell_of(subgoal);
    if (spec_.contains(g) && blocked(map, g.ix, g.iy) && !snap_goal(map, pos, subgoal)) subgoal = subgoal_in;
  }
  planned_goal_ = subgoal;
  if ((subgoal - pos).norm() <= options_.goal_tolerance) {
    out.status = PlannerStatus::kReached;
    return out;
  }
  out.status = PlannerStatus::kBlocked;
  if (collisions_ >= options_.max_collisions) return out;
  const GridIndex start = spec_.cell_of(pos), goal = spec_.cell_of(subgoal);
  if (!spec_.contains(start) || !spec_.contains(goal) || hard_obstacle(map, goal.ix, goal.iy)) return out;
  // A path_length() search just before, from this cell to this goal, is the search plan() would run.
  const bool probed = probe_pending && path_.size() >= 2 && path_.front() == start && path_.back() == goal;
  if (!probed && !reuse_path(map, start, goal) && !plan(map, start, goal)) return out;

  // Path length and the waypoint: the farthest path point within the lookahead that the robot
  // sees along free cells (the subgoal itself for the last cell).
  // A reused path is read from the robot's cell on it (path_at_), a fresh one from its start.
  const std::size_t base = path_at_;
  double length = 0.0;
  for (std::size_t i = base + 1; i < path_.size(); ++i)
    length += spec_.cell * std::hypot(path_[i].ix - path_[i - 1].ix, path_[i].iy - path_[i - 1].iy);
  Vec2 wp = subgoal;
  if (path_.size() > base + 1) {
    for (std::size_t i = path_.size() - 1; i >= base + 1; --i) {
      const Vec2 pt = i + 1 == path_.size() ? subgoal : spec_.center(path_[i]);
      if (i > base + 1 && ((pt - pos).norm() > options_.lookahead || !line_free(map, pos, pt, start))) continue;
      wp = pt;
      break;
    }
  }
  const double err = angle_diff(azimuth(Vec2(wp - pos)), pose.phi);
  out.status = PlannerStatus::kAct;
  out.path_length = length;
  // Hysteresis: reversing the previous turn needs a full turn step of error, else heading noise
  // rocks the robot left-right around the +-5 deg band.
  const double left_band = last_turn_ < 0 ? steps.turn : 0.5 * steps.turn;
  const double right_band = last_turn_ > 0 ? steps.turn : 0.5 * steps.turn;
  const bool straight_is_fine = options_.miss_tolerance > 0.0 && std::abs(err) < 0.5 * kPi &&
                                (wp - pos).norm() * std::abs(std::sin(err)) <= options_.miss_tolerance;
  if (!straight_is_fine && (err > left_band || err < -right_band)) {
    out.action = err > 0.0 ? Action::kLeft : Action::kRight;
  } else if (collision_pending_) {
    // The same forward just failed: turn instead, toward the waypoint's side.
    out.action = err >= 0.0 ? Action::kLeft : Action::kRight;
  } else {
    out.action = Action::kForward;
  }
  collision_pending_ = false;
  last_turn_ = out.action == Action::kLeft ? 1 : (out.action == Action::kRight ? -1 : 0);
  return out;
}

double LocalPlanner::path_length(const MapView& map, const Vec2& from, const Vec2& to, double max_length) {
  bind(map);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const GridIndex start = spec_.cell_of(from), goal = spec_.cell_of(to);
  if (!spec_.contains(start) || !spec_.contains(goal) || hard_obstacle(map, goal.ix, goal.iy)) return kInf;
  // A path of length L costs at most unknown_cost * L / cell (unknown cells cost more per cell).
  const double budget = max_length * std::max(1.0, options_.unknown_cost) / spec_.cell;
  if (!plan(map, start, goal, budget < 1e30 ? static_cast<float>(budget) : std::numeric_limits<float>::infinity()))
    return kInf;
  probed_ = true;
  double length = 0.0;
  for (std::size_t i = 1; i < path_.size(); ++i)
    length += spec_.cell * std::hypot(path_[i].ix - path_[i - 1].ix, path_[i].iy - path_[i - 1].iy);
  return length <= max_length ? length : kInf;
}

void LocalPlanner::report_collision(const Pose2& pose) {
  if (spec_.size() == 0) return;
  const Vec2 pos = pose.position();
  const Vec2 dir(std::cos(pose.phi), std::sin(pose.phi));
  const GridIndex own = spec_.cell_of(pos);
  for (double s = 0.05; s <= 0.375 + 1e-9; s += 0.05) {
    const GridIndex c = spec_.cell_of(Vec2(pos + s * dir));
    if (c == own) continue;
    if (spec_.contains(c)) overlay_[spec_.linear(c)] = 1;
    break;
  }
  ++collisions_;
  collision_pending_ = true;
}

}  // namespace wdt
