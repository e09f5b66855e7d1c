#include "wdt/eval/explain.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "wdt/core/error.hpp"
#include "wdt/sim/episode_image.hpp"

namespace wdt {

ExplainRequest parse_explain(const std::string& text) {
  // Split at the last three colons: METHOD may be a path, TARGET and SEED are integers.
  std::vector<std::string> parts;
  std::string rest = text;
  for (int i = 0; i < 3; ++i) {
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos)
      throw Error("", "--explain", "'" + text + "' is not METHOD:MAP:TARGET:SEED (e.g. wan:P:7:0)");
    parts.insert(parts.begin(), rest.substr(colon + 1));
    rest.resize(colon);
  }
  ExplainRequest r;
  r.method = rest;
  r.map = parts[0];
  if (r.method.empty() || r.map.empty())
    throw Error("", "--explain", "'" + text + "' needs a method and a map (METHOD:MAP:TARGET:SEED)");
  const auto to_int = [&](const std::string& s, const char* what, int lo) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (s.empty() || used != s.size() || v < lo)
      throw Error("", "--explain",
                  std::string(what) + " '" + s + "' is not an integer >= " + std::to_string(lo));
    return v;
  };
  r.target_id = to_int(parts[1], "target", 1);
  r.seed = to_int(parts[2], "seed", 0);
  return r;
}

ExplainResult explain_episode(BenchConfig config, const ExplainRequest& request) {
  config.maps = {request.map};
  config.targets = {request.target_id};
  config.seeds = 1;
  config.first_seed = request.seed;
  config.methods = {resolve_method(request.method, config.models_dir, MethodRequest::kNamed)};
  // A method of several models (one per training seed) would run one episode each.
  const MethodSpec& method = config.methods.front();
  if (method.models.size() > 1) {
    throw Error("", "--explain",
                "'" + request.method + "' has " + std::to_string(method.models.size()) + " models (" +
                    method.model_files.front() + " ... " + method.model_files.back() +
                    "): name one file, e.g. " + method.model_files.front() + ":" + request.map + ":" +
                    std::to_string(request.target_id) + ":" + std::to_string(request.seed));
  }
  config.threads = 1;
  config.record_paths = true;
  ExplainResult out;
  // One episode on one thread: the callback needs no lock.
  config.on_primitive = [&out](const PrimitiveState& s) { out.steps.push_back(s); };
  out.run = run_benchmark(config);
  if (out.run.records.size() != 1) throw Error("", "--explain", "the episode did not finish (interrupted)");
  return out;
}

const char* nav_mode_name(int mode) {
  return mode >= 0 && mode < kNavModeCount ? kNavModeNames[static_cast<std::size_t>(mode)] : "unknown";
}

std::string explain_csv(const ExplainResult& e) {
  static const char* kActions[] = {"F", "L", "R"};
  std::ostringstream o;
  o << "step,command,decision,action,mode,true_x,true_y,true_phi,est_x,est_y,est_phi,link_state,collided,"
       "snr1_db,aoa1_rad,distance_to_target_m\n";
  const auto opt = [](float v) -> std::string {
    if (!std::isfinite(v)) return "";
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", static_cast<double>(v));
    return b;
  };
  for (const PrimitiveState& s : e.steps) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d,%d,%d,%s,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%d,", s.step, s.command,
                  s.decision ? 1 : 0, kActions[std::clamp(s.action, 0, 2)], nav_mode_name(s.mode),
                  s.true_pose.x, s.true_pose.y, s.true_pose.phi, s.estimated_pose.x, s.estimated_pose.y,
                  s.estimated_pose.phi, s.link_state, s.collided ? 1 : 0);
    o << buf << opt(s.snr1_db) << "," << opt(s.aoa1_rad) << ",";
    std::snprintf(buf, sizeof buf, "%.4f\n", s.distance_to_target);
    o << buf;
  }
  return o.str();
}

void write_explain_png(const std::filesystem::path& file, const ExplainResult& e) {
  // One colour per mode (R, G, B); a layer per run of equal mode, labelled once per mode.
  static const std::array<std::uint8_t, 3> kModeColours[kNavModeCount] = {
      {31, 119, 180},  {44, 160, 44}, {255, 127, 14}, {214, 39, 40},
      {148, 103, 189}, {140, 86, 75}, {227, 119, 194}};
  const TaskInfo& task = e.run.tasks.front();
  const FloorPlan& plan = *task.plan;
  std::vector<TrajectoryLayer> layers;
  std::array<bool, kNavModeCount> labelled{};
  Pose2 previous = plan.spec.start;
  for (std::size_t i = 0; i < e.steps.size(); ++i) {
    const int mode = std::clamp(e.steps[i].mode, 0, kNavModeCount - 1);
    if (layers.empty() || i == 0 || e.steps[i - 1].mode != e.steps[i].mode) {
      TrajectoryLayer layer;
      layer.colour = kModeColours[mode];
      if (!labelled[static_cast<std::size_t>(mode)])
        layer.label = std::string("mode: ") + nav_mode_name(mode);
      labelled[static_cast<std::size_t>(mode)] = true;
      layer.poses.push_back(previous);  // joins the previous run
      layers.push_back(std::move(layer));
    }
    layers.back().poses.push_back(e.steps[i].true_pose);
    previous = e.steps[i].true_pose;
  }
  TrajectoryLayer estimate;
  estimate.poses = e.record().estimated_path;
  estimate.colour = {90, 90, 90};
  estimate.label = "estimate";
  estimate.dashed = true;
  layers.push_back(std::move(estimate));
  write_episode_image(file, plan.grid, task.field.get(), plan.spec.start,
                      plan.spec.targets[static_cast<std::size_t>(task.target_index)].position, layers);
}

}  // namespace wdt
