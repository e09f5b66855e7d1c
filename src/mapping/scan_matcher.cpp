#include "wdt/mapping/scan_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wdt {

void ScanMatcher::reset(const GridSpec& area) {
  spec_.cell = options_.cell;
  spec_.origin = area.origin;
  spec_.width = static_cast<int>(std::ceil(area.width * area.cell / options_.cell));
  spec_.height = static_cast<int>(std::ceil(area.height * area.cell / options_.cell));
  field_.assign(spec_.size(), 0.0f);
  radius_ = static_cast<int>(std::ceil(2.0 * options_.sigma / options_.cell));
  const int n = 2 * radius_ + 1;
  kernel_.resize(static_cast<std::size_t>(n * n));
  for (int dy = -radius_; dy <= radius_; ++dy)
    for (int dx = -radius_; dx <= radius_; ++dx) {
      const double d2 = (dx * dx + dy * dy) * options_.cell * options_.cell;
      kernel_[static_cast<std::size_t>((dy + radius_) * n + dx + radius_)] =
          static_cast<float>(std::exp(-0.5 * d2 / (options_.sigma * options_.sigma)));
    }
  corrections_ = 0;
  have_last_ = false;
}

namespace {
// Hit points of the fan in the robot frame.
void hit_points(const DepthScan& scan, std::vector<Vec2>& out) {
  out.clear();
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (scan.hit[i] != 0)
      out.emplace_back(scan.ranges[i] * std::cos(scan.angles[i]), scan.ranges[i] * std::sin(scan.angles[i]));
}
}  // namespace

void ScanMatcher::add(const Pose2& pose, const DepthScan& scan) {
  hit_points(scan, local_);
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const int n = 2 * radius_ + 1;
  for (const Vec2& q : local_) {
    const GridIndex g = spec_.cell_of(Vec2(pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y()));
    for (int dy = -radius_; dy <= radius_; ++dy)
      for (int dx = -radius_; dx <= radius_; ++dx) {
        const GridIndex k{g.ix + dx, g.iy + dy};
        if (!spec_.contains(k)) continue;
        float& f = field_[spec_.linear(k)];
        f = std::max(f, kernel_[static_cast<std::size_t>((dy + radius_) * n + dx + radius_)]);
      }
  }
}

double ScanMatcher::score(const Pose2& pose, const DepthScan& scan) const {
  std::vector<Vec2> local;
  hit_points(scan, local);
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  double sum = 0.0;
  for (const Vec2& q : local) {
    const GridIndex g = spec_.cell_of(Vec2(pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y()));
    if (spec_.contains(g)) sum += field_[spec_.linear(g)];
  }
  return sum;
}

Pose2 ScanMatcher::correct(const Pose2& estimate, const DepthScan& scan) {
  hit_points(scan, local_);
  Pose2 best = estimate;
  if (static_cast<int>(local_.size()) >= options_.min_hits) {
    const int turns = static_cast<int>(std::round(options_.max_turn / options_.turn_step));
    // A robot that did not move (a turn, a blocked forward) is searched in heading alone: shifting
    // a standing robot between cells only makes its planner flip between paths.
    const bool moved = !have_last_ || (estimate.position() - last_.position()).norm() > 1e-9;
    const int r = moved ? options_.max_shift_cells : 0;
    // Every hit must keep r cells of margin for the shifted look-ups; points nearer the edge (or
    // outside) are left out of every candidate alike.
    std::vector<std::int64_t> base(local_.size());
    double best_score = -1.0, zero_score = 0.0, best_cost = 0.0;
    int best_dt = 0, best_dx = 0, best_dy = 0;
    for (int dt = -turns; dt <= turns; ++dt) {
      const double phi = estimate.phi + dt * options_.turn_step;
      const double c = std::cos(phi), s = std::sin(phi);
      for (std::size_t i = 0; i < local_.size(); ++i) {
        const Vec2& q = local_[i];
        const GridIndex g =
            spec_.cell_of(Vec2(estimate.x + c * q.x() - s * q.y(), estimate.y + s * q.x() + c * q.y()));
        base[i] = (g.ix >= r && g.iy >= r && g.ix < spec_.width - r && g.iy < spec_.height - r)
                      ? static_cast<std::int64_t>(spec_.linear(g))
                      : -1;
      }
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const std::int64_t off = static_cast<std::int64_t>(dy) * spec_.width + dx;
          double sum = 0.0;
          for (const std::int64_t b : base)
            if (b >= 0) sum += field_[static_cast<std::size_t>(b + off)];
          // Ties go to the least offset (in turn steps and cells).
          const double cost = std::abs(dt) + std::abs(dx) + std::abs(dy);
          if (dt == 0 && dx == 0 && dy == 0) zero_score = sum;
          if (sum > best_score + 1e-9 || (std::abs(sum - best_score) <= 1e-9 && cost < best_cost)) {
            best_score = sum;
            best_cost = cost;
            best_dt = dt;
            best_dx = dx;
            best_dy = dy;
          }
        }
    }
    const bool matched = best_score >= options_.min_mean * static_cast<double>(local_.size());
    if (matched && best_score >= zero_score + options_.min_gain && best_cost > 0.0) {
      best = {estimate.x + best_dx * spec_.cell, estimate.y + best_dy * spec_.cell,
              wrap_angle(estimate.phi + best_dt * options_.turn_step)};
      ++corrections_;
    }
  }
  add(best, scan);
  last_ = best;
  have_last_ = true;
  return best;
}

}  // namespace wdt
