#pragma once
/// WAN's exploration in 2+-NLOS: frontier exploration on the robot's own map steered by what the
/// robot measured of the signal. A frontier's score is its path cost on the map (m) minus a bonus
/// for lying where the strongest path's AoA points (the energy arrives from there) and one for
/// lying up the SNR gradient the robot measured along its own path (a plane fitted to the total
/// SNR of the last positions). Frontiers a walk could not reach are not chosen again.
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "wdt/core/rng.hpp"
#include "wdt/policy/explorer.hpp"

namespace wdt {

struct SnrExplorerOptions {
  double aoa_weight = 2.0;       ///< m of bonus for a frontier straight along the AoA (cos-weighted)
  double gradient_weight = 0.4;  ///< m of bonus per dB the fitted plane predicts at the frontier ...
  double gradient_cap = 6.0;     ///< ... counting at most this many dB either way
  double gradient_radius = 3.0;  ///< m: samples nearer than this to the robot fit the plane
  int gradient_samples = 120;    ///< the most recent samples kept
  double size_bonus = 0.1;       ///< m per frontier cell (at most size_cap), as choose_frontier
  int size_cap = 20;
  int min_size = 3;        ///< smaller clusters only when no larger one is reachable
  int recheck_every = 12;  ///< actions between checks that the goal is still a frontier
  int give_up_after = 96;  ///< actions on one goal before it counts as unreachable
};

/// Map cells (ix, iy) a forward move bumped into: obstacles the depth fan does not show (glazing,
/// low furniture), kept for the episode.
using CellSet = std::set<std::pair<int, int>>;

/// Length (m, at most max) of the line from `from` along `heading` (odometry frame) before the first
/// cell the map holds as an obstacle (explored, probability > 0.5) or `bumped` holds; the robot's own
/// cell is crossed. Unexplored cells count as free.
double free_line_length(const MapView& map, const CellSet& bumped, const Vec2& from, double heading,
                        double max);

/// The SNR gradient the robot measured: a plane snr = a + g . (p - p0) fitted by least squares to
/// the total SNR at its recent estimated positions (odometry frame).
class SnrGradient {
 public:
  explicit SnrGradient(const SnrExplorerOptions& o = {}) : options_(o) {}
  void reset() { samples_.clear(); }
  /// Adds a measurement (outages are not samples: -100 dB is no level).
  void add(const Vec2& position, float total_snr_db, bool outage);
  /// dB/m at `at`, from the samples within gradient_radius; nullopt while they span no plane
  /// (fewer than 6, or spread along a line narrower than 0.3 m).
  std::optional<Vec2> at(const Vec2& at) const;

 private:
  SnrExplorerOptions options_;
  std::vector<std::pair<Vec2, double>> samples_;
};

class SnrExplorer {
 public:
  explicit SnrExplorer(const SnrExplorerOptions& o = {}) : options_(o), gradient_(o) {}
  /// seed: for the random excursion used when no frontier is left.
  void reset(std::uint64_t seed);
  /// Records this step's measurement at the estimated position (call every step, any mode).
  void observe(const Vec2& position, const WirelessObservation& w) {
    gradient_.add(position, w.total_snr_db, w.outage);
  }
  /// Next exploration action. guided = false: blind frontier coverage (the loop escape), no AoA
  /// or SNR bonus.
  /// bumped: cells the unstuck move (below) must not drive into.
  Action next(RobotView& view, const CellSet& bumped, bool guided = true);
  /// The frontier goal being walked to (odometry frame), if any.
  std::optional<Vec2> goal() const;
  const SnrGradient& gradient() const { return gradient_; }
  void clear() { walker_.clear(); }

 private:
  std::optional<Vec2> choose(RobotView& view, bool guided);
  /// When the planner finds no way from where the robot stands (inside an obstacle's inflation,
  /// or boxed in by its collision marks): toward the most open direction of the map, forward once
  /// the heading is within half a turn step of it.
  Action unstuck(RobotView& view, const CellSet& bumped) const;
  SnrExplorerOptions options_;
  SnrGradient gradient_;
  GoalWalker walker_;
  Rng rng_;
  bool excursion_ = false;
  std::set<std::pair<int, int>> unreachable_;  ///< map cells of goals a walk gave up on
};

}  // namespace wdt
