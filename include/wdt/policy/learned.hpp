#pragma once
/// A learned policy (PIRL, NPRL, ablations) running exported weights (`.wdtm`) in the Eigen
/// runtime. The contract with the trainer (tools/train_py/README.md): the input groups of
/// wdt/sim/observation.hpp (kObsGroups: wireless 15, mask 5, total_snr 1, pose 3, prev 2 and, for
/// a model that has it, local_map [2, 32, 32]), written by the same write_observation and
/// write_local_map as the vector environment's; output "logits" over K relative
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
  std::array<float, obs_group(ObsGroup::kLocalMap).size> local_map{};
  std::array<float, obs_group(ObsGroup::kBearings).size> bearings{};
  /// Group pointers in ObsGroup order.
  ObservationRow rows() {
    return {wireless.data(), mask.data(), total_snr.data(), pose.data(), prev.data(), local_map.data(),
            bearings.data()};
  }
};
/// Reads the robot's senses and last commands, as VecEnv does for its observation rows.
PolicyInputs policy_inputs(const RobotView& view);

/// Checks that `model` (read from `file`) has exactly these input groups with these sizes and
/// returns, per group in the given order, its index among the model's inputs. Groups from
/// position `required` on are optional: a model without them gets -1 there. Throws Error naming
/// the file and the group otherwise (a missing required group, a wrong size, an unknown input).
std::vector<int> bind_input_groups(const Model& model, std::span<const ObsGroupSpec> groups, const std::string& file,
                                   std::size_t required = static_cast<std::size_t>(-1));

/// A loaded policy: the model plus what the navigator needs from its metadata.
struct LearnedPolicy {
  std::shared_ptr<const Model> model;
  int heading_bins = 24;
  int logits_output = -1;
  std::array<int, kObsGroupCount> input_slot{};  ///< model input index of each ObsGroup, -1 if unused
  bool uses_map() const { return input_slot[static_cast<std::size_t>(ObsGroup::kLocalMap)] >= 0; }
};
/// Loads and checks a policy file: the observation groups with the right sizes (local_map
/// optional: the models trained before it run without), a "logits" output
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
  std::vector<const float*> input_ptrs_;  ///< one per model input, in the model's order
};

}  // namespace wdt
