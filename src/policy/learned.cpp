#include "wdt/policy/learned.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "wdt/core/error.hpp"

namespace wdt {

PolicyInputs policy_inputs(const World& world) {
  PolicyInputs in;
  const WirelessObservation& w = world.wireless();
  std::copy(w.features.begin(), w.features.end(), in.wireless.begin());
  std::copy(w.mask.begin(), w.mask.end(), in.mask.begin());
  in.total_snr[0] = w.total_snr_db;
  const Pose2 p = world.estimated_pose_from_start();
  in.pose = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.phi)};
  in.prev = {static_cast<float>(world.last_action()), static_cast<float>(world.last_heading())};
  return in;
}

LearnedPolicy load_learned_policy(const std::filesystem::path& file) {
  LearnedPolicy p;
  p.model = load_model(file);
  const std::string src = file.string();
  static constexpr const char* kNames[5] = {"wireless", "mask", "total_snr", "pose", "prev"};
  static constexpr int kSizes[5] = {15, 5, 1, 3, 2};
  if (p.model->inputs().size() != 5) throw Error(src, "inputs", "a policy needs exactly the 5 groups wireless, mask, total_snr, pose, prev");
  for (int i = 0; i < 5; ++i) {
    const int idx = p.model->input_index(kNames[i]);
    if (idx < 0) throw Error(src, "inputs", std::string("missing input group '") + kNames[i] + "'");
    if (p.model->inputs()[static_cast<std::size_t>(idx)].size != kSizes[i])
      throw Error(src, std::string("inputs.") + kNames[i], "expected " + std::to_string(kSizes[i]) + " features");
    p.input_slot[static_cast<std::size_t>(i)] = idx;
  }
  try {
    const auto meta = nlohmann::json::parse(p.model->metadata_json());
    p.heading_bins = meta.value("heading_bins", 24);
  } catch (const nlohmann::json::exception& e) {
    throw Error(src, "metadata", std::string("not valid JSON: ") + e.what());
  }
  if (p.heading_bins < 2 || p.heading_bins > 360) throw Error(src, "metadata.heading_bins", "must be in 2..360");
  p.logits_output = p.model->output_index("logits");
  if (p.logits_output < 0) throw Error(src, "outputs", "missing output 'logits'");
  if (p.model->outputs()[static_cast<std::size_t>(p.logits_output)].size != p.heading_bins)
    throw Error(src, "outputs.logits", "size differs from metadata heading_bins " + std::to_string(p.heading_bins));
  return p;
}

LearnedNavigator::LearnedNavigator(std::string name, LearnedPolicy policy)
    : name_(std::move(name)), policy_(std::move(policy)), evaluator_(policy_.model, 1), state_(*policy_.model, 1) {
  for (const NnOutput& o : policy_.model->outputs()) outputs_.emplace_back(static_cast<std::size_t>(o.size));
  for (auto& o : outputs_) output_ptrs_.push_back(o.data());
}

void LearnedNavigator::reset(const TaskContext& /*context*/, RobotView& /*view*/) { state_.reset(); }

NavCommand LearnedNavigator::act(RobotView& view) {
  const PolicyInputs in = policy_inputs(view.privileged());  // reads only the robot's senses
  const float* groups[5] = {in.wireless.data(), in.mask.data(), in.total_snr.data(), in.pose.data(), in.prev.data()};
  std::array<const float*, 5> inputs{};
  for (std::size_t i = 0; i < 5; ++i) inputs[static_cast<std::size_t>(policy_.input_slot[i])] = groups[i];
  evaluator_.step(inputs, state_, output_ptrs_);
  const auto& logits = outputs_[static_cast<std::size_t>(policy_.logits_output)];
  const auto best = std::max_element(logits.begin(), logits.end()) - logits.begin();
  return NavCommand::toward(wrap_angle(2.0 * kPi * static_cast<double>(best) / policy_.heading_bins));
}

}  // namespace wdt
