#pragma once
/// WAN, the wireless-assisted navigation baseline of the paper's reference [5]: a learned link-state
/// classifier on the 15 wireless features (an MLP, or a GRU whose state carries the history of the
/// episode's observations); in predicted LOS / 1-NLOS a subgoal 0.6 m along the strongest path's AoA
/// (optionally a straight AoA walk in LOS, WanOptions::straight_los); in predicted 2+-NLOS (or
/// outage) frontier exploration; a loop escape after a map cell has been entered 15 times.
/// mode() tells which of these produced the last command (kFollowAoa, kExplore, kEscape).
#include <map>
#include <memory>
#include <set>
#include <span>

#include "wdt/nn/model.hpp"
#include "wdt/policy/explorer.hpp"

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
  double subgoal_distance = 0.6;   ///< m along the AoA ([5])
  int max_steps_per_subgoal = 12;
  int loop_visits = 15;            ///< visits of one cell that trigger the escape ([5])
  int escape_steps = 20;           ///< primitive actions of exploration after an escape
  int switch_after = 3;            ///< consecutive contrary predictions that switch follow / explore
  /// Predicted LOS: walk the AoA straight (turn, then forward while the map shows the way free) instead
  /// of [5]'s 0.6 m subgoals. Off by default: on P..U x 3 it cut the LOS NPL of successes from 3.1 to
  /// 1.8 but lost 1-NLOS / 2+-NLOS successes (0.69 -> 0.54, 0.29 -> 0.13) to misclassified LOS.
  bool straight_los = false;
  int straight_after = 4;   ///< consecutive LOS predictions before the straight walk
  double clearance = 0.15;  ///< m beyond the next forward move that the map must show free
};

class WanNavigator final : public Navigator {
 public:
  explicit WanNavigator(std::shared_ptr<const LinkStateClassifier> classifier, WanOptions options = {});
  const std::string& name() const override { return name_; }
  static constexpr bool kNeedsMap = true;  ///< the world builds the OctoMap map every step
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;
  NavMode mode() const override { return mode_; }
  /// Predicted link state of an observation (0, 1, 2); outage reads 2.
  int classify(const WirelessObservation& w);
  /// The classifier's logits of the last classify() call (LOS, 1-NLOS, 2+-NLOS).
  std::span<const float> last_logits() const;

 private:
  /// One primitive toward the AoA (turn, forward, or a planner detour), nullopt when blocked.
  std::optional<Action> follow_aoa(RobotView& view);
  /// One primitive toward a 0.6 m subgoal along the AoA ([5]), nullopt when blocked.
  std::optional<Action> follow_subgoals(RobotView& view);
  std::string name_ = "wan";
  std::shared_ptr<const LinkStateClassifier> classifier_;
  WanOptions options_;
  Evaluator evaluator_;
  ModelState state_;
  std::vector<std::vector<float>> outputs_;
  std::vector<float*> output_ptrs_;
  GoalWalker aoa_walker_;      ///< LOS: detours round what blocks the AoA (snapped subgoals)
  GoalWalker subgoal_walker_;  ///< 1-NLOS: subgoals along the AoA
  FrontierExplorer explorer_;
  std::map<std::pair<int, int>, int> visits_;
  std::set<std::pair<int, int>> bumped_cells_;  ///< map cells a straight LOS walk bumped into  ///< entries
                                                ///< per 0.25 m cell (odometry frame)
  std::pair<int, int> last_cell_{0, 0};
  bool have_cell_ = false;
  int escape_left_ = 0;
  int los_streak_ = 0;      ///< consecutive LOS predictions
  int last_turn_ = 0;       ///< +1 left, -1 right, 0: the last follow action was no turn
  bool following_ = false;  ///< AoA following (predicted LOS / 1-NLOS) vs exploration
  bool have_mode_ = false;
  int streak_ = 0;          ///< consecutive predictions contrary to the current mode
  NavMode mode_ = NavMode::kExplore;
};

}  // namespace wdt
