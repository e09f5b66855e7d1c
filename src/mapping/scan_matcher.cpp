#include "wdt/mapping/scan_matcher.hpp"

#include <Eigen/Eigenvalues>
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
// A point of the robot frame in the map frame, the robot at `pose` (c, s: cos and sin of its heading).
Vec2 to_map(const Pose2& pose, double c, double s, const Vec2& q) {
  return Vec2(pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y());
}

// Beam i's hit in the robot frame (the const members' path, without the cached trig).
Vec2 beam_point(const DepthScan& scan, std::size_t i) {
  return Vec2(scan.ranges[i] * std::cos(scan.angles[i]), scan.ranges[i] * std::sin(scan.angles[i]));
}
}  // namespace

void ScanMatcher::cache_beam_trig(const DepthScan& scan) {
  // The fan's beams keep their angles from step to step: their cos and sin once, not per call.
  if (beam_angles_ == scan.angles) return;
  beam_angles_ = scan.angles;
  beam_cos_.resize(scan.size());
  beam_sin_.resize(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    beam_cos_[i] = std::cos(scan.angles[i]);
    beam_sin_[i] = std::sin(scan.angles[i]);
  }
}

void ScanMatcher::hit_points(const DepthScan& scan) {
  cache_beam_trig(scan);
  local_.clear();
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (scan.hit[i] != 0) local_.emplace_back(scan.ranges[i] * beam_cos_[i], scan.ranges[i] * beam_sin_[i]);
}

void ScanMatcher::splat(const Vec2& point) {
  const GridIndex g = spec_.cell_of(point);
  const int n = 2 * radius_ + 1;
  // The kernel's window clipped to the field once, instead of a bounds check per cell.
  const int x0 = std::max(-radius_, -g.ix), x1 = std::min(radius_, spec_.width - 1 - g.ix);
  const int y0 = std::max(-radius_, -g.iy), y1 = std::min(radius_, spec_.height - 1 - g.iy);
  for (int dy = y0; dy <= y1; ++dy) {
    float* row = field_.data() + static_cast<std::size_t>(g.iy + dy) * static_cast<std::size_t>(spec_.width) + g.ix;
    const float* k = kernel_.data() + static_cast<std::size_t>((dy + radius_) * n + radius_);
    for (int dx = x0; dx <= x1; ++dx) row[dx] = std::max(row[dx], k[dx]);
  }
}

void ScanMatcher::add(const Pose2& pose, const DepthScan& scan) {
  cache_beam_trig(scan);
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const auto world = [&](std::size_t i) {
    return to_map(pose, c, s, Vec2(scan.ranges[i] * beam_cos_[i], scan.ranges[i] * beam_sin_[i]));
  };
  GridIndex last{-1, -1};
  bool have_last = false;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.hit[i] == 0) continue;
    const Vec2 p = world(i);
    // A max-splat around the cell just splatted changes nothing (neighbouring beams on a near
    // wall often fall into one 2.5 cm cell).
    const GridIndex g = spec_.cell_of(p);
    if (!have_last || g != last) splat(p);
    last = g;
    have_last = true;
    // Neighbouring hits on one surface are joined: a wall is a line in the field, not a row of
    // dots a later fan can slide along to fall onto (the drift along an open hall's side walls).
    if (options_.join_gap <= 0.0 || i + 1 >= scan.size() || scan.hit[i + 1] == 0) continue;
    const Vec2 q = world(i + 1);
    const double gap = (q - p).norm();
    if (gap > options_.join_gap) continue;
    const int steps = static_cast<int>(std::ceil(gap / (0.5 * options_.cell)));
    for (int k = 1; k < steps; ++k) splat(p + (q - p) * (static_cast<double>(k) / steps));
  }
}

double ScanMatcher::score(const Pose2& pose, const DepthScan& scan) const {
  std::vector<Vec2> local;
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (scan.hit[i] != 0) local.push_back(beam_point(scan, i));
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  double sum = 0.0;
  for (const Vec2& q : local) {
    const GridIndex g = spec_.cell_of(to_map(pose, c, s, q));
    if (spec_.contains(g)) sum += field_[spec_.linear(g)];
  }
  return sum;
}

Eigen::Matrix3d ScanMatcher::constraint(const Pose2& pose, const DepthScan& scan) const {
  // Each hit with a neighbour on its surface constrains the pose along its normal n: the offset
  // (dx, dy, dphi) moves it by n . (dx, dy) + dphi * n . perp(r) (r: robot to hit). Heading in
  // metres at 1 m so the three axes compare.
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const auto world = [&](std::size_t i) { return to_map(pose, c, s, beam_point(scan, i)); };
  const double gap = options_.join_gap > 0.0 ? options_.join_gap : 0.25;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.hit[i] == 0) continue;
    const Vec2 p = world(i);
    Vec2 lo = p, hi = p;
    if (i > 0 && scan.hit[i - 1] != 0 && (world(i - 1) - p).norm() <= gap) lo = world(i - 1);
    if (i + 1 < scan.size() && scan.hit[i + 1] != 0 && (world(i + 1) - p).norm() <= gap) hi = world(i + 1);
    const Vec2 t = hi - lo;
    if (t.norm() < 1e-9) continue;  // an isolated hit: no surface direction
    const Vec2 n = Vec2(-t.y(), t.x()).normalized();
    const Vec2 r = p - pose.position();
    const Eigen::Vector3d g(n.x(), n.y(), n.dot(Vec2(-r.y(), r.x())));
    info += g * g.transpose();
  }
  return info;
}

Pose2 ScanMatcher::correct(const Pose2& estimate, const DepthScan& scan) {
  hit_points(scan);
  Pose2 best = estimate;
  if (static_cast<int>(local_.size()) >= options_.min_hits) {
    const int turns = static_cast<int>(std::round(options_.max_turn / options_.turn_step));
    // A robot that did not move (a turn, a blocked forward) is searched in heading alone: shifting
    // a standing robot between cells only makes its planner flip between paths.
    const bool moved = !have_last_ || (estimate.position() - last_.position()).norm() > 1e-9;
    const int r = moved ? options_.max_shift_cells : 0;
    // Every hit must keep r cells of margin for the shifted look-ups; points nearer the edge (or
    // outside) are left out of every candidate alike.
    std::vector<std::int64_t>& base = base_;
    base.resize(local_.size());
    double best_score = -std::numeric_limits<double>::infinity(), zero_score = 0.0, best_cost = 0.0;
    int best_dt = 0, best_dx = 0, best_dy = 0;
    for (int dt = -turns; dt <= turns; ++dt) {
      const double phi = estimate.phi + dt * options_.turn_step;
      const double c = std::cos(phi), s = std::sin(phi);
      for (std::size_t i = 0; i < local_.size(); ++i) {
        const Vec2& q = local_[i];
        const GridIndex g = spec_.cell_of(to_map(estimate, c, s, q));
        base[i] = (g.ix >= r && g.iy >= r && g.ix < spec_.width - r && g.iy < spec_.height - r)
                      ? static_cast<std::int64_t>(spec_.linear(g))
                      : -1;
      }
      // Every shift's sum at once, hit by hit: each sum adds its hits in the same order as a
      // shift-by-shift loop would (the same doubles), but the sums are independent chains.
      const int side = 2 * r + 1, shifts = side * side;
      sums_.assign(static_cast<std::size_t>(shifts), 0.0);
      offsets_.resize(static_cast<std::size_t>(shifts));
      for (int dy = -r, k = 0; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx, ++k) offsets_[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(dy) * spec_.width + dx;
      const float* field = field_.data();
      double* sums = sums_.data();
      const std::int64_t* offsets = offsets_.data();
      for (const std::int64_t b : base) {
        if (b < 0) continue;
        const float* at = field + b;
        for (int k = 0; k < shifts; ++k) sums[k] += at[offsets[k]];
      }
      for (int dy = -r, k = 0; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx, ++k) {
          double sum = sums[k];
          // The motion prior: an offset costs its square against the per-action odometry noise.
          if (options_.prior_weight > 0.0) {
            const double turn = dt * options_.turn_step / options_.prior_turn_sigma;
            const double shift = std::hypot(dx, dy) * spec_.cell / options_.prior_shift_sigma;
            sum -= options_.prior_weight * (turn * turn + shift * shift);
          }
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
      Eigen::Vector3d offset(best_dx * spec_.cell, best_dy * spec_.cell, best_dt * options_.turn_step);
      if (options_.min_constraint > 0.0 && moved) {  // (a standing robot is only turned anyway)
        // Degeneracy: the offset keeps only its parts along directions the hits' normals
        // constrain (a fan on one straight wall does not slide along it).
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(constraint(estimate, scan));
        const double floor = options_.min_constraint * static_cast<double>(local_.size());
        Eigen::Vector3d kept = Eigen::Vector3d::Zero();
        for (int k = 0; k < 3; ++k)
          if (eig.eigenvalues()(k) >= floor) {
            const Eigen::Vector3d v = eig.eigenvectors().col(k);
            kept += v * v.dot(offset);
          }
        offset = kept;
      }
      if (offset.norm() > 1e-12) {
        best = {estimate.x + offset.x(), estimate.y + offset.y(), wrap_angle(estimate.phi + offset.z())};
        ++corrections_;
      }
    }
  }
  add(best, scan);
  last_ = best;
  have_last_ = true;
  return best;
}

}  // namespace wdt
