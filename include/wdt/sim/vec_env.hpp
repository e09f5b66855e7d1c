#pragma once
/// N worlds stepped together on a thread pool (README.md, Layout, "batched rollout" as MuJoCo's).
/// Every output lives in preallocated float32/uint8/int32 arrays owned by the environment, so the
/// bindings hand them to numpy without copying. Results are bit-identical for any thread count:
/// world i only reads its own inputs and writes its own rows.
///
/// Auto-reset (same step): when env i finishes an episode in step(), its done flag is set, its
/// reward row and episode stats describe the finished episode, and its observation rows already
/// show the first state of the next episode. Episode e of env i uses task
/// tasks[Rng(derive_seed({seed, i, e, "task"})).below(tasks.size())] with episode seed
/// derive_seed({seed, i, e, "episode"}) (the Task's own seed field is ignored).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "wdt/core/thread_pool.hpp"
#include "wdt/sim/observation.hpp"
#include "wdt/sim/world.hpp"

namespace wdt {

class VecEnv {
 public:
  /// tasks: the list episodes are drawn from (plan/field/target; seed ignored), at least one.
  /// threads: pool size (1 = inline). Throws Error on a bad config or task.
  VecEnv(std::vector<Task> tasks, int num_envs, const SimConfig& config, std::uint64_t seed,
         std::size_t threads = 1);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  /// Restarts every env at episode counter 0 (same seed: same episodes).
  void reset();
  /// Restarts every env at episode counter 0 with another seed (as if constructed with it).
  void reset(std::uint64_t seed);
  /// Restarts env i alone on tasks[task_index] with this episode seed (Task::seed), e.g. the
  /// benchmark's world_seed for a step-by-step comparison with wdt_bench; its episode counter
  /// and the other envs are left as they are. Throws Error for an index out of range.
  void reset_env(int i, int task_index, std::uint64_t episode_seed);
  /// Training's start distribution. min_geodesic_m = 0 (the default): every episode starts at its
  /// plan's start, as the benchmark's do. > 0: each episode started from now on (not reset_env's)
  /// starts at the centre of a floor cell drawn uniformly among those whose geodesic distance to
  /// the target is at least min_geodesic_m, facing one of the turn step's headings drawn
  /// uniformly; seeded by (seed, env, episode, "start"). A policy trained from one start per map
  /// can learn each training map's routes instead of what its senses say. Throws Error for a
  /// negative or non-finite distance or a task with no such cell.
  void set_random_starts(double min_geodesic_m);
  double random_starts() const { return random_start_min_m_; }
  /// One primitive action per env: actions[i] in {0 F, 1 L, 2 R}. Throws Error for another value.
  void step(const std::int32_t* actions);
  /// One decision step per env: headings[i] relative to the estimated heading, rad.
  void step_heading(const float* headings);

  int num_envs() const { return n_; }
  int map_size() const;                        ///< M (0 if mapping is off)
  const SimConfig& config() const { return config_; }
  const std::vector<Task>& tasks() const { return tasks_; }

  // Arrays, row-major, valid for the environment's lifetime (contents change on reset/step).
  /// Observation group g (wdt/sim/observation.hpp), [N, obs_group(g).size].
  float* observation(ObsGroup g) { return obs_[static_cast<std::size_t>(g)].data(); }
  float* wireless() { return observation(ObsGroup::kWireless); }   ///< [N, 15]
  float* mask() { return observation(ObsGroup::kMask); }           ///< [N, 5]
  float* total_snr() { return observation(ObsGroup::kTotalSnr); }  ///< [N] dB
  float* pose() { return observation(ObsGroup::kPose); }           ///< [N, 3]
  float* prev() { return observation(ObsGroup::kPrev); }           ///< [N, 2]
  float* local_map() { return observation(ObsGroup::kLocalMap); }  ///< [N, 2, 32, 32] (zeros, mapping off)
  /// Group g as the episode that ended in the last step left it (before the auto-reset), rows
  /// where done() is set; other rows keep an older episode's (gymnasium's "final_obs").
  float* final_observation(ObsGroup g) { return final_obs_[static_cast<std::size_t>(g)].data(); }
  float* map() { return map_.data(); }                    ///< [N, 2, M, M], empty if mapping off
  float* reward() { return reward_.data(); }              ///< [N, kRewardColumns] of the last step
  std::uint8_t* done() { return done_.data(); }           ///< [N] episode ended in the last step
  std::uint8_t* truncated() { return truncated_.data(); } ///< [N] ended by the horizon
  std::int32_t* episode_steps() { return ep_steps_.data(); }    ///< [N] primitives of the finished episode (valid where done)
  std::uint8_t* episode_success() { return ep_success_.data(); }///< [N] success of the finished episode (valid where done)
  std::int32_t* task_index() { return task_index_.data(); }     ///< [N] index into tasks of the current episode
  std::int32_t* episode_index() { return episode_.data(); }     ///< [N] episode counter of the current episode

  /// The world of env i (for rendering, trajectories, tests).
  const World& world(int i) const { return *worlds_[static_cast<std::size_t>(i)]; }

 private:
  void start_episode(int i);
  void write_obs(int i, std::array<std::vector<float>, kObsGroupCount>& to);
  void finish(int i, const StepResult& r);

  std::vector<Task> tasks_;
  std::vector<std::shared_ptr<const TaskGeometry>> geometry_;
  int n_;
  SimConfig config_;
  std::uint64_t seed_;
  double random_start_min_m_ = 0.0;
  std::vector<std::vector<GridIndex>> start_cells_;  ///< per task: the cells random starts draw from
  std::unique_ptr<ThreadPool> pool_;
  std::vector<std::unique_ptr<World>> worlds_;
  std::array<std::vector<float>, kObsGroupCount> obs_;        ///< one [N, size] array per ObsGroup
  std::array<std::vector<float>, kObsGroupCount> final_obs_;  ///< the same, at the last episode end
  std::vector<float> map_, reward_;
  std::vector<std::uint8_t> done_, truncated_, ep_success_;
  std::vector<std::int32_t> ep_steps_, task_index_, episode_;
};

}  // namespace wdt
