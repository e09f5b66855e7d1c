#pragma once
/// A learned policy (PIRL, NPRL, ablations) running exported weights (`.wdtm`) in the Eigen
/// runtime. The contract with the trainer (tools/train_py/README.md): the input groups of
/// wdt/sim/observation.hpp (kObsGroups: wireless 15, mask 5, total_snr 1, pose 3, prev 2), written
/// by the same write_observation as the vector environment's; output "logits" over K relative
/// headings (metadata "heading_bins", bin k -> heading_of_bin(k, K) relative to the estimated
/// heading); GRU state reset at episode start; the argmax is executed as a decision step (the
/// local planner walks a subgoal along it).
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "wdt/nn/model.hpp"
#include "wdt/policy/navigator.hpp"
#include "wdt/sim/observation.hpp"

namespace wdt {

/// The observation groups of one robot, laid out as the vector environment's rows.
struct PolicyInputs {
  std::array<float, obs_group(ObsGroup::kWireless).size> wireless{};
  std::array<float, obs_group(ObsGroup::kMask).size> mask{};
  std::array<float, obs_group(ObsGroup::kTotalSnr).size> total_snr{};
  std::array<float, obs_group(ObsGroup::kPose).size> pose{};
  std::array<float, obs_group(ObsGroup::kPrev).size> prev{};
  /// Group pointers in ObsGroup order.
  ObservationRow rows() { return {wireless.data(), mask.data(), total_snr.data(), pose.data(), prev.data()}; }
};
/// Reads the robot's senses and last commands, as VecEnv does for its observation rows.
PolicyInputs policy_inputs(const RobotView& view);

/// Checks that `model` (read from `file`) has exactly these input groups with these sizes and
/// returns, per group in the given order, its index among the model's inputs. Throws Error naming
/// the file and the group otherwise.
std::vector<int> bind_input_groups(const Model& model, std::span<const ObsGroupSpec> groups, const std::string& file);

/// A loaded policy: the model plus what the navigator needs from its metadata.
struct LearnedPolicy {
  std::shared_ptr<const Model> model;
  int heading_bins = 24;
  int logits_output = -1;
  std::array<int, kObsGroupCount> input_slot{};  ///< model input index of each ObsGroup
};
/// Loads and checks a policy file: the observation groups with the right sizes, a "logits" output
/// of heading_bins. Throws Error naming the file and the problem.
LearnedPolicy load_learned_policy(const std::filesystem::path& file);

class LearnedNavigator final : public Navigator {
 public:
  /// Its headings are decision steps: the world's DecisionExecutor plans them on the robot's map.
  static constexpr bool kNeedsMap = true;
  LearnedNavigator(std::string name, LearnedPolicy policy);
  const std::string& name() const override { return name_; }
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;

 private:
  std::string name_;
  LearnedPolicy policy_;
  Evaluator evaluator_;
  ModelState state_;
  std::vector<std::vector<float>> outputs_;  ///< one buffer per model output
  std::vector<float*> output_ptrs_;
};

}  // namespace wdt
