#pragma once
/// Bounds of a face's pruning power over the cosine of incidence, for the tracer's shooting and
/// bouncing (docs/physics.md, "Speed"). The SBR prunes a branch on its loss bound, the sum of
/// -10 log10 max(|c_TE|^2, |c_TM|^2) over its interactions; most decisions are far from the
/// threshold, so a table of bounds decides them and the exact coefficient (materials.hpp) is
/// evaluated only where the bounds straddle the threshold: the decisions, and so the traced
/// paths, are the exact evaluation's, bit for bit.
#include <cmath>
#include <functional>
#include <vector>

#include "wdt/rf/materials.hpp"

namespace wdt {

/// The SBR's loss term of an interaction of pruning power p = max(|c_TE|^2, |c_TM|^2), dB
/// (1e30 for p <= 1e-30).
inline double pruning_loss_db(double power) { return power > 1e-30 ? -10.0 * std::log10(power) : 1e30; }

/// lo <= max(|te|^2, |tm|^2) <= hi of coefficients(acos(c)) for every c of a cell of [0, 1].
class PowerBoundTable {
 public:
  /// Samples coefficients(theta) at theta = acos(j / cells), j = 0..cells. Each cell's bounds
  /// are the extremes of each polarisation's power at its two ends, widened by a margin of
  /// kCurvatureSafety times the largest second difference of the samples nearby (linear
  /// interpolation is within h^2 max|f''| / 8 ~ |second difference| / 8 of a smooth function:
  /// the margin is 8 * kCurvatureSafety times that) plus kAbsoluteMargin (rounding). The stack
  /// and Fresnel powers are analytic in c on [0, 1] (they depend on c and 1 - c^2 only) and vary
  /// over ~0.07 in c at most at 28 GHz (a 75 mm air gap's fringes): 2048 cells put ~145 in a
  /// fringe, bounds within ~1e-3 of its amplitude.
  PowerBoundTable(const std::function<TeTm(double theta)>& coefficients, int cells = 2048);
  PowerBoundTable() = default;

  /// Bounds of max(|te|^2, |tm|^2) at cosine of incidence c in [0, 1].
  void bounds(double c, double& lo, double& hi) const {
    const std::size_t j = cell(c);
    lo = lo_[j];
    hi = hi_[j];
  }
  /// Upper bounds of |te|^2 and of |tm|^2 separately at c (the cell's, as bounds()): a path's
  /// polarisation-aware power bound before its exact coefficients (tracer refinement).
  void polarisation_hi(double c, double& te_hi, double& tm_hi) const {
    const std::size_t j = cell(c);
    te_hi = te_hi_[j];
    tm_hi = tm_hi_[j];
  }
  /// Bounds of pruning_loss_db(max(|te|^2, |tm|^2)) at c: those of the power, widened by
  /// kLossSlackDb past log10's rounding.
  void loss_bounds(double c, double& lo, double& hi) const {
    const std::size_t j = cell(c);
    lo = loss_lo_[j];
    hi = loss_hi_[j];
  }
  bool empty() const { return cells_ == 0; }

  static constexpr double kCurvatureSafety = 4.0;
  static constexpr double kAbsoluteMargin = 1e-9;
  static constexpr double kLossSlackDb = 1e-9;

 private:
  std::size_t cell(double c) const {
    int j = static_cast<int>(c * cells_);
    j = j < 0 ? 0 : j >= cells_ ? cells_ - 1 : j;
    return static_cast<std::size_t>(j);
  }
  int cells_ = 0;
  std::vector<double> lo_, hi_, te_hi_, tm_hi_, loss_lo_, loss_hi_;
};

}  // namespace wdt
