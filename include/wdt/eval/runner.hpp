#pragma once
/// The benchmark runner: tasks x seeds x navigators on a thread pool (README.md). Fields are
/// traced on first use and cached on disk; the fewest-actions denominators likewise. Results are
/// identical for any thread count and records are returned in a fixed order. Paired noise: the
/// world's actuation, odometry and sensor noise comes from derive_seed({map, target, seed}) alone,
/// so every method meets the same draws on one (map, target, seed); a navigator's own random
/// choices come from TaskContext::seed = derive_seed({method, map, target, seed}).
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wdt/eval/records.hpp"
#include "wdt/eval/shards.hpp"
#include "wdt/policy/navigator.hpp"
#include "wdt/rf/field.hpp"
#include "wdt/scene/map_file.hpp"
#include "wdt/rf/tracer.hpp"
#include "wdt/sim/config.hpp"

namespace wdt {

/// Builds a fresh navigator for one episode (navigators hold per-episode memory). The episode's
/// ground truth is offered to every factory; only the oracle's passes it on.
using NavigatorFactory = std::function<std::unique_ptr<Navigator>(const GroundTruth&)>;

/// A method the runner can evaluate: a name, whether it exists, and its factory.
struct MethodSpec {
  std::string name;
  NavigatorFactory factory;    ///< empty when missing (the first model's, when it has several)
  /// Every model of the method, e.g. one per training seed (NAME=GLOB in --methods); the runner
  /// runs each on every (task, seed) and records its index as EpisodeKey::model. Empty: just
  /// `factory`.
  std::vector<NavigatorFactory> models;
  std::vector<std::string> model_files;  ///< the files behind `models`, in that order
  bool needs_map = false;      ///< the navigator's kNeedsMap: the world builds the OctoMap map
  std::string missing_reason;  ///< why it cannot run (e.g. "models/pirl.wdtm not found")
};

/// Who asked for a method: the default set (a missing model is reported in the tables) or the
/// user by name (--methods: a model that cannot be loaded is an error).
enum class MethodRequest { kDefault, kNamed };

/// Resolves a method: oracle, wan, vslam, a learned policy <name> ("pirl", "nprl", "pirl_no_snr",
/// "pirl_no_ls", or any other name) read from its training seeds models_dir/<name>/seed*.wdtm when
/// that folder holds any (one method, several models), else from models_dir/<name>.wdtm; or a path ending in
/// .wdtm (a learned policy named by the file's stem), or NAME=PATTERN: the learned policies of every
/// file matching PATTERN (a path whose file name may hold '*' wildcards, e.g.
/// models/pirl/seed*.wdtm; sorted by name), one method NAME with several models. kDefault: a missing or invalid model gives a
/// spec with missing_reason set. kNamed: it throws Error naming the file (or the unknown name)
/// and the problem.
MethodSpec resolve_method(const std::string& name_or_path, const std::filesystem::path& models_dir,
                          MethodRequest request = MethodRequest::kDefault);
/// The default method list: oracle, wan, vslam, pirl, nprl, pirl_no_snr, pirl_no_ls.
std::vector<std::string> default_methods();

struct BenchConfig {
  std::filesystem::path maps_dir = "maps";
  std::filesystem::path models_dir = "models";
  std::filesystem::path cache_dir = ".cache/wdt";   ///< fields and fewest-actions results
  std::vector<std::string> maps;                    ///< names or .yaml paths
  std::vector<int> targets = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  int seeds = 20;
  int first_seed = 0;                               ///< seeds first_seed .. first_seed + seeds - 1
  std::vector<MethodSpec> methods;
  std::size_t threads = 0;                          ///< 0 = all cores
  SimConfig sim;
  TracerConfig tracer;
  bool record_paths = true;                         ///< keep trajectories in the records
  bool progress = true;                             ///< progress lines on stderr
  /// Called from worker threads (must be thread-safe): after each primitive or decision step,
  /// after each episode, and about twice a second with the run's progress.
  std::function<void(const StepState&)> on_step;
  std::function<void(const EpisodeRecord&)> on_episode;
  /// Called after every primitive action (inside decision steps too), e.g. by --explain.
  std::function<void(const PrimitiveState&)> on_primitive;
  std::function<void(const RunProgress&)> on_progress;
  const std::atomic<bool>* stop = nullptr;          ///< set (e.g. by SIGINT) to stop after running episodes
  ShardSpec shard;                                  ///< run only this part of the episode list (wdt/eval/shards.hpp)
  bool prepare_only = false;                        ///< load maps, fields and fewest actions; run no episode
};

struct TaskInfo {
  std::string map;
  int target_id = 0;
  int category = 0;
  int fewest_actions = 0;
  std::shared_ptr<const FloorPlan> plan;        ///< as loaded for the run (shared, immutable)
  std::shared_ptr<const WirelessField> field;   ///< the target's field
  int target_index = 0;                         ///< into plan->spec.targets
};

struct BenchResult {
  std::vector<EpisodeRecord> records;        ///< finished episodes, in (method, map, target, seed) order
  std::vector<std::uint64_t> episode_indices;///< each record's index in the whole episode list (all shards)
  std::uint64_t planned_episodes = 0;        ///< episodes in the whole list (all shards)
  std::map<std::string, std::string> missing;///< method -> reason
  std::vector<std::string> methods;          ///< requested order
  std::vector<std::string> maps;             ///< map names in order
  std::vector<TaskInfo> tasks;
  bool interrupted = false;
  double prepare_seconds = 0;                ///< loading maps, fields, fewest actions
  double run_seconds = 0;                    ///< episodes
  int fields_traced = 0, fields_cached = 0;
};

/// Loaded floor plans and fields, shared by every episode (immutable once built).
struct BenchWorld;

/// The seed of an episode's world (its noise streams): derive_seed({map, target, seed}), the same
/// for every method.
std::uint64_t world_seed(const std::string& map, int target_id, int seed);
/// The seed a navigator gets in TaskContext: derive_seed({method, map, target, seed}).
std::uint64_t navigator_seed(const std::string& method, const std::string& map, int target_id, int seed);

/// Runs the benchmark. Throws Error for bad maps (one line naming the file); a missing method is
/// reported in the result, not thrown.
BenchResult run_benchmark(const BenchConfig& config);

/// Writes one picture per task with every method's seed-0 trajectory over the map into dir
/// (trajectories/<map><target>.png), from the plans and fields the run loaded. Needs record_paths.
void write_trajectory_pictures(const std::filesystem::path& dir, const BenchResult& result);

/// Order-independent digest of the records (method, map, target, seed, success, actions and the
/// final true pose bits), for determinism checks.
std::uint64_t records_digest(const std::vector<EpisodeRecord>& records);

}  // namespace wdt
