#include "wdt/sim/vec_env.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "wdt/core/error.hpp"
#include "wdt/sim/local_map.hpp"

namespace wdt {

VecEnv::VecEnv(std::vector<Task> tasks, int num_envs, const SimConfig& config, std::uint64_t seed,
               std::size_t threads)
    : tasks_(std::move(tasks)), n_(num_envs), config_(config), seed_(seed) {
  require(!tasks_.empty(), "", "vec_env.tasks", "no tasks given");
  require(num_envs >= 1, "", "vec_env.num_envs", "must be >= 1");
  config_.validate();
  // Geodesic fields once per (plan, target), shared by every episode of it.
  std::map<std::pair<const FloorPlan*, int>, std::shared_ptr<const TaskGeometry>> cache;
  for (Task& t : tasks_) {
    t.validate();
    auto& g = cache[{t.plan.get(), t.target_index}];
    if (!g) g = make_task_geometry(*t.plan, t.target_index);
    geometry_.push_back(g);
  }
  pool_ = std::make_unique<ThreadPool>(threads == 0 ? 1 : threads);
  const auto n = static_cast<std::size_t>(n_);
  for (std::size_t g = 0; g < obs_.size(); ++g) {
    obs_[g].assign(n * static_cast<std::size_t>(kObsGroups[g].size), 0.0f);
    final_obs_[g].assign(obs_[g].size(), 0.0f);
  }
  const auto m = static_cast<std::size_t>(map_size());
  map_.assign(n * 2 * m * m, 0.0f);
  reward_.assign(n * kRewardColumns, 0.0f);
  done_.assign(n, 0);
  truncated_.assign(n, 0);
  ep_success_.assign(n, 0);
  ep_steps_.assign(n, 0);
  task_index_.assign(n, 0);
  episode_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    worlds_.push_back(std::make_unique<World>(config_));
    if (config_.mapping) worlds_.back()->set_map_buffer(map_.data() + i * 2 * m * m);
  }
  reset();
}

VecEnv::~VecEnv() = default;

int VecEnv::map_size() const { return config_.mapping ? config_.map.map_size : 0; }

void VecEnv::start_episode(int i) {
  const auto k = static_cast<std::size_t>(i);
  const std::int64_t e = episode_[k];
  Rng pick(derive_seed({seed_, i, e, "task"}));
  const auto ti = static_cast<std::size_t>(pick.below(tasks_.size()));
  Task t = tasks_[ti];
  t.seed = derive_seed({seed_, i, e, "episode"});
  if (random_start_min_m_ > 0.0) {
    const std::vector<GridIndex>& cells = start_cells_[ti];
    Rng draw(derive_seed({seed_, i, e, "start"}));
    const GridIndex c = cells[static_cast<std::size_t>(draw.below(cells.size()))];
    const auto headings = static_cast<std::uint64_t>(std::lround(2.0 * kPi / config_.steps.turn));
    const double phi = config_.steps.turn * static_cast<double>(draw.below(headings));
    const Vec2 p = geometry_[ti]->geodesic.spec().center(c);
    t.start = Pose2{p.x(), p.y(), wrap_angle(phi)};
  }
  task_index_[k] = static_cast<std::int32_t>(ti);
  worlds_[k]->reset(t, geometry_[ti]);
}

void VecEnv::write_obs(int i, std::array<std::vector<float>, kObsGroupCount>& to) {
  const auto k = static_cast<std::size_t>(i);
  const World& w = *worlds_[k];
  ObservationRow row;
  for (std::size_t g = 0; g < to.size(); ++g)
    row[g] = to[g].data() + k * static_cast<std::size_t>(kObsGroups[g].size);
  write_observation(w.wireless(), w.estimated_pose_from_start(), w.last_action(), w.last_heading(), row);
  const std::optional<MapView> map = projected_map_view(w.occupancy_map(), w.map_data());
  write_local_map(map ? &*map : nullptr, w.estimated_pose(), row[static_cast<std::size_t>(ObsGroup::kLocalMap)]);
}

void VecEnv::reset_env(int i, int task_index, std::uint64_t episode_seed) {
  require(i >= 0 && i < n_, "", "vec_env.reset_env", "env " + std::to_string(i) + " is outside 0.." +
                                                          std::to_string(n_ - 1));
  require(task_index >= 0 && static_cast<std::size_t>(task_index) < tasks_.size(), "", "vec_env.reset_env",
          "task " + std::to_string(task_index) + " is outside 0.." + std::to_string(tasks_.size() - 1));
  const auto k = static_cast<std::size_t>(i);
  Task t = tasks_[static_cast<std::size_t>(task_index)];
  t.seed = episode_seed;
  task_index_[k] = task_index;
  done_[k] = truncated_[k] = 0;
  worlds_[k]->reset(t, geometry_[static_cast<std::size_t>(task_index)]);
  write_obs(i, obs_);
}

void VecEnv::reset() {
  std::fill(episode_.begin(), episode_.end(), 0);
  std::fill(done_.begin(), done_.end(), 0);
  std::fill(truncated_.begin(), truncated_.end(), 0);
  std::fill(reward_.begin(), reward_.end(), 0.0f);
  pool_->parallel_for(static_cast<std::size_t>(n_), [this](std::size_t i) {
    start_episode(static_cast<int>(i));
    write_obs(static_cast<int>(i), obs_);
  });
}

void VecEnv::set_random_starts(double min_geodesic_m) {
  require(std::isfinite(min_geodesic_m) && min_geodesic_m >= 0.0, "", "vec_env.random_starts",
          "the minimum geodesic distance must be a finite number >= 0 m");
  std::vector<std::vector<GridIndex>> cells(tasks_.size());
  if (min_geodesic_m > 0.0) {
    for (std::size_t ti = 0; ti < tasks_.size(); ++ti) {
      const Grid2D<float>& geo = geometry_[ti]->geodesic;
      for (int y = 0; y < geo.spec().height; ++y) {
        for (int x = 0; x < geo.spec().width; ++x) {
          const float d = geo(GridIndex{x, y});
          if (std::isfinite(d) && d >= min_geodesic_m) cells[ti].push_back(GridIndex{x, y});
        }
      }
      require(!cells[ti].empty(), tasks_[ti].plan->spec.file.string(), "vec_env.random_starts",
              "target " + std::to_string(tasks_[ti].target().id) + ": no free cell " +
                  std::to_string(min_geodesic_m) + " m or more from it");
    }
  }
  start_cells_ = std::move(cells);
  random_start_min_m_ = min_geodesic_m;
}

void VecEnv::reset(std::uint64_t seed) {
  seed_ = seed;
  reset();
}

void VecEnv::finish(int i, const StepResult& r) {
  const auto k = static_cast<std::size_t>(i);
  std::copy(r.reward.begin(), r.reward.end(), reward_.begin() + static_cast<long>(k * kRewardColumns));
  done_[k] = r.done() ? 1 : 0;
  truncated_[k] = r.truncated ? 1 : 0;
  if (r.done()) {
    write_obs(i, final_obs_);
    ep_steps_[k] = worlds_[k]->steps();
    ep_success_[k] = r.success ? 1 : 0;
    ++episode_[k];
    start_episode(i);
  }
  write_obs(i, obs_);
}

void VecEnv::step(const std::int32_t* actions) {
  for (int i = 0; i < n_; ++i)
    require(actions[i] >= 0 && actions[i] <= 2, "", "vec_env.step",
            "action " + std::to_string(actions[i]) + " of env " + std::to_string(i) +
                " is not 0 (F), 1 (L) or 2 (R)");
  pool_->parallel_for(static_cast<std::size_t>(n_), [this, actions](std::size_t i) {
    const StepResult r = worlds_[i]->step(static_cast<Action>(actions[i]));
    finish(static_cast<int>(i), r);
  }, 8);
}

void VecEnv::step_heading(const float* headings) {
  for (int i = 0; i < n_; ++i)
    require(std::isfinite(headings[i]), "", "vec_env.step_heading",
            "heading of env " + std::to_string(i) + " is not finite");
  pool_->parallel_for(static_cast<std::size_t>(n_), [this, headings](std::size_t i) {
    const StepResult r = worlds_[i]->step_heading(static_cast<double>(headings[i]));
    finish(static_cast<int>(i), r);
  });
}

}  // namespace wdt
