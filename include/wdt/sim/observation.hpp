#pragma once
/// The observation and reward-ingredient contract, defined once (docs/simulator.md). The vector
/// environment writes it, the learned navigator and WAN's classifier read it, the telemetry labels
/// it, and the Python side (wdt.OBS_GROUPS, wdt.OBS_FIELDS, wdt.ING) builds every index from it.
/// Changing a value here changes the input layout of every exported model (.wdtm).
#include <array>
#include <cstddef>
#include <string_view>

#include "wdt/geometry/types.hpp"
#include "wdt/rf/channel.hpp"

namespace wdt {

struct WirelessObservation;

/// Number of wireless features: 5 AoA, 5 AoD, 5 SNR (the paper's W(p), path order strongest first).
inline constexpr int kWirelessFeatures = 3 * kMaxPaths;

/// The robot's own map as the policy sees it (group local_map, written by write_local_map in
/// wdt/sim/local_map.hpp): an egocentric crop of kLocalMapCells x kLocalMapCells cells of
/// kLocalMapCell m (8 m x 8 m) around the pose *estimate*, rotated to the estimated heading,
/// channels occupied / known-free, each 0 or 1 (unknown: both 0). Layout [C, H, W] row-major
/// (PyTorch's NCHW without N): out[c * S * S + i * S + j], row i = 0 farthest ahead, column j = 0
/// farthest to the left; the cell (i, j) centre lies at ((S/2 - 0.5 - i) d ahead,
/// (S/2 - 0.5 - j) d left) of the estimate, so the robot sits at the corner of the four middle cells.
inline constexpr int kLocalMapChannels = 2;
inline constexpr int kLocalMapCells = 32;
inline constexpr double kLocalMapCell = 0.25;
inline constexpr int kLocalMapFeatures = kLocalMapChannels * kLocalMapCells * kLocalMapCells;

/// Features of group bearings: the unit vector (cos, sin) of every angle of the vector groups.
/// An angle read as a number is a poor input for choosing among headings: "turn toward the
/// AoA" is a periodic bump in it, which a tanh layer has to carve, while in (cos, sin) the
/// score of heading bin k, cos(theta_k - AoA) = cos theta_k cos AoA + sin theta_k sin AoA, is
/// linear. Derived from the other groups only (nothing new is sensed).
inline constexpr int kBearingFeatures = 4 * kMaxPaths + 4;

/// Observation groups, in the order of the policy's inputs (one VecEnv array and one .wdtm input
/// group each).
enum class ObsGroup : int { kWireless = 0, kMask, kTotalSnr, kPose, kPrev, kLocalMap, kBearings };
inline constexpr int kObsGroupCount = 7;

struct ObsGroupSpec {
  std::string_view name;  ///< VecEnv array, Python dict key and .wdtm input name
  int size;               ///< features per env
  int channels = 0;       ///< map groups: [channels, cells, cells] (size = channels cells^2); 0 = a vector
  int cells = 0;
};
inline constexpr std::array<ObsGroupSpec, kObsGroupCount> kObsGroups{{
    {"wireless", kWirelessFeatures},
    {"mask", kMaxPaths},
    {"total_snr", 1},
    {"pose", 3},
    {"prev", 2},
    {"local_map", kLocalMapFeatures, kLocalMapChannels, kLocalMapCells},
    {"bearings", kBearingFeatures},
}};
/// The groups every learned policy reads; local_map and bearings are optional (models trained
/// without a map or without the unit vectors).
inline constexpr int kRequiredObsGroups = 5;
constexpr const ObsGroupSpec& obs_group(ObsGroup g) { return kObsGroups[static_cast<std::size_t>(g)]; }

/// Offsets inside the groups.
namespace obs {
inline constexpr int kAoa = 0;                  ///< wireless: AoA of paths 1..5, rad, robot frame
inline constexpr int kAod = kMaxPaths;          ///< wireless: AoD of paths 1..5, rad, world azimuth at the Tx
inline constexpr int kSnr = 2 * kMaxPaths;      ///< wireless: SNR of paths 1..5, dB
inline constexpr int kPoseX = 0;                ///< pose: m ahead of the start pose (estimate)
inline constexpr int kPoseY = 1;                ///< pose: m left of the start pose (estimate)
inline constexpr int kPosePhi = 2;              ///< pose: rad, heading relative to the start, wrapped
inline constexpr int kPrevAction = 0;           ///< prev: last primitive action (kNoAction, 0 F, 1 L, 2 R)
inline constexpr int kPrevHeading = 1;          ///< prev: last decision heading, rad (0 if none)
inline constexpr int kNoAction = -1;            ///< prev[kPrevAction] before the first action
inline constexpr int kLocalOccupied = 0;        ///< local_map: channel 0, occupied (explored, p > 0.5)
inline constexpr int kLocalFree = kLocalMapCells * kLocalMapCells;  ///< local_map: channel 1, known free
inline constexpr int kAoaCos = 0;               ///< bearings: cos AoA of paths 1..5 (0 where the mask is 0)
inline constexpr int kAoaSin = kMaxPaths;       ///< bearings: sin AoA of paths 1..5 (0 where the mask is 0)
inline constexpr int kAodCos = 2 * kMaxPaths;   ///< bearings: cos AoD of paths 1..5 (0 where the mask is 0)
inline constexpr int kAodSin = 3 * kMaxPaths;   ///< bearings: sin AoD of paths 1..5 (0 where the mask is 0)
inline constexpr int kPhiCos = 4 * kMaxPaths;   ///< bearings: cos, then sin, of pose phi
inline constexpr int kPrevHeadingCos = 4 * kMaxPaths + 2;  ///< bearings: cos, then sin, of prev's last heading
}  // namespace obs

/// A named run of features inside a group (what the Python side turns into slices).
struct ObsField {
  std::string_view name;
  ObsGroup group;
  int offset;
  int size;
  std::string_view unit;
};
inline constexpr std::array<ObsField, 18> kObsFields{{
    {"aoa", ObsGroup::kWireless, obs::kAoa, kMaxPaths, "rad, relative to the robot's heading, CCW positive"},
    {"aod", ObsGroup::kWireless, obs::kAod, kMaxPaths, "rad, world azimuth leaving the Tx"},
    {"snr", ObsGroup::kWireless, obs::kSnr, kMaxPaths, "dB"},
    {"valid", ObsGroup::kMask, 0, kMaxPaths, "1 for a detected path"},
    {"total_snr", ObsGroup::kTotalSnr, 0, 1, "dB, -100 in outage"},
    {"x", ObsGroup::kPose, obs::kPoseX, 1, "m ahead of the start (odometry estimate)"},
    {"y", ObsGroup::kPose, obs::kPoseY, 1, "m left of the start (odometry estimate)"},
    {"phi", ObsGroup::kPose, obs::kPosePhi, 1, "rad from the start heading, wrapped to (-pi, pi]"},
    {"last_action", ObsGroup::kPrev, obs::kPrevAction, 1, "-1 none, 0 F, 1 L, 2 R"},
    {"last_heading", ObsGroup::kPrev, obs::kPrevHeading, 1, "rad, the last decision heading (0 if none)"},
    {"occupied", ObsGroup::kLocalMap, obs::kLocalOccupied, kLocalMapCells * kLocalMapCells,
     "1 where the robot's map holds an obstacle (egocentric crop, [S, S])"},
    {"free", ObsGroup::kLocalMap, obs::kLocalFree, kLocalMapCells * kLocalMapCells,
     "1 where the robot's map holds known free space (egocentric crop, [S, S])"},
    {"aoa_cos", ObsGroup::kBearings, obs::kAoaCos, kMaxPaths, "cos of aoa, 0 where valid is 0"},
    {"aoa_sin", ObsGroup::kBearings, obs::kAoaSin, kMaxPaths, "sin of aoa, 0 where valid is 0"},
    {"aod_cos", ObsGroup::kBearings, obs::kAodCos, kMaxPaths, "cos of aod, 0 where valid is 0"},
    {"aod_sin", ObsGroup::kBearings, obs::kAodSin, kMaxPaths, "sin of aod, 0 where valid is 0"},
    {"phi_unit", ObsGroup::kBearings, obs::kPhiCos, 2, "(cos, sin) of phi"},
    {"last_heading_unit", ObsGroup::kBearings, obs::kPrevHeadingCos, 2, "(cos, sin) of last_heading"},
}};

/// One env's observation: a pointer to the start of each group's row, indexed by ObsGroup.
using ObservationRow = std::array<float*, kObsGroupCount>;

/// Writes one env's vector groups (all but local_map, which write_local_map fills) from what the
/// robot senses and commanded: its wireless measurement, its pose estimate relative to the start
/// and its last action and decision heading, and their bearings.
void write_observation(const WirelessObservation& wireless, const Pose2& estimate_from_start, int last_action,
                       double last_heading, const ObservationRow& out);

/// Heading of decision bin k of K (the learned policies' action): wrap(2 pi k / K) relative to the
/// estimated heading, in (-pi, pi] (so bin K/2 is +pi), rounded to float32 as the vector
/// environment receives it. The trainer (wdt.heading_of_bin) and the learned navigator both use
/// it, so the heading a policy chose reads the same in `prev` in training and in the benchmark.
/// Throws Error unless bins >= 1 and 0 <= k < bins.
float heading_of_bin(int k, int bins);

/// Reward ingredients of one step, column order of the [N, K] array (kRewardColumns = K).
/// "Before" is the state the step started from (time t), "after" the state it ended in (t+1).
enum RewardColumn : int {
  kRewDistEuclid = 0,   ///< m, |p_t - target| - |p_{t+1} - target| (true positions; > 0 = closer)
  kRewDistGeodesic,     ///< m, geodesic(t) - geodesic(t+1) (0 if either is inf)
  kRewLinkIncrease,     ///< max(0, l_{t+1} - l_t), true link states (outage reads 2)
  kRewAoaError,         ///< rad^2, wrap(Omega_hat - Omega_rx_1,t)^2; 0 where the mask is 0
  kRewAoaMask,          ///< 1 if l_t != 2 and not outage at t
  kRewAscentError,      ///< rad^2, wrap(Omega_hat - nu_t)^2; 0 where the mask is 0
  kRewAscentMask,       ///< 1 if nu_t is not NaN (a stronger neighbour exists) at t
  kRewSuccess,          ///< 1 if the step ended within success_radius of the target
  kRewCollision,        ///< 1 if any forward move of the step was blocked
  kRewPrimitives,       ///< primitive actions taken in the step (1, or 0..k for a decision)
  kRewLinkState,        ///< l_{t+1}
  kRewBlocked,          ///< 1 if a decision step's heading was blocked on the robot's map (only the
                        ///< minimal action, one turn toward it, ran; wdt/sim/decision_executor.hpp)
  kRewardColumns
};

/// Column names (wdt.REWARD_COLUMNS, wdt.ING), in RewardColumn order.
inline constexpr std::array<std::string_view, kRewardColumns> kRewardColumnNames{
    "dist_euclid", "dist_geodesic", "link_increase", "aoa_error", "aoa_mask", "ascent_error",
    "ascent_mask", "success",       "collision",     "primitives", "link_state",
    "blocked"};

}  // namespace wdt
