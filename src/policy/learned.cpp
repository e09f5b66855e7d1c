#include "wdt/policy/learned.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "wdt/core/error.hpp"
#include "wdt/sim/local_map.hpp"

namespace wdt {

PolicyInputs policy_inputs(const RobotView& view) {
  PolicyInputs in;
  write_observation(view.wireless(), view.estimated_pose_from_start(), view.last_action(), view.last_heading(),
                    in.rows());
  const std::optional<MapView> map = projected_map_view(view.occupancy_map(), view.map());
  write_local_map(map ? &*map : nullptr, view.estimated_pose(), in.local_map.data());
  return in;
}

std::vector<int> bind_input_groups(const Model& model, std::span<const ObsGroupSpec> groups, const std::string& file,
                                   std::size_t required) {
  required = std::min(required, groups.size());
  std::string names;
  for (std::size_t i = 0; i < groups.size(); ++i)
    names += (names.empty() ? "" : ", ") + std::string(groups[i].name) + (i >= required ? " (optional)" : "");
  std::vector<int> slots;
  std::size_t bound = 0;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const ObsGroupSpec& g = groups[i];
    const int idx = model.input_index(g.name);
    if (idx < 0 && i >= required) {
      slots.push_back(-1);
      continue;
    }
    if (idx < 0) throw Error(file, "inputs", "missing input group '" + std::string(g.name) + "' (expected " + names + ")");
    ++bound;
    if (model.inputs()[static_cast<std::size_t>(idx)].size != g.size)
      throw Error(file, "inputs." + std::string(g.name), "expected " + std::to_string(g.size) + " features");
    slots.push_back(idx);
  }
  if (model.inputs().size() != bound) throw Error(file, "inputs", "expected exactly the input groups " + names);
  return slots;
}

LearnedPolicy load_learned_policy(const std::filesystem::path& file) {
  LearnedPolicy p;
  p.model = load_model(file);
  const std::string src = file.string();
  const std::vector<int> slots = bind_input_groups(*p.model, kObsGroups, src, kRequiredObsGroups);
  std::copy(slots.begin(), slots.end(), p.input_slot.begin());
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
  input_ptrs_.assign(policy_.model->inputs().size(), nullptr);
}

void LearnedNavigator::reset(const TaskContext& /*context*/, RobotView& /*view*/) { state_.reset(); }

NavCommand LearnedNavigator::act(RobotView& view) {
  PolicyInputs in = policy_inputs(view);
  const ObservationRow groups = in.rows();
  std::vector<const float*>& inputs = input_ptrs_;
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (policy_.input_slot[i] >= 0) inputs[static_cast<std::size_t>(policy_.input_slot[i])] = groups[i];
  evaluator_.step(inputs, state_, output_ptrs_);
  const auto& logits = outputs_[static_cast<std::size_t>(policy_.logits_output)];
  const auto best = std::max_element(logits.begin(), logits.end()) - logits.begin();
  return NavCommand::toward(heading_of_bin(static_cast<int>(best), policy_.heading_bins));
}

}  // namespace wdt
