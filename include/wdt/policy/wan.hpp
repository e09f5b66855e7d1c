#pragma once
/// WAN, the wireless-assisted navigation baseline of the paper's reference [5] (docs/planning.md
/// "WAN"): a learned link-state classifier on the 15 wireless features (an MLP, or a GRU whose state
/// carries the history of the episode's observations); in predicted LOS / 1-NLOS it walks the AoA
/// of a propagation path straight (turns only to correct the heading, forward moves while its map
/// shows the way free), re-acquiring another path where the followed one runs into a wall (the
/// reflection point); in predicted 2+-NLOS (or outage, or with no walkable path) frontier
/// exploration steered by the AoA and the measured SNR gradient (wdt/policy/snr_explorer.hpp);
/// a loop escape (blind frontier exploration) after a map cell has been entered 15 times.
/// mode() tells which of these produced the last command (kFollowAoa, kApproach, kExplore, kEscape).
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include "wdt/mapping/scan_matcher.hpp"
#include "wdt/nn/model.hpp"
#include "wdt/policy/explorer.hpp"
#include "wdt/policy/snr_explorer.hpp"
#include "wdt/rf/radio.hpp"

namespace wdt {

/// The link-state classifier's inputs: the first groups of the observation (wdt/sim/observation.hpp):
/// "wireless" (15), "mask" (5), "total_snr" (1).
inline constexpr std::size_t kClassifierGroups = 3;
static_assert(kObsGroups[0].name == "wireless" && kObsGroups[1].name == "mask" && kObsGroups[2].name == "total_snr");

/// The link-state classifier (models/link_state.wdtm): the kClassifierGroups input groups; output
/// "logits" (3: LOS, 1-NLOS, 2+-NLOS); recurrent state allowed (reset with the episode, stepped on
/// every observation, outage included, as wdt_train/classifier.py trains it).
struct LinkStateClassifier {
  std::shared_ptr<const Model> model;
  std::array<int, kClassifierGroups> input_slot{};
  int logits_output = -1;
};
LinkStateClassifier load_link_state_classifier(const std::filesystem::path& file);

struct WanOptions {
  int loop_visits = 15;              ///< entries of one 0.25 m cell that trigger the escape ([5])
  int escape_steps = 20;             ///< primitive actions of blind exploration after an escape
  int switch_after = 3;              ///< consecutive contrary predictions that switch follow / explore
  double clearance = 0.15;           ///< m beyond the next forward move that the map must show free
  double acquire_free = 0.75;        ///< m of free line a path's AoA needs to be taken up (re-acquired)
  double same_path_deg = 12.0;       ///< AoD difference (deg) under which two measurements are one path
  double prefer_strongest_db = 3.0;  ///< the strongest path replaces the followed one this much stronger
  int dead_end_steps = 60;           ///< actions a path that ran into a wall stays excluded (by its AoD)
  double los_check_deg = 20.0;       ///< straight: heading + AoA - tracked error within this of AoD + pi
  double los_residual_deg = 3.0;     ///< std of that residual for a LOS path (AoA and AoD noise, 2 deg each)
  /// A confirmation's target bearing: the AoA with the estimated heading fused with the AoD's
  /// reverse turned by the tracked heading error (two measurements of one line), not the AoA alone.
  bool fuse_aod_bearing = true;
  /// LOS path SNR at 1 m (dB): free-space 20 log10 d below it gives the target's distance. The
  /// radio's own link budget (Tx power + array gain - noise - Friis loss at 1 m = 62.6 dB at 28 GHz),
  /// a system constant the robot knows, not a fit to any map's field.
  double los_snr_at_1m_db = path_snr_db(RadioConfig{}, 1.0, 0.0);
  int max_detour_steps = 60;          ///< actions of a planner detour before the straight walk is tried again
  double detour_distance = 5.0;       ///< m: the planner's detour goal, toward the target estimate
  int approach_hold = 8;              ///< actions a straight confirmation keeps the approach without another
  double direct_max_distance = 12.0;  ///< m, cap of the target estimate's distance
  double direct_max_dev_deg = 60.0;   ///< steering round an obstacle on the way to the target
  double follow_max_dev_deg = 30.0;   ///< steering along a reflected path
  /// Early steering (predicted LOS): where the approach's line to the target is blocked within
  /// early_reach (m) on the map, the smallest deviation up to early_max_dev_deg whose lane (the
  /// line +- early_half_width, the robot's radius) is free that far: the robot passes furniture
  /// in sight by a few degrees instead of walking up to it and turning round it (LOS successes
  /// turned 18.6 times against the oracle's 11). 0: off.
  double early_reach = 2.0;
  double early_max_dev_deg = 30.0;
  double early_half_width = 0.15;
  /// The target estimate is the mean of the last confirmations (each: 2 deg of AoA and ~1.4 dB of
  /// SNR noise, i.e. ~16 % of the distance); a confirmation farther than target_gate_base +
  /// target_gate_share x distance from the mean starts a new one (the path changed).
  int target_window = 8;
  double target_gate_base = 0.5;
  double target_gate_share = 0.5;
  /// Through walls the SNR's distance is only an upper bound (each wall takes dB off), and it
  /// swings with the walls between: the estimate slid 5 m along the bearing as the robot walked
  /// and the route chased it. A straight path's bearing keeps pointing at the Tx, so the last
  /// bearing_window confirmations' bearing lines, once their rms angle about their mean direction
  /// reaches bearing_spread_deg, meet at it (least squares); that point replaces the SNR's
  /// distance where it lies ahead and within the SNR's bound. bearing_window 0: off.
  int bearing_window = 80;
  double bearing_spread_deg = 14.2;
  /// m: the approach keeps a heading whose straight line passes this near the target estimate
  /// (success radius - robot radius, as the oracle's tracker): every correction is a whole turn.
  double approach_miss = 0.35;
  /// No progress: an approach that has not come progress_distance nearer the target estimate in
  /// progress_steps actions (a wall between, the straight walk and the short detour swapping in
  /// front of it) plans a route to the estimate itself, through unexplored cells, and walks it
  /// without the straight walk for up to route_steps actions (40: turning to face a target behind
  /// takes up to 18 turns, going round furniture ~20 more).
  int progress_steps = 40;
  double progress_distance = 0.5;
  int route_steps = 200;
  double route_unknown_cost = 4.0;  ///< the route's cost per metre of unexplored cells (detour: 2)
  /// The detour's and the route's planner walkers (LocalPlannerOptions lookahead and
  /// miss_tolerance, as V-SLAM's): with the defaults (1 m, 0) 3 of 4 of their actions were turns.
  double walker_lookahead = 2.5;
  double walker_miss = 0.12;
  /// Actions the approach (the AoA following) stays off after it could not act: the other modes
  /// get that long, instead of one step each way (turning back and forth).
  int approach_pause = 20;
  /// The detour's obstacle threshold where the planner finds no way at the usual one (0.5): cells
  /// the depth fan saw occupied only a hit or two (a door seen at a glancing angle, a smeared
  /// jamb) closed the robot's room on the planner's map, and the approach gave up every 20
  /// actions in one corner (N:7 seed 0: 40 hand-overs to the exploration and back). 0: off.
  double lax_obstacle_threshold = 0.9;
  /// m: the lax detour's inflation (the usual one is the robot's radius, 0.15). Walls the depth fan
  /// smeared by a cell left a door two cells wide on the map, and the usual inflation closes both
  /// (the approach gave up at J:5 seed 0's door and N:5 seed 11's for the whole episode, 42 and 52
  /// hand-overs): below half a cell only the occupied cells themselves block. Negative: the usual.
  double lax_inflation_radius = 0.1;
  /// Correct the odometry by matching each depth fan against the fans before it (the scan
  /// matcher V-SLAM uses): turning in place piles up 1.5 deg of heading noise per action, and a
  /// smeared map closes the way round a wall.
  bool localize = true;
  ScanMatcherOptions matcher;
  SnrExplorerOptions explore;
};

/// The point nearest (least squares) to the lines through each position along its bearing (rad)
/// + rotation, once more without the lines far off or pointing away from the first solution;
/// nullopt while the lines' rms angle about their mean direction is below min_spread (rad): a
/// walk along the bearing does not fix the distance.
std::optional<Vec2> intersect_bearings(std::span<const std::pair<Vec2, double>> lines, double rotation,
                                       double min_spread);

/// The inverse-variance weighted mean of two measurements a and b of one angle (rad), taken across
/// the +-pi wrap; its variance is var_a var_b / (var_a + var_b).
double fuse_angles(double a, double var_a, double b, double var_b);

class WanNavigator final : public Navigator {
 public:
  explicit WanNavigator(std::shared_ptr<const LinkStateClassifier> classifier, WanOptions options = {});
  const std::string& name() const override { return name_; }
  static constexpr bool kNeedsMap = true;  ///< the world builds the OctoMap map every step
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;
  NavMode mode() const override { return mode_; }
  int replans() const override { return replans_; }
  /// Predicted link state of an observation (0, 1, 2); outage reads 2.
  int classify(const WirelessObservation& w);
  /// The classifier's logits of the last classify() call (LOS, 1-NLOS, 2+-NLOS).
  std::span<const float> last_logits() const;
  /// Times the loop escape started this episode.
  int escapes() const { return escapes_; }
  /// Forwards replaced by a turn this episode because the map held the way ahead as occupied.
  int guarded_forwards() const { return guarded_forwards_; }
  /// Estimates the scan matcher moved this episode.
  int corrections() const { return matcher_.corrections(); }
  /// The approach's target estimate (odometry frame; meaningful once a path was confirmed straight).
  const Vec2& target_estimate() const { return approach_target_; }
  /// No-progress routes started this episode.
  int routes() const { return routes_; }
  /// Detours walked on the lax obstacle threshold this episode (the usual planner found no way).
  int lax_detours() const { return lax_detours_; }
  /// The detour's planner (with the collision overlay of the episode), for tests to replay it.
  LocalPlanner& detour_planner() { return detour_.planner(); }

 private:
  /// The next primitive before the guard against known obstacles (act() applies it).
  Action decide(RobotView& view);
  /// Approach (the strongest path came straight from the Tx): toward the target estimate in a
  /// straight line, or the planner's way round where the line is blocked; nullopt once there.
  std::optional<Action> approach(RobotView& view);
  /// One primitive along a walkable reflected path's AoA, re-acquiring another where the followed
  /// one runs into a wall; nullopt when no path can be walked.
  std::optional<Action> follow_paths(RobotView& view);
  /// One primitive toward a relative AoA: turn, or forward while the map shows the way free,
  /// steering by up to max_dev round what blocks it; nullopt when every such heading is blocked.
  /// keep: heading error (rad) left alone, at least 3/4 of a turn step.
  std::optional<Action> walk_heading(RobotView& view, const MapView& map, double aoa, double max_dev,
                                     double keep = 0.0, double reach = 0.0);
  /// Adds a confirmation's target position (odometry frame) to the running estimate.
  void fuse_target(const Vec2& from, const Vec2& measured, int step);
  /// Index of the path to follow: the one followed so far (matched by AoD) unless the strongest is
  /// much stronger, else the strongest walkable one; -1 when none is.
  int choose_path(RobotView& view, const MapView& map);
  bool walkable(const MapView& map, const Pose2& pose, double aoa, double distance) const;
  /// Ends the detour in progress, usual or lax.
  void clear_detours();
  /// The robot-wide lane along the AoA is free for distance (early steering).
  bool lane_walkable(const MapView& map, const Pose2& pose, double aoa, double distance) const;
  /// The heading (relative) nearest the AoA, at most max_dev off it, whose line the map shows free.
  std::optional<double> steer(const MapView& map, const Pose2& pose, double aoa, double max_dev, double look,
                              double reach);
  /// Where the target is when the strongest path comes straight: along its AoA, at the distance
  /// its SNR gives (at most direct_max_distance), inside the map.
  /// m: the distance free space gives the strongest path's SNR (an upper bound through walls).
  double snr_distance(const WirelessObservation& w) const;
  Vec2 direct_target(const Pose2& pose, const WirelessObservation& w, const GridSpec& spec) const;
  /// The planner's goal round what blocks the line to the target: toward it, detour_distance away.
  Vec2 detour_goal(const Pose2& pose, const GridSpec& spec) const;
  /// True when the strongest path arrives straight from the Tx (and the heading error it tracks).
  bool confirm_straight(const Pose2& pose, const WirelessObservation& w);
  std::string name_ = "wan";
  std::shared_ptr<const LinkStateClassifier> classifier_;
  WanOptions options_;
  Evaluator evaluator_;
  ModelState state_;
  std::vector<std::vector<float>> outputs_;
  std::vector<float*> output_ptrs_;
  GoalWalker detour_;        ///< approach: the planner's way to the target round what blocks the AoA
  GoalWalker route_;         ///< no progress: the planner's way to the estimate, unexplored cells dearer
  GoalWalker lax_detour_;    ///< the detour where detour_ finds no way: cells seen occupied once pass
  int lax_detours_ = 0;
  SnrExplorer explorer_;
  ScanMatcher matcher_;
  std::map<std::pair<int, int>, int> visits_;      ///< entries per 0.25 m cell (odometry frame)
  CellSet bumped_cells_;                           ///< map cells a forward move bumped into
  std::vector<std::pair<double, int>> dead_ends_;  ///< AoD of a path that ran into a wall, until step
  std::optional<double> followed_aod_;             ///< the followed path, by its AoD (world, rad)
  int detour_steps_ = 0;                           ///< actions of the current detour
  Vec2 approach_target_{0.0, 0.0};                 ///< odometry frame: the target estimate of the approach
  int approach_until_ = 0;                         ///< step until which the approach holds
  std::vector<std::pair<Vec2, double>> bearings_;  ///< confirmations: position and bearing (odometry frame)
  int target_samples_ = 0;                         ///< confirmations in the running target estimate
  double best_distance_ = 0.0;                     ///< nearest the approach came to the estimate ...
  int best_step_ = 0;                              ///< ... at this step
  int route_left_ = 0;                             ///< actions left on the no-progress route
  int approach_pause_until_ = 0;                   ///< the approach is off until this step
  int follow_pause_until_ = 0;                     ///< the AoA following is off until this step
  int last_confirm_step_ = 0;                      ///< step of the last straight confirmation
  int routes_ = 0;
  double heading_error_ = 0.0;                     ///< rad, estimated minus true heading, from confirmed LOS
  double heading_error_var_ = 0.0;                 ///< its variance, rad^2
  double straight_bearing_ = 0.0;  ///< rad, odometry frame: the last confirmation's target bearing
  double steer_dev_ = 0.0;  ///< rad off the followed AoA the robot steers (round an obstacle)
  std::pair<int, int> last_cell_{0, 0};
  bool have_cell_ = false;
  int escape_left_ = 0;
  int escapes_ = 0;
  int guarded_forwards_ = 0;
  int replans_ = 0;
  int last_turn_ = 0;       ///< +1 left, -1 right, 0: the last follow action was no turn
  bool following_ = false;  ///< AoA following (predicted LOS / 1-NLOS) vs exploration
  bool have_mode_ = false;
  int link_state_ = 0;      ///< the classifier's prediction this step
  int streak_ = 0;          ///< consecutive predictions contrary to the current mode
  NavMode mode_ = NavMode::kExplore;
};

}  // namespace wdt
