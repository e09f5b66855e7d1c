#include "wdt/policy/wan.hpp"

#include <algorithm>
#include <cmath>

#include "wdt/core/error.hpp"
#include "wdt/policy/learned.hpp"

namespace wdt {

LinkStateClassifier load_link_state_classifier(const std::filesystem::path& file) {
  LinkStateClassifier c;
  c.model = load_model(file);
  const std::string src = file.string();
  // The observation's first three groups (wireless, mask, total SNR), in their order.
  const std::vector<int> slots =
      bind_input_groups(*c.model, std::span(kObsGroups).first<kClassifierGroups>(), src);
  std::copy(slots.begin(), slots.end(), c.input_slot.begin());
  c.logits_output = c.model->output_index("logits");
  if (c.logits_output < 0 || c.model->outputs()[static_cast<std::size_t>(c.logits_output)].size != 3)
    throw Error(src, "outputs", "needs an output 'logits' of 3 classes");
  return c;
}

namespace {
// An AoA subgoal inside an obstacle is not snapped aside: the AoA then points at a wall (a
// reflection) and one exploration step serves better than a detour to a nearby free cell.
LocalPlannerOptions aoa_planner_options() {
  LocalPlannerOptions o = navigator_planner_options();
  o.goal_snap_radius = 0.0;
  return o;
}
}  // namespace

WanNavigator::WanNavigator(std::shared_ptr<const LinkStateClassifier> classifier, WanOptions options)
    : classifier_(std::move(classifier)), options_(options), evaluator_(classifier_->model, 1),
      state_(*classifier_->model, 1), aoa_walker_(aoa_planner_options()) {
  for (const NnOutput& o : classifier_->model->outputs()) outputs_.emplace_back(static_cast<std::size_t>(o.size));
  for (auto& o : outputs_) output_ptrs_.push_back(o.data());
}

int WanNavigator::classify(const WirelessObservation& w) {
  if (w.outage) return 2;
  const std::array<const float*, kClassifierGroups> groups = {w.features.data(), w.mask.data(), &w.total_snr_db};
  std::array<const float*, kClassifierGroups> inputs{};
  for (std::size_t i = 0; i < groups.size(); ++i) inputs[static_cast<std::size_t>(classifier_->input_slot[i])] = groups[i];
  evaluator_.step(inputs, state_, output_ptrs_);
  const auto& logits = outputs_[static_cast<std::size_t>(classifier_->logits_output)];
  return static_cast<int>(std::max_element(logits.begin(), logits.end()) - logits.begin());
}

void WanNavigator::reset(const TaskContext& context, RobotView& /*view*/) {
  aoa_walker_.reset();
  explorer_.reset(derive_seed({"wan-explore", static_cast<std::int64_t>(context.seed)}));
  visits_.clear();
  escape_left_ = 0;
  following_ = false;
  have_mode_ = false;
  streak_ = 0;
  have_cell_ = false;
  state_.reset();
}

NavCommand WanNavigator::act(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  // Loop escape ([5]): a cell entered too often means the AoA keeps leading back here. Entries, not
  // steps, are counted: turning on the spot is no loop.
  const std::pair<int, int> cell{static_cast<int>(std::floor(p.x / 0.25)), static_cast<int>(std::floor(p.y / 0.25))};
  if (!have_cell_ || cell != last_cell_) {
    have_cell_ = true;
    last_cell_ = cell;
    if (++visits_[cell] > options_.loop_visits && escape_left_ == 0) {
      escape_left_ = options_.escape_steps;
      visits_[cell] = 0;
      aoa_walker_.clear();
    }
  }
  if (escape_left_ > 0) {
    --escape_left_;
    return NavCommand::primitive(explorer_.next(view));
  }
  const WirelessObservation& w = view.wireless();
  const bool follow_now = classify(w) <= 1 && w.mask[0] > 0;
  // Mode hysteresis: the classifier is right ~78% of the time, so one contrary prediction must not
  // flip between AoA following and exploration (each flip throws away the current subgoal).
  if (!have_mode_ || follow_now == following_) {
    following_ = follow_now;  // the first prediction sets the mode
    have_mode_ = true;
    streak_ = 0;
  } else if (++streak_ >= options_.switch_after) {
    following_ = follow_now;
    streak_ = 0;
    aoa_walker_.clear();
  }
  if (following_ && w.mask[0] > 0) {
    for (int attempt = 0; attempt < 2; ++attempt) {
      // Re-aim only once the subgoal is reached (or blocked, or walked on too long): re-aiming on
      // every measurement turns the robot back and forth on AoA noise.
      if (!aoa_walker_.has_goal() || aoa_walker_.steps_on_goal() >= options_.max_steps_per_subgoal) {
        // The AoA is measured relative to the true heading; the estimated heading + AoA is the
        // odometry-frame direction. Within one turn step of straight ahead, keep the heading.
        const double aoa = static_cast<double>(w.features[obs::kAoa]);  // the strongest path's
        const double h = p.phi + (std::abs(aoa) <= view.config().steps.turn ? 0.0 : aoa);
        aoa_walker_.set_goal(Vec2(p.x + options_.subgoal_distance * std::cos(h),
                                  p.y + options_.subgoal_distance * std::sin(h)));
      }
      if (auto a = aoa_walker_.next(view)) return NavCommand::primitive(*a);
    }
    // The AoA points into something the map calls blocked: explore this step instead.
  }
  return NavCommand::primitive(explorer_.next(view));
}

}  // namespace wdt
