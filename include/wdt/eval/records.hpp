#pragma once
/// What the benchmark runner records: one EpisodeRecord per (method, map, target, seed), optional
/// per-step states for telemetry, and run progress. Plain data, shared by eval (metrics, reports)
/// and telemetry (LCM). Poses are world frame (m, rad); the estimate is in the odometry frame
/// anchored at the true start pose, so both are directly comparable.
#include <algorithm>
#include <array>
#include <limits>
#include <cstdint>
#include <string>
#include <vector>

#include "wdt/geometry/types.hpp"
#include "wdt/sim/observation.hpp"

namespace wdt {

/// Identifies one episode. Seeds are 0-based.
struct EpisodeKey {
  std::string method;   ///< navigator name: "oracle", "wan", "vslam", "pirl", ...
  std::string map;      ///< map name, "P"
  int target_id = 0;    ///< 1..10
  int seed = 0;         ///< repeat index
  int model = 0;        ///< which of the method's model files (its training seeds), 0-based; 0 if one
  bool operator==(const EpisodeKey&) const = default;
};

/// Navigator modes counted by the anatomy, in the order of NavMode (wdt/policy/navigator.hpp).
inline constexpr int kNavModeCount = 7;
/// Column names of the modes: "policy", "follow_aoa", "explore", "escape", "approach", "track",
/// "look_around".
inline constexpr std::array<const char*, kNavModeCount> kNavModeNames = {
    "policy", "follow_aoa", "explore", "escape", "approach", "track", "look_around"};

/// What an episode's actions were (docs/metrics.md, "Episode anatomy"). Every group adds up to
/// the episode's actions: forwards + turns, the mode counts, and the link-state counts.
struct EpisodeAnatomy {
  int forwards = 0;           ///< forward actions, blocked ones included
  int turns = 0;              ///< left and right turns
  int blocked_forwards = 0;   ///< forwards that collided (the record's collisions)
  int decisions = 0;          ///< decision steps (heading commands: subgoals walked by the world)
  int commands = 0;           ///< commands the navigator returned (primitive or heading)
  int replans = 0;            ///< the navigator's own count (Navigator::replans)
  int mode_switches = 0;      ///< commands whose mode differs from the previous command's
  std::array<int, kNavModeCount> mode_actions{};  ///< primitive actions spent in each NavMode
  std::array<int, 3> link_actions{};  ///< primitive actions ending in true LOS / 1-NLOS / 2+-NLOS
};

/// Outcome of one episode.
struct EpisodeRecord {
  EpisodeKey key;
  int category = 0;          ///< 0 LOS, 1 1-NLOS, 2 2+-NLOS (the target's category from the map file)
  bool success = false;      ///< reached within 0.5 m before the horizon
  int actions = 0;           ///< primitive actions taken (F, L and R all count)
  int fewest_actions = 0;    ///< fewest primitive actions possible from the start (NPL denominator)
  int collisions = 0;        ///< forward moves blocked (= anatomy.blocked_forwards)
  double final_distance = 0; ///< m, true pose to target at the end
  double wall_seconds = 0;   ///< time the episode took to simulate
  EpisodeAnatomy anatomy;
  std::vector<Pose2> true_path;       ///< true poses, one per primitive action (+ start)
  std::vector<Pose2> estimated_path;  ///< odometry estimates, same length
};

/// NPL of one episode (docs/metrics.md): actions / fewest_actions; a failure counts the actions it
/// took. NaN when fewest_actions is 0 (the runner never records that).
inline double episode_npl(const EpisodeRecord& r) {
  return r.fewest_actions > 0 ? static_cast<double>(r.actions) / r.fewest_actions
                              : std::numeric_limits<double>::quiet_NaN();
}
/// SPL term of one episode: S * l / max(p, l), l = fewest actions, p = actions taken (1 for a
/// success that needed no action).
inline double episode_spl(const EpisodeRecord& r) {
  if (!r.success) return 0.0;
  const int denom = std::max(r.actions, r.fewest_actions);
  return denom > 0 ? static_cast<double>(r.fewest_actions) / denom : 1.0;
}

/// One primitive step, for live telemetry.
struct StepState {
  EpisodeKey key;
  int step = 0;                       ///< primitive action index within the episode
  Pose2 true_pose;                    ///< after the action
  Pose2 estimated_pose;               ///< after the action
  int action = 0;                     ///< 0 F, 1 L, 2 R
  std::array<float, kWirelessFeatures> wireless{};  ///< WirelessObservation::features (wdt/sim/observation.hpp)
  int n_paths = 0;                    ///< valid paths among the 5
  int link_state = 2;                 ///< true link state at the true pose (0, 1, 2)
  bool outage = false;
  /// What each of the true channel's strongest paths at the true cell went through (the paths the
  /// observation's features are drawn from, in the same order).
  std::array<std::uint8_t, 5> reflections{}, transmissions{}, diffractions{};
};

/// One primitive action of an episode as the explain tool writes it (BenchConfig::on_primitive).
struct PrimitiveState {
  EpisodeKey key;
  int step = 0;               ///< 1-based primitive action index
  int command = 0;            ///< 1-based index of the navigator's command this action belongs to
  int action = 0;             ///< 0 F, 1 L, 2 R
  bool decision = false;      ///< part of a decision step (heading command)
  int mode = 0;               ///< NavMode of the command
  Pose2 true_pose, estimated_pose;  ///< after the action
  int link_state = 2;         ///< true link state at the true pose after the action
  bool collided = false;      ///< a blocked forward
  /// Path 1 of the observation the robot last sensed (refreshed when a command ends): SNR in dB
  /// and AoA relative to the robot's heading in rad; NaN when the observation has no path.
  float snr1_db = 0.0f, aoa1_rad = 0.0f;
  double distance_to_target = 0;  ///< m, true position to target
};

/// Progress of a whole run.
struct RunProgress {
  std::int64_t done = 0;      ///< episodes finished
  std::int64_t total = 0;     ///< episodes planned
  double elapsed_s = 0;
  double rate_per_s = 0;      ///< episodes per second so far
  double eta_s = 0;           ///< estimated seconds left
};

}  // namespace wdt
