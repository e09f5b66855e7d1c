#include "wdt/eval/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <string_view>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/log.hpp"
#include "wdt/core/progress.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/planning/fewest_actions.hpp"
#include "wdt/policy/learned.hpp"
#include "wdt/policy/oracle.hpp"
#include "wdt/policy/vslam.hpp"
#include "wdt/policy/wan.hpp"
#include "wdt/rf/field_builder.hpp"
#include "wdt/scene/map_file.hpp"
#include "wdt/sim/episode_image.hpp"

namespace wdt {

std::vector<std::string> default_methods() {
  return {"oracle", "wan", "vslam", "pirl", "nprl", "pirl_no_snr", "pirl_no_ls"};
}

namespace {

// '*' matches any run of characters (none included); everything else matches itself.
bool wildcard_match(std::string_view pattern, std::string_view text) {
  if (pattern.empty()) return text.empty();
  if (pattern.front() == '*')
    return wildcard_match(pattern.substr(1), text) || (!text.empty() && wildcard_match(pattern, text.substr(1)));
  return !text.empty() && pattern.front() == text.front() && wildcard_match(pattern.substr(1), text.substr(1));
}

// NAME=PATTERN: one learned method with every matching model file (sorted), e.g. training seeds.
MethodSpec resolve_model_set(const std::string& spec, MethodRequest request) {
  namespace fs = std::filesystem;
  const std::size_t eq = spec.find('=');
  MethodSpec m;
  m.name = spec.substr(0, eq);
  const fs::path pattern(spec.substr(eq + 1));
  const auto unavailable = [&](const Error& why) {
    if (request == MethodRequest::kNamed) throw why;
    m.missing_reason = why.what();
    return m;
  };
  if (m.name.empty() || m.name.find('/') != std::string::npos)
    throw Error(spec, "--methods", "NAME=PATTERN needs a method name before '='");
  const fs::path dir = pattern.has_parent_path() ? pattern.parent_path() : fs::path(".");
  const std::string file_pattern = pattern.filename().string();
  if (!file_pattern.ends_with(".wdtm")) throw Error(spec, "--methods", "the pattern must end in .wdtm");
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(dir, ec))
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file() && wildcard_match(file_pattern, entry.path().filename().string()))
        files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) return unavailable(Error(pattern.string(), "--methods", "no model file matches"));
  for (const fs::path& f : files) {
    try {
      auto policy = std::make_shared<const LearnedPolicy>(load_learned_policy(f));
      const std::string name = m.name;
      m.models.push_back([name, policy](const GroundTruth&) { return std::make_unique<LearnedNavigator>(name, *policy); });
      m.model_files.push_back(f.string());
    } catch (const Error& e) {
      m.models.clear();
      m.model_files.clear();
      return unavailable(e);
    }
  }
  m.factory = m.models.front();
  m.needs_map = LearnedNavigator::kNeedsMap;
  return m;
}

}  // namespace

MethodSpec resolve_method(const std::string& name_or_path, const std::filesystem::path& models_dir,
                          MethodRequest request) {
  namespace fs = std::filesystem;
  if (name_or_path.find('=') != std::string::npos) return resolve_model_set(name_or_path, request);
  const bool named = request == MethodRequest::kNamed;
  // A named method that cannot run is the user's error; a default one is reported as missing.
  const auto unavailable = [&](MethodSpec m, const Error& why) {
    if (named) throw why;
    m.missing_reason = why.what();
    return m;
  };
  MethodSpec m;
  if (name_or_path.empty()) throw Error("", "--methods", "empty method name");
  const bool is_path = name_or_path.ends_with(".wdtm");
  m.name = is_path ? fs::path(name_or_path).stem().string() : name_or_path;
  if (m.name.empty()) throw Error(name_or_path, "--methods", "a model file needs a name before .wdtm");
  if (!is_path && name_or_path == "oracle") {
    m.factory = [](const GroundTruth& truth) { return std::make_unique<OracleNavigator>(truth); };
    return m;
  }
  if (!is_path && name_or_path == "vslam") {
    m.factory = [](const GroundTruth&) { return std::make_unique<VslamNavigator>(); };
    m.needs_map = VslamNavigator::kNeedsMap;
    return m;
  }
  if (!is_path && name_or_path == "wan") {
    const auto file = models_dir / "link_state.wdtm";
    if (!fs::exists(file))
      return unavailable(m, Error(file.string(), "", "not found (WAN's link-state classifier)"));
    try {
      auto classifier = std::make_shared<const LinkStateClassifier>(load_link_state_classifier(file));
      m.factory = [classifier](const GroundTruth&) { return std::make_unique<WanNavigator>(classifier); };
      m.needs_map = WanNavigator::kNeedsMap;
    } catch (const Error& e) {
      return unavailable(m, e);
    }
    return m;
  }
  // A learned method's training seeds live in models_dir/<name>/seed*.wdtm; a folder that holds
  // them is the method (all its models), else the single file models_dir/<name>.wdtm.
  if (!is_path) {
    std::error_code ec;
    const fs::path seeds = models_dir / name_or_path;
    if (fs::is_directory(seeds, ec))
      for (const auto& entry : fs::directory_iterator(seeds, ec))
        if (entry.is_regular_file() && wildcard_match("seed*.wdtm", entry.path().filename().string()))
          return resolve_model_set(name_or_path + "=" + (seeds / "seed*.wdtm").string(), request);
  }
  const fs::path file = is_path ? fs::path(name_or_path) : models_dir / (name_or_path + ".wdtm");
  if (fs::is_directory(file))
    return unavailable(m, Error(file.string(), "", "is a folder, not a model file"));
  if (!fs::exists(file)) {
    if (is_path || !named) return unavailable(m, Error(file.string(), "", "model file not found"));
    return unavailable(m, Error("", "--methods",
                                "unknown method '" + name_or_path + "' (not oracle, wan or vslam, and no " +
                                    file.string() + ")"));
  }
  try {
    auto policy = std::make_shared<const LearnedPolicy>(load_learned_policy(file));
    const std::string name = m.name;
    m.factory = [name, policy](const GroundTruth&) { return std::make_unique<LearnedNavigator>(name, *policy); };
    m.needs_map = LearnedNavigator::kNeedsMap;
  } catch (const Error& e) {
    return unavailable(m, e);
  }
  return m;
}

namespace {

/// A task as the run prepares it: what the report sees (info: plan, field, category, fewest
/// actions) plus what only the episodes need.
struct TaskData {
  TaskInfo info;
  std::shared_ptr<const TaskGeometry> geometry;
  std::shared_ptr<const std::vector<Action>> fewest_plan;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::uint64_t world_seed(const std::string& map, int target_id, int seed) {
  return derive_seed({std::string_view(map), target_id, seed});
}

std::uint64_t navigator_seed(const std::string& method, const std::string& map, int target_id, int seed) {
  return derive_seed({std::string_view(method), std::string_view(map), target_id, seed});
}

BenchResult run_benchmark(const BenchConfig& config) {
  config.sim.validate();
  config.tracer.validate();
  if (config.seeds < 1) throw Error("", "--seeds", "must be at least 1");
  if (config.first_seed < 0) throw Error("", "seed", "must be at least 0");
  if (config.shard.count < 1 || config.shard.index < 1 || config.shard.index > config.shard.count)
    throw Error("", "--shard", "K/N needs 1 <= K <= N");
  BenchResult result;
  const auto t0 = std::chrono::steady_clock::now();
  ThreadPool pool(config.threads);

  // 1. Floor plans.
  std::vector<std::shared_ptr<const FloorPlan>> plans;
  for (const std::string& m : config.maps) {
    const std::filesystem::path file = resolve_map(m, config.maps_dir);
    // Results are keyed by the map's name: two files with one name would be merged silently.
    std::error_code ec;
    bool same_file = false;
    const MapSpec spec = load_map_spec(file);
    for (const auto& p : plans) {
      if (p->spec.name != spec.name) continue;
      if (std::filesystem::equivalent(p->spec.file, spec.file, ec)) {
        same_file = true;  // "P" and "maps/P.yaml": one map given twice
        break;
      }
      throw Error(file.string(), "name",
                  "map name '" + spec.name + "' is also the name of " + p->spec.file.string() +
                      " (give each map file its own name)");
    }
    if (same_file) continue;
    auto plan = std::make_shared<FloorPlan>(load_floor_plan(file));
    result.maps.push_back(plan->spec.name);
    plans.push_back(std::move(plan));
  }
  // 2. Tasks: fields (traced with the whole pool, one after another, or read from the cache).
  std::vector<TaskData> tasks;
  const auto stopping = [&] { return config.stop != nullptr && config.stop->load(); };
  for (const auto& plan : plans) {
    for (int id : config.targets) {
      if (stopping()) break;  // Ctrl-C while tracing: report what exists (nothing ran yet)
      const auto& targets = plan->spec.targets;
      auto it = std::find_if(targets.begin(), targets.end(), [&](const Target& t) { return t.id == id; });
      if (it == targets.end()) throw Error(plan->spec.file.string(), "targets", "no target with id " + std::to_string(id));
      TaskData t;
      t.info.map = plan->spec.name;
      t.info.target_id = id;
      t.info.category = static_cast<int>(it->category);
      t.info.plan = plan;
      t.info.target_index = static_cast<int>(it - targets.begin());
      bool cached = false;
      // A first run traces for tens of seconds: show it like the episodes (a cache hit prints nothing).
      Progress tracing("tracing " + plan->spec.name + std::to_string(id), plan->grid.free_count(), "cells",
                       config.progress);
      t.info.field = std::make_shared<const WirelessField>(load_or_trace_field(
          *plan, it->position, config.tracer, config.cache_dir / "fields", pool, &tracing, &cached));
      if (cached)
        tracing.discard();
      else
        tracing.finish();
      (cached ? result.fields_cached : result.fields_traced) += 1;
      if (it->category == TargetCategory::kCandidate) {
        // An unclassified target (a user's map) gets its category from the field at the start.
        const GridIndex s = t.info.field->spec().cell_of(plan->spec.start.position());
        t.info.category = t.info.field->has(s) ? static_cast<int>(t.info.field->at(s).link_state) : 2;
      }
      tasks.push_back(std::move(t));
    }
  }
  // 3. Geodesic fields and fewest actions, one task per worker.
  FewestActionsCache fewest_cache(config.cache_dir / "fewest_actions");
  pool.parallel_for(tasks.size(), [&](std::size_t i) {
    if (stopping()) return;
    TaskData& t = tasks[i];
    const FloorPlan& plan = *t.info.plan;
    t.geometry = make_task_geometry(plan, t.info.target_index);
    // The NPL denominator counts the robot's own actions: the run's step sizes.
    const auto r = fewest_cache.get(plan.grid, plan.spec.start,
                                    plan.spec.targets[static_cast<std::size_t>(t.info.target_index)].position,
                                    config.sim.steps);
    if (!r) throw Error(plan.spec.file.string(), "targets", "target " + std::to_string(t.info.target_id) +
                                                                  " cannot be reached by primitive actions");
    t.info.fewest_actions = std::max(1, r->count);
    t.fewest_plan = std::make_shared<const std::vector<Action>>(r->actions);
  });
  if (stopping()) {
    for (const MethodSpec& m : config.methods) result.methods.push_back(m.name);
    result.interrupted = true;
    result.prepare_seconds = seconds_since(t0);
    return result;
  }
  for (const auto& t : tasks) result.tasks.push_back(t.info);

  // 4. Methods.
  // One runnable entry per (method, model): a method with several models (training seeds) runs
  // each of them on every (task, seed).
  struct Runnable {
    const MethodSpec* method;
    int model;
    const NavigatorFactory* factory;
  };
  std::vector<Runnable> runnable;
  for (const MethodSpec& m : config.methods) {
    result.methods.push_back(m.name);
    if (!m.factory) {
      result.missing[m.name] = m.missing_reason;
      continue;
    }
    if (m.models.empty()) runnable.push_back({&m, 0, &m.factory});
    for (std::size_t k = 0; k < m.models.size(); ++k) runnable.push_back({&m, static_cast<int>(k), &m.models[k]});
  }
  result.prepare_seconds = seconds_since(t0);
  if (config.prepare_only) return result;

  // 5. Episodes: method-major, then task, then seed (the order of the records). A shard runs
  // every shard.count-th episode of that list, from shard.index - 1.
  const std::size_t per_method = tasks.size() * static_cast<std::size_t>(config.seeds);
  result.planned_episodes = config.prepare_only ? 0 : runnable.size() * per_method;
  const auto shard_count = static_cast<std::size_t>(config.shard.count);
  const auto shard_first = static_cast<std::size_t>(config.shard.index - 1);
  const std::size_t total = result.planned_episodes > shard_first
                                ? (result.planned_episodes - shard_first + shard_count - 1) / shard_count
                                : 0;
  std::vector<EpisodeRecord> records(total);
  std::vector<std::uint8_t> finished(total, 0);
  Progress progress("wdt_bench", total, "episodes", config.progress);
  std::mutex progress_mutex;
  auto last_progress = std::chrono::steady_clock::now();
  const auto t_run = std::chrono::steady_clock::now();
  std::atomic<std::int64_t> done_count{0};

  pool.parallel_for(total, [&](std::size_t slot) {
    if (config.stop != nullptr && config.stop->load()) return;
    const std::size_t e = shard_first + slot * shard_count;  // index in the whole list
    const Runnable& entry = runnable[e / per_method];
    const MethodSpec& method = *entry.method;
    const TaskData& t = tasks[(e % per_method) / static_cast<std::size_t>(config.seeds)];
    const int seed = config.first_seed + static_cast<int>(e % static_cast<std::size_t>(config.seeds));
    const auto te = std::chrono::steady_clock::now();
    SimConfig sim = config.sim;
    // The map is built for the navigators that plan on it (kNeedsMap); the others skip its cost.
    sim.mapping = method.needs_map;
    World world(sim);
    world.set_record_trajectory(config.record_paths);
    // Paired noise: the world's streams do not depend on the method (see runner.hpp).
    Task task{t.info.plan, t.info.field, t.info.target_index, world_seed(t.info.map, t.info.target_id, seed)};
    world.reset(task, t.geometry);
    std::unique_ptr<Navigator> nav = (*entry.factory)(GroundTruth(world, task, t.geometry, t.fewest_plan));
    RobotView view(world);
    nav->reset(TaskContext{navigator_seed(method.name, t.info.map, t.info.target_id, seed)}, view);
    EpisodeRecord& r = records[slot];
    r.key = {method.name, t.info.map, t.info.target_id, seed, entry.model};
    r.category = t.info.category;
    r.fewest_actions = t.info.fewest_actions;
    // Anatomy: every primitive action is counted as the world applies it, under the mode of the
    // command it belongs to (so decision steps count each of their primitives).
    EpisodeAnatomy& anatomy = r.anatomy;
    PrimitiveState prim;
    prim.key = r.key;
    world.set_primitive_observer([&](const World& w) {
      const int action = w.last_action();
      const int link = w.link_state();
      anatomy.forwards += action == static_cast<int>(Action::kForward) ? 1 : 0;
      anatomy.turns += action == static_cast<int>(Action::kForward) ? 0 : 1;
      anatomy.blocked_forwards += w.collided() ? 1 : 0;
      anatomy.mode_actions[static_cast<std::size_t>(prim.mode)] += 1;
      anatomy.link_actions[static_cast<std::size_t>(link)] += 1;
      if (!config.on_primitive) return;
      prim.step = w.steps();
      prim.action = action;
      prim.true_pose = w.true_pose();
      prim.estimated_pose = w.estimated_pose();
      prim.link_state = link;
      prim.collided = w.collided();
      const WirelessObservation& obs = w.wireless();
      const bool has_path = obs.mask[0] > 0;
      prim.snr1_db = has_path ? obs.features[obs::kSnr] : std::numeric_limits<float>::quiet_NaN();
      prim.aoa1_rad = has_path ? obs.features[obs::kAoa] : std::numeric_limits<float>::quiet_NaN();
      prim.distance_to_target = (w.true_pose().position() - w.task().target().position).norm();
      config.on_primitive(prim);
    });
    StepState state;
    state.key = r.key;
    int previous_mode = -1;
    while (!world.done()) {
      const NavCommand cmd = nav->act(view);
      const int mode = std::clamp(static_cast<int>(nav->mode()), 0, kNavModeCount - 1);
      anatomy.commands += 1;
      anatomy.mode_switches += previous_mode >= 0 && mode != previous_mode ? 1 : 0;
      previous_mode = mode;
      prim.mode = mode;
      prim.command = anatomy.commands;
      prim.decision = cmd.kind == NavCommand::Kind::kHeading;
      if (cmd.kind == NavCommand::Kind::kPrimitive) world.step(cmd.action);
      else world.step_heading(cmd.heading);
      if (config.on_step) {
        state.step = world.steps();
        state.true_pose = world.true_pose();
        state.estimated_pose = world.estimated_pose();
        state.action = std::max(0, world.last_action());
        state.wireless = world.wireless().features;
        state.n_paths = 0;
        for (float m : world.wireless().mask) state.n_paths += m > 0 ? 1 : 0;
        state.link_state = world.link_state();
        state.outage = world.wireless().outage;
        const WirelessField& field = *task.field;
        const GridIndex cell = field.spec().cell_of(world.true_pose().position());
        state.reflections.fill(0);
        state.transmissions.fill(0);
        state.diffractions.fill(0);
        if (field.has(cell)) {
          const Channel& ch = field.at(cell);
          for (int i = 0; i < std::min<int>(ch.n_paths, 5); ++i) {
            const auto k = static_cast<std::size_t>(i);
            state.reflections[k] = ch.paths[k].reflections;
            state.transmissions[k] = ch.paths[k].transmissions;
            state.diffractions[k] = ch.paths[k].diffractions;
          }
        }
        config.on_step(state);
      }
    }
    world.set_primitive_observer(nullptr);  // it refers to this scope
    anatomy.decisions = world.decisions();
    anatomy.replans = nav->replans();
    r.collisions = anatomy.blocked_forwards;
    r.success = world.success();
    r.actions = world.steps();
    r.final_distance = (world.true_pose().position() - task.target().position).norm();
    if (config.record_paths) {
      r.true_path = world.true_trajectory();
      r.estimated_path = world.estimated_trajectory();
    }
    r.wall_seconds = seconds_since(te);
    finished[slot] = 1;
    const std::int64_t done = ++done_count;
    progress.tick();
    if (config.on_episode) config.on_episode(r);
    if (config.on_progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(500) || done == static_cast<std::int64_t>(total)) {
        last_progress = now;
        RunProgress p;
        p.done = done;
        p.total = static_cast<std::int64_t>(total);
        p.elapsed_s = seconds_since(t_run);
        p.rate_per_s = p.elapsed_s > 0 ? static_cast<double>(done) / p.elapsed_s : 0;
        p.eta_s = p.rate_per_s > 0 ? static_cast<double>(p.total - done) / p.rate_per_s : 0;
        config.on_progress(p);
      }
    }
  }, 1);
  progress.finish();
  result.run_seconds = seconds_since(t_run);
  for (std::size_t slot = 0; slot < total; ++slot) {
    if (!finished[slot]) continue;
    result.records.push_back(std::move(records[slot]));
    result.episode_indices.push_back(shard_first + slot * shard_count);
  }
  result.interrupted = result.records.size() < total;
  return result;
}

void write_trajectory_pictures(const std::filesystem::path& dir, const BenchResult& result) {
  static const std::array<std::uint8_t, 3> kColours[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                                                         {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
  for (const TaskInfo& task : result.tasks) {
    std::vector<TrajectoryLayer> layers;
    for (std::size_t k = 0; k < result.methods.size(); ++k) {
      for (const EpisodeRecord& r : result.records) {
        if (r.key.method != result.methods[k] || r.key.map != task.map || r.key.target_id != task.target_id ||
            r.key.seed != 0)
          continue;
        TrajectoryLayer layer;
        layer.poses = r.true_path;
        layer.colour = kColours[k % 8];
        layer.label = r.key.method + (r.success ? "" : " (failed)");
        layers.push_back(std::move(layer));
      }
    }
    if (layers.empty()) continue;
    const FloorPlan& plan = *task.plan;
    write_episode_image(dir / "trajectories" / (task.map + std::to_string(task.target_id) + ".png"), plan.grid,
                        task.field.get(), plan.spec.start,
                        plan.spec.targets[static_cast<std::size_t>(task.target_index)].position, layers);
  }
}

std::uint64_t records_digest(const std::vector<EpisodeRecord>& records) {
  std::uint64_t h = 0;
  for (const EpisodeRecord& r : records) {
    std::string s = r.key.method + "|" + r.key.map + "|" + std::to_string(r.key.target_id) + "|" + std::to_string(r.key.seed) +
                    "|" + std::to_string(r.success) + "|" + std::to_string(r.actions) + "|" + std::to_string(r.collisions);
    if (r.key.model != 0) s += "|model" + std::to_string(r.key.model);  // one-model digests unchanged
    double fd = r.final_distance;
    std::uint64_t bits = 0;
    std::memcpy(&bits, &fd, sizeof bits);
    s += "|" + std::to_string(bits);
    h ^= mix64(hash64(s));  // order-independent
  }
  return h;
}

}  // namespace wdt
