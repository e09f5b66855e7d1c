#include "wdt/policy/snr_explorer.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "wdt/planning/frontiers.hpp"

namespace wdt {

double free_line_length(const MapView& map, const CellSet& bumped, const Vec2& from, double heading,
                        double max) {
  const GridSpec& s = map.spec;
  const Vec2 dir(std::cos(heading), std::sin(heading));
  const GridIndex own = s.cell_of(from);
  const double step = 0.25 * s.cell;  // a quarter cell: the line cannot hop over a cell
  for (double t = step; t <= max + 1e-9; t += step) {
    const GridIndex c = s.cell_of(from + t * dir);
    if (!s.contains(c)) return t - step;
    const std::size_t i = s.linear(c);
    if (c != own && ((map.is_explored(i) && map.obstacle[i] > 0.5f) || bumped.contains({c.ix, c.iy})))
      return t - step;
  }
  return max;
}

void SnrGradient::add(const Vec2& position, float total_snr_db, bool outage) {
  if (outage) return;
  // One sample per 5 cm of travel: turning on the spot adds no information about the slope.
  if (!samples_.empty() && (samples_.back().first - position).norm() < 0.05) {
    samples_.back().second = 0.5 * (samples_.back().second + total_snr_db);
    return;
  }
  samples_.emplace_back(position, static_cast<double>(total_snr_db));
  if (static_cast<int>(samples_.size()) > options_.gradient_samples) samples_.erase(samples_.begin());
}

std::optional<Vec2> SnrGradient::at(const Vec2& p0) const {
  // Least squares of snr = a + g . (p - p0) over the nearby samples.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& [p, snr] : samples_) {
    const Vec2 d = p - p0;
    if (d.norm() > options_.gradient_radius) continue;
    const Eigen::Vector3d row(1.0, d.x(), d.y());
    ata += row * row.transpose();
    atb += row * snr;
    ++n;
  }
  if (n < 6) return std::nullopt;
  // The positions' spread across their narrowest direction: samples on a straight line give no
  // gradient across it.
  const Eigen::Vector2d mean = ata.block<2, 1>(1, 0) / n;
  const Eigen::Matrix2d cov = ata.block<2, 2>(1, 1) / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  if (eig.eigenvalues()(0) < 0.3 * 0.3) return std::nullopt;
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  return Vec2(x(1), x(2));
}

void SnrExplorer::reset(std::uint64_t seed) {
  walker_.reset();
  gradient_.reset();
  rng_ = Rng(seed);
  excursion_ = false;
  unreachable_.clear();
}

std::optional<Vec2> SnrExplorer::goal() const {
  if (!walker_.has_goal()) return std::nullopt;
  return walker_.goal();
}

std::optional<Vec2> SnrExplorer::choose(RobotView& view, bool guided) {
  const MapView map = robot_map_view(view);
  const GridSpec& s = map.spec;
  const Pose2& pose = view.estimated_pose();
  const Vec2 pos = pose.position();
  if (!s.contains(s.cell_of(pos))) return std::nullopt;
  const auto clusters = frontiers(map);
  if (clusters.empty()) return std::nullopt;
  const LocalPlannerOptions planner = navigator_planner_options();
  const std::vector<double> dist =
      explored_path_lengths(map, pos, planner.inflation_radius, planner.obstacle_threshold);
  const WirelessObservation& w = view.wireless();
  // The strongest path's direction in the odometry frame (the AoA is relative to the heading).
  const bool have_aoa = guided && !w.outage && w.mask[0] > 0;
  const double bearing = pose.phi + static_cast<double>(w.features[obs::kAoa]);
  const Vec2 aoa_dir(std::cos(bearing), std::sin(bearing));
  const std::optional<Vec2> grad = guided ? gradient_.at(pos) : std::nullopt;
  const auto evaluate = [&](int min_size) {
    std::optional<Vec2> best;
    double best_score = std::numeric_limits<double>::infinity();
    for (const FrontierCluster& c : clusters) {
      if (static_cast<int>(c.size()) < min_size) continue;
      double cost = std::numeric_limits<double>::infinity();
      GridIndex at{};
      for (const GridIndex& g : c.cells) {
        if (unreachable_.contains({g.ix, g.iy})) continue;
        const double d = dist[s.linear(g)];
        if (d < cost) {
          cost = d;
          at = g;
        }
      }
      if (!std::isfinite(cost)) continue;
      const Vec2 target = s.center(at);
      const Vec2 to = target - pos;
      const double len = to.norm();
      double score =
          cost - options_.size_bonus * std::min<double>(static_cast<double>(c.size()), options_.size_cap);
      if (len > 1e-6) {
        if (have_aoa) score -= options_.aoa_weight * to.dot(aoa_dir) / len;
        if (grad) {
          const double gain = std::clamp(grad->dot(to), -options_.gradient_cap, options_.gradient_cap);
          score -= options_.gradient_weight * gain;
        }
      }
      if (score < best_score) {
        best_score = score;
        best = target;
      }
    }
    return best;
  };
  if (auto b = evaluate(options_.min_size)) return b;
  return evaluate(0);
}

Action SnrExplorer::next(RobotView& view, const CellSet& bumped, bool guided) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (walker_.has_goal() && walker_.steps_on_goal() > 0 &&
        walker_.steps_on_goal() % options_.recheck_every == 0) {
      // Seen: the goal is no frontier any more (walk on to the next one). Stuck on it: never again.
      if (!excursion_ && !near_frontier(robot_map_view(view), walker_.goal())) {
        walker_.clear();
      } else if (walker_.steps_on_goal() >= options_.give_up_after) {
        const GridIndex g = robot_map_view(view).spec.cell_of(walker_.goal());
        unreachable_.insert({g.ix, g.iy});
        walker_.clear();
      }
    }
    if (!walker_.has_goal()) {
      excursion_ = false;
      if (auto g = choose(view, guided)) {
        walker_.set_goal(*g);
      } else {
        // Nothing left to explore (or nothing seen yet): a random 2 m excursion.
        const double h = rng_.uniform(-kPi, kPi);
        const Pose2& p = view.estimated_pose();
        walker_.set_goal(Vec2(p.x + 2.0 * std::cos(h), p.y + 2.0 * std::sin(h)));
        excursion_ = true;
      }
    }
    const Vec2 goal = walker_.goal();
    const bool excursion = excursion_;
    if (auto a = walker_.next(view)) return *a;
    // Reached (the walker clears the goal) or blocked: that frontier cell is not chosen again. A
    // blocked one would be asked of the planner on every step (turning on the spot meanwhile); one
    // still a frontier once reached has an unexplored side the depth fan does not see.
    if (!excursion) {
      const GridIndex g = robot_map_view(view).spec.cell_of(goal);
      unreachable_.insert({g.ix, g.iy});
    }
  }
  return unstuck(view, bumped);
}

Action SnrExplorer::unstuck(RobotView& view, const CellSet& bumped) const {
  const Pose2& p = view.estimated_pose();
  const MapView map = robot_map_view(view);
  const ActionSteps& steps = view.config().steps;
  const int headings = static_cast<int>(std::lround(2.0 * kPi / steps.turn));
  double best_len = -1.0, best = 0.0;
  for (int k = 0; k < headings; ++k) {
    // Relative headings 0, +1, -1, +2, ... turn steps: of equally open ones the least turning.
    const int m = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
    const double rel = m * steps.turn;
    const double len = free_line_length(map, bumped, p.position(), p.phi + rel, 1.5);
    if (len > best_len + 0.1) {
      best_len = len;
      best = rel;
    }
  }
  const bool bumped_now = view.collided() && view.last_action() == static_cast<int>(Action::kForward);
  if (std::abs(best) <= 0.5 * steps.turn && best_len >= steps.forward && !bumped_now) return Action::kForward;
  return best >= 0.0 ? Action::kLeft : Action::kRight;
}

}  // namespace wdt
