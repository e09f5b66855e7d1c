#pragma once
/// Localization by scan matching (the "SLAM" of V-SLAM; docs/planning.md "Scan matching"): each new
/// depth fan is matched against the hit points of the fans before it, and the pose estimate moves
/// to the nearby pose where the fan's hits best fall on them. This stops the odometry drift from
/// smearing the map (1.5 deg of heading noise per action, twice: actuation and odometry, is
/// ~20 deg after 100 actions), as Active Neural SLAM's pose estimator does.
///
/// The reference is a likelihood field on a fine grid (odometry frame): every matched hit point
/// splats exp(-d^2 / 2 sigma^2) around it (max, not sum). A fan scores the sum of the field at its
/// hit points; the search is exhaustive over a small window of heading and position offsets
/// around the estimate, the least offset winning ties (a fan along one wall does not slide).
#include <vector>

#include "wdt/geometry/grid2d.hpp"
#include "wdt/geometry/types.hpp"
#include "wdt/mapping/depth_scan.hpp"

namespace wdt {

struct ScanMatcherOptions {
  double cell = 0.025;               ///< m, likelihood grid (a shift step is one cell)
  double sigma = 0.05;               ///< m, splat of a hit point
  double max_turn = deg2rad(4.5);    ///< rad, heading window +- (per-action noise: ~2.1 deg)
  double turn_step = deg2rad(0.75);  ///< rad
  int max_shift_cells = 2;           ///< position window +- cells per axis (0.05 m)
  int min_hits = 10;                 ///< fewer hit beams: no matching (nothing to hold on to)
  double min_mean = 0.35;            ///< mean field at the hits of the best pose below this: new
                                     ///< ground, no correction
  double min_gain = 0.5;             ///< the best pose must beat the estimate by this (field units)
  /// Motion prior: a candidate's score loses prior_weight * ((turn / prior_turn_sigma)^2 +
  /// (shift / prior_shift_sigma)^2), field units; the sigmas are the per-action noise of actuation
  /// and odometry together (sqrt(2) x 1.5 deg; sqrt(2) x the 0.025 / 0.015 m forward / lateral).
  double prior_weight = 0.0;
  double prior_turn_sigma = deg2rad(2.1);  ///< rad
  double prior_shift_sigma = 0.041;        ///< m
  /// Degeneracy: offset directions whose constraint (eigenvalue of the sum of the hits' normal
  /// Jacobians, per hit) is below this are not corrected (0: off).
  double min_constraint = 0.0;
  double join_gap = 0.0;  ///< m; neighbouring hits closer than this are joined by a line (0: dots)
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options = {}) : options_(options) {}
  /// New episode: an empty field over `area` (odometry frame; e.g. the robot map's spec).
  void reset(const GridSpec& area);
  /// Matches the fan against the field around the estimate, adds its hits at the result and
  /// returns it (the estimate itself when the fan cannot be matched).
  Pose2 correct(const Pose2& estimate, const DepthScan& scan);
  /// Adds the fan's hit points seen from pose to the field.
  void add(const Pose2& pose, const DepthScan& scan);
  /// Sum of the field at the fan's hit points seen from pose.
  double score(const Pose2& pose, const DepthScan& scan) const;
  /// Fans whose estimate was moved since reset.
  int corrections() const { return corrections_; }
  const GridSpec& spec() const { return spec_; }
  /// The 3 x 3 information of the fan's hit normals at pose over (x, y, heading x 1 m).
  Eigen::Matrix3d constraint(const Pose2& pose, const DepthScan& scan) const;

 private:
  ScanMatcherOptions options_;
  GridSpec spec_;
  std::vector<float> field_;
  std::vector<float> kernel_;  ///< (2 r + 1)^2 splat weights
  int radius_ = 0;             ///< splat radius, cells
  int corrections_ = 0;
  Pose2 last_;  ///< the last pose returned by correct()
  bool have_last_ = false;
  std::vector<Vec2> local_;       ///< scratch: hit points in the robot frame
  std::vector<std::int64_t> base_;///< scratch: a candidate heading's hit cells
  std::vector<double> sums_;      ///< scratch: the field sum of each position shift
  std::vector<std::int64_t> offsets_;  ///< scratch: each shift's offset in the field
  /// cos and sin of the fan's beam angles (the same every step), recomputed when they change.
  std::vector<double> beam_angles_, beam_cos_, beam_sin_;
  void splat(const Vec2& point);  ///< max-splats the kernel around a point
  /// Hit points of the fan in the robot frame, into local_.
  void hit_points(const DepthScan& scan);
  void cache_beam_trig(const DepthScan& scan);
};

}  // namespace wdt
