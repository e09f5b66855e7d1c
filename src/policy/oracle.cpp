#include "wdt/policy/oracle.hpp"

#include <cmath>
#include <limits>

namespace wdt {

void OracleNavigator::reset(const TaskContext& context, RobotView& /*view*/) {
  ctx_ = context;
  if (!ctx_.geometry) ctx_.geometry = make_task_geometry(*context.task->plan, context.task->target_index);
}

double OracleNavigator::distance_at(const Vec2& p) const {
  const FloorGrid& grid = ctx_.task->plan->grid;
  const GridIndex c = grid.spec().cell_of(p);
  double best = std::numeric_limits<double>::infinity();
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const GridIndex n{c.ix + dx, c.iy + dy};
      if (!grid.free(n)) continue;
      const double g = ctx_.geometry->geodesic(n);
      if (!std::isfinite(g)) continue;
      const Vec2 centre = grid.spec().center(n);
      if (!grid.segment_free(p, centre)) continue;
      best = std::min(best, g + (centre - p).norm());
    }
  return best;
}

NavCommand OracleNavigator::act(RobotView& view) {
  const World& w = view.privileged();
  const Pose2 p = w.true_pose();
  const Vec2 target = ctx_.task->target().position;
  const FloorGrid& grid = ctx_.task->plan->grid;
  const double step = w.config().forward_step;
  // Straight at the target when the way is clear (the last metres, and LOS corridors).
  double best_heading = std::atan2(target.y() - p.y, target.x() - p.x);
  if (!grid.segment_free(p.position(), target)) {
    // Otherwise the heading (of 72) whose two-step lookahead lowers the geodesic distance most.
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 72; ++k) {
      const double h = 2.0 * kPi * k / 72.0;
      const Vec2 d(std::cos(h), std::sin(h));
      const Vec2 a = p.position() + step * d, b = p.position() + 2.0 * step * d;
      if (!grid.segment_free(p.position(), a)) continue;
      const double g = grid.segment_free(a, b) ? distance_at(b) + 1e-3 * std::abs(angle_diff(h, p.phi))
                                                : distance_at(a) + step;
      if (g < best) {
        best = g;
        best_heading = h;
      }
    }
  }
  const double err = angle_diff(best_heading, p.phi);
  const double half_turn = 0.5 * w.config().turn_step;
  if (err > half_turn) return NavCommand::primitive(Action::kLeft);
  if (err < -half_turn) return NavCommand::primitive(Action::kRight);
  return NavCommand::primitive(Action::kForward);
}

}  // namespace wdt
