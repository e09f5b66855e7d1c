#include "wdt/policy/wan.hpp"

#include <algorithm>
#include <cmath>

#include "wdt/core/error.hpp"

namespace wdt {

LinkStateClassifier load_link_state_classifier(const std::filesystem::path& file) {
  LinkStateClassifier c;
  c.model = load_model(file);
  const std::string src = file.string();
  static constexpr const char* kNames[3] = {"wireless", "mask", "total_snr"};
  static constexpr int kSizes[3] = {15, 5, 1};
  if (c.model->inputs().size() != 3) throw Error(src, "inputs", "the classifier needs exactly wireless, mask, total_snr");
  for (int i = 0; i < 3; ++i) {
    const int idx = c.model->input_index(kNames[i]);
    if (idx < 0) throw Error(src, "inputs", std::string("missing input group '") + kNames[i] + "'");
    if (c.model->inputs()[static_cast<std::size_t>(idx)].size != kSizes[i])
      throw Error(src, std::string("inputs.") + kNames[i], "expected " + std::to_string(kSizes[i]) + " features");
    c.input_slot[static_cast<std::size_t>(i)] = idx;
  }
  c.logits_output = c.model->output_index("logits");
  if (c.logits_output < 0 || c.model->outputs()[static_cast<std::size_t>(c.logits_output)].size != 3)
    throw Error(src, "outputs", "needs an output 'logits' of 3 classes");
  return c;
}

WanNavigator::WanNavigator(std::shared_ptr<const LinkStateClassifier> classifier, WanOptions options)
    : classifier_(std::move(classifier)), options_(options), evaluator_(classifier_->model, 1),
      state_(*classifier_->model, 1) {
  for (const NnOutput& o : classifier_->model->outputs()) outputs_.emplace_back(static_cast<std::size_t>(o.size));
  for (auto& o : outputs_) output_ptrs_.push_back(o.data());
}

int WanNavigator::classify(const WirelessObservation& w) {
  if (w.outage) return 2;
  const float* groups[3] = {w.features.data(), w.mask.data(), &w.total_snr_db};
  std::array<const float*, 3> inputs{};
  for (std::size_t i = 0; i < 3; ++i) inputs[static_cast<std::size_t>(classifier_->input_slot[i])] = groups[i];
  evaluator_.step(inputs, state_, output_ptrs_);
  const auto& logits = outputs_[static_cast<std::size_t>(classifier_->logits_output)];
  return static_cast<int>(std::max_element(logits.begin(), logits.end()) - logits.begin());
}

void WanNavigator::reset(const TaskContext& context, RobotView& /*view*/) {
  aoa_walker_.reset();
  explorer_.reset(derive_seed({"wan-explore", static_cast<std::int64_t>(context.task->seed)}));
  visits_.clear();
  escape_left_ = 0;
}

NavCommand WanNavigator::act(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  // Loop escape ([5]): a cell visited too often means the AoA keeps leading back here.
  const std::pair<int, int> cell{static_cast<int>(std::floor(p.x / 0.25)), static_cast<int>(std::floor(p.y / 0.25))};
  if (++visits_[cell] > options_.loop_visits && escape_left_ == 0) {
    escape_left_ = options_.escape_steps;
    visits_[cell] = 0;
    aoa_walker_.clear();
  }
  if (escape_left_ > 0) {
    --escape_left_;
    return NavCommand::primitive(explorer_.next(view));
  }
  const WirelessObservation& w = view.wireless();
  const int state = classify(w);
  if (state <= 1 && w.mask[0] > 0) {
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (!aoa_walker_.has_goal() || aoa_walker_.steps_on_goal() >= options_.max_steps_per_subgoal) {
        const double h = p.phi + static_cast<double>(w.features[0]);  // AoA is relative to the heading
        aoa_walker_.set_goal(Vec2(p.x + options_.subgoal_distance * std::cos(h),
                                  p.y + options_.subgoal_distance * std::sin(h)));
      }
      if (auto a = aoa_walker_.next(view)) return NavCommand::primitive(*a);
    }
    // The AoA points into something the map calls blocked: explore this step instead.
  } else {
    aoa_walker_.clear();
  }
  return NavCommand::primitive(explorer_.next(view));
}

}  // namespace wdt
