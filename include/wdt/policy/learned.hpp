#pragma once
/// A learned policy (PIRL, NPRL, ablations) running exported weights (`.wdtm`) in the Eigen
/// runtime. The contract with the trainer (tools/train_py/README.md): input groups "wireless"
/// (15), "mask" (5), "total_snr" (1), "pose" (3), "prev" (2), exactly as the vector environment
/// writes them; output "logits" over K relative headings (metadata "heading_bins", bin k ->
/// wrap(2 pi k / K) relative to the estimated heading); GRU state reset at episode start; the
/// argmax is executed as a decision step (the local planner walks a subgoal along it).
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "wdt/nn/model.hpp"
#include "wdt/policy/navigator.hpp"

namespace wdt {

/// The five input groups, as the vector environment lays them out for one env.
struct PolicyInputs {
  std::array<float, 15> wireless{};
  std::array<float, 5> mask{};
  std::array<float, 1> total_snr{};
  std::array<float, 3> pose{};
  std::array<float, 2> prev{};
};
/// Reads the robot's senses from a world, as VecEnv does for its observation rows.
PolicyInputs policy_inputs(const World& world);

/// One observation group a navigator feeds a model: its name and feature count.
struct InputGroupSpec {
  const char* name;
  int size;
};
/// Checks that `model` (read from `file`) has exactly these input groups with these sizes and
/// returns, per group in the given order, its index among the model's inputs. Throws Error naming
/// the file and the group otherwise.
std::vector<int> bind_input_groups(const Model& model, std::span<const InputGroupSpec> groups, const std::string& file);

/// A loaded policy: the model plus what the navigator needs from its metadata.
struct LearnedPolicy {
  std::shared_ptr<const Model> model;
  int heading_bins = 24;
  int logits_output = -1;
  std::array<int, 5> input_slot{};  ///< model input index of wireless, mask, total_snr, pose, prev
};
/// Loads and checks a policy file: the five input groups with the right sizes, a "logits" output
/// of heading_bins. Throws Error naming the file and the problem.
LearnedPolicy load_learned_policy(const std::filesystem::path& file);

class LearnedNavigator final : public Navigator {
 public:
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
