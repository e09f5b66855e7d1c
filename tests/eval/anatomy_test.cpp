// Episode anatomy, paired noise and the explain tool, through the real runner on the hand-made
// room (tests/data/scene/room.yaml; its field is traced once into the test cache).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

#include "wdt/core/error.hpp"
#include "wdt/eval/explain.hpp"
#include "wdt/eval/report.hpp"
#include "wdt/eval/runner.hpp"
#include "wdt/planning/fewest_actions.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;

/// A navigator that plays a fixed script of commands, each with a mode, and then turns left
/// forever (the horizon ends the episode).
struct ScriptStep {
  NavCommand command;
  NavMode mode;
};
class ScriptedNavigator : public Navigator {
 public:
  ScriptedNavigator(std::string name, std::vector<ScriptStep> script, int replans)
      : name_(std::move(name)), script_(std::move(script)), replans_(replans) {}
  const std::string& name() const override { return name_; }
  void reset(const TaskContext& context, RobotView&) override {
    next_ = 0;
    seed_ = context.seed;
  }
  NavCommand act(RobotView&) override {
    if (next_ < script_.size()) {
      mode_ = script_[next_].mode;
      return script_[next_++].command;
    }
    mode_ = NavMode::kLookAround;
    return NavCommand::primitive(Action::kLeft);
  }
  NavMode mode() const override { return mode_; }
  int replans() const override { return replans_; }

 private:
  std::string name_;
  std::vector<ScriptStep> script_;
  int replans_;
  std::size_t next_ = 0;
  std::uint64_t seed_ = 0;
  NavMode mode_ = NavMode::kPolicy;
};

MethodSpec scripted(const std::string& name, std::vector<ScriptStep> script, int replans = 0) {
  MethodSpec m;
  m.name = name;
  m.factory = [=](const GroundTruth&) { return std::make_unique<ScriptedNavigator>(name, script, replans); };
  return m;
}

BenchConfig room_config() {
  BenchConfig c;
  c.maps_dir = fs::path(WDT_SOURCE_DIR) / "maps";
  c.models_dir = fs::path(WDT_SOURCE_DIR) / "models";
  c.cache_dir = fs::path(WDT_BINARY_DIR) / "test_cache";
  c.maps = {(fs::path(WDT_TEST_DATA) / "scene" / "room.yaml").string()};
  c.targets = {1};
  c.seeds = 2;
  c.threads = 2;
  c.progress = false;
  c.sim.horizon = 60;
  return c;
}

const NavCommand F = NavCommand::primitive(Action::kForward);
const NavCommand L = NavCommand::primitive(Action::kLeft);
const NavCommand R = NavCommand::primitive(Action::kRight);

TEST(Anatomy, ColumnsAddUpToTheActionsOfEveryEpisode) {
  BenchConfig c = room_config();
  // Primitives in three modes, decision steps (several primitives each, some blocked against the
  // room's walls), then the horizon; plus the oracle.
  std::vector<ScriptStep> script = {{F, NavMode::kPolicy},
                                    {F, NavMode::kPolicy},
                                    {L, NavMode::kExplore},
                                    {NavCommand::toward(0.0), NavMode::kFollowAoa},
                                    {NavCommand::toward(1.2), NavMode::kFollowAoa},
                                    {R, NavMode::kEscape},
                                    {NavCommand::toward(-2.0), NavMode::kApproach}};
  for (int i = 0; i < 12; ++i) script.push_back({F, NavMode::kTrack});  // into a wall: blocked forwards
  c.methods = {scripted("script", script, 5), resolve_method("oracle", c.models_dir)};
  const BenchResult r = run_benchmark(c);
  ASSERT_EQ(r.records.size(), 4u);
  for (const EpisodeRecord& e : r.records) {
    const EpisodeAnatomy& a = e.anatomy;
    SCOPED_TRACE(e.key.method + " seed " + std::to_string(e.key.seed));
    EXPECT_GT(e.actions, 0);
    EXPECT_EQ(a.forwards + a.turns, e.actions);
    EXPECT_EQ(std::accumulate(a.mode_actions.begin(), a.mode_actions.end(), 0), e.actions);
    EXPECT_EQ(std::accumulate(a.link_actions.begin(), a.link_actions.end(), 0), e.actions);
    EXPECT_EQ(a.blocked_forwards, e.collisions);
    EXPECT_LE(a.blocked_forwards, a.forwards);
    // The CSV's shares add up to 1.
    const std::vector<double> v = anatomy_values(e);
    EXPECT_NEAR(v[v.size() - 1] + v[v.size() - 2] + v[v.size() - 3], 1.0, 1e-12);
    EXPECT_EQ(v.size(), anatomy_columns().size());
  }
  const EpisodeRecord& s = r.records[0];
  ASSERT_EQ(s.key.method, "script");
  const EpisodeAnatomy& a = s.anatomy;
  EXPECT_EQ(a.decisions, 3);
  EXPECT_EQ(a.replans, 5);
  // The script, then one left turn per look-around command until the horizon.
  EXPECT_EQ(a.commands,
            static_cast<int>(script.size()) + a.mode_actions[static_cast<std::size_t>(NavMode::kLookAround)]);
  // One action per primitive command; the decision steps' primitives count under their modes.
  EXPECT_EQ(a.mode_actions[static_cast<std::size_t>(NavMode::kPolicy)], 2);
  EXPECT_EQ(a.mode_actions[static_cast<std::size_t>(NavMode::kExplore)], 1);
  EXPECT_EQ(a.mode_actions[static_cast<std::size_t>(NavMode::kEscape)], 1);
  EXPECT_GE(a.mode_actions[static_cast<std::size_t>(NavMode::kFollowAoa)], 2);
  EXPECT_GE(a.mode_actions[static_cast<std::size_t>(NavMode::kApproach)], 1);
  EXPECT_EQ(a.mode_actions[static_cast<std::size_t>(NavMode::kTrack)], 12);
  // policy -> explore -> follow_aoa -> escape -> approach -> track -> look_around.
  EXPECT_EQ(a.mode_switches, 6);
  EXPECT_GT(a.blocked_forwards, 0) << "twelve forwards from the room's far side must hit a wall";
  // episodes.csv carries the anatomy after the outcome columns, one value per column.
  const std::string csv = episodes_csv(r.records);
  EXPECT_NE(
      csv.find(",forwards,turns,blocked_forwards,decisions,commands,replans,mode_switches,actions_policy,"),
      std::string::npos);
  std::istringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
}

TEST(PairedNoise, TwoMethodsMeetTheSameNoiseUntilTheirActionsDiffer) {
  BenchConfig c = room_config();
  c.sim.horizon = 12;
  c.seeds = 3;
  // Same first six actions, then different ones.
  const std::vector<ScriptStep> a = {{F, {}}, {L, {}}, {F, {}}, {R, {}}, {F, {}}, {L, {}}, {F, {}}, {F, {}}};
  std::vector<ScriptStep> b(a.begin(), a.begin() + 6);
  b.push_back({R, {}});
  b.push_back({R, {}});
  c.methods = {scripted("a", a), scripted("b", b)};
  std::map<std::string, std::vector<StepState>> steps;  // method/seed -> wireless after each step
  std::mutex mutex;
  c.on_step = [&](const StepState& s) {
    std::lock_guard<std::mutex> lock(mutex);
    steps[s.key.method + std::to_string(s.key.seed)].push_back(s);
  };
  const BenchResult r = run_benchmark(c);
  ASSERT_EQ(r.records.size(), 6u);
  for (int seed = 0; seed < 3; ++seed) {
    const EpisodeRecord& ra = r.records[static_cast<std::size_t>(seed)];
    const EpisodeRecord& rb = r.records[static_cast<std::size_t>(3 + seed)];
    ASSERT_EQ(ra.key.method, "a");
    ASSERT_EQ(rb.key.method, "b");
    ASSERT_GE(ra.true_path.size(), 8u);
    ASSERT_GE(rb.true_path.size(), 8u);
    // Up to the first differing action (index 6), actuation and odometry noise are the same draws.
    for (std::size_t k = 0; k <= 6; ++k) {
      EXPECT_EQ(ra.true_path[k].x, rb.true_path[k].x) << "seed " << seed << " step " << k;
      EXPECT_EQ(ra.true_path[k].phi, rb.true_path[k].phi) << "seed " << seed << " step " << k;
      EXPECT_EQ(ra.estimated_path[k].y, rb.estimated_path[k].y) << "seed " << seed << " step " << k;
      EXPECT_EQ(ra.estimated_path[k].phi, rb.estimated_path[k].phi) << "seed " << seed << " step " << k;
    }
    EXPECT_NE(ra.true_path[7].phi, rb.true_path[7].phi) << "the seventh actions differ";
    // The sensor noise too: the same noisy wireless features after each common step.
    const auto& sa = steps["a" + std::to_string(seed)];
    const auto& sb = steps["b" + std::to_string(seed)];
    ASSERT_GE(sa.size(), 6u);
    ASSERT_GE(sb.size(), 6u);
    for (std::size_t k = 0; k < 6; ++k)
      EXPECT_EQ(sa[k].wireless, sb[k].wireless) << "seed " << seed << " step " << k;
  }
  // Different seeds do give different noise (the comparison above is not vacuous).
  EXPECT_NE(r.records[0].true_path[1].x, r.records[1].true_path[1].x);
}

TEST(PairedNoise, WorldSeedIgnoresTheMethodAndNavigatorSeedDoesNot) {
  EXPECT_NE(navigator_seed("wan", "P", 7, 3), navigator_seed("pirl", "P", 7, 3));
  EXPECT_NE(navigator_seed("wan", "P", 7, 3), world_seed("P", 7, 3));
  EXPECT_NE(world_seed("P", 7, 3), world_seed("P", 7, 4));
  EXPECT_NE(world_seed("P", 7, 3), world_seed("P", 8, 3));
}

TEST(Explain, OracleWithoutNoiseReplaysItsPlanStepByStep) {
  BenchConfig c = room_config();
  c.sim.horizon = 500;
  c.sim.actuation = {0, 0, 0};
  c.sim.odometry = {0, 0, 0};
  c.sim.wireless = {0, 0, 0};
  ExplainRequest req = parse_explain("oracle:" + c.maps[0] + ":1:4");
  const ExplainResult e = explain_episode(c, req);
  const EpisodeRecord& r = e.record();
  EXPECT_EQ(r.key.seed, 4);
  ASSERT_TRUE(r.success);
  const FloorPlan plan = load_floor_plan(c.maps[0]);
  const auto fewest = fewest_actions(plan.grid, plan.spec.start, plan.spec.targets[0].position, c.sim.steps);
  ASSERT_TRUE(fewest);
  ASSERT_EQ(e.steps.size(), fewest->actions.size());
  ASSERT_EQ(static_cast<int>(e.steps.size()), r.actions);
  int forwards = 0, blocked = 0;
  std::array<int, 3> links{};
  for (std::size_t k = 0; k < e.steps.size(); ++k) {
    EXPECT_EQ(e.steps[k].step, static_cast<int>(k) + 1);
    EXPECT_EQ(e.steps[k].action, static_cast<int>(fewest->actions[k])) << "step " << k + 1;
    EXPECT_EQ(e.steps[k].true_pose.x, r.true_path[k + 1].x);
    EXPECT_EQ(e.steps[k].true_pose.y, r.true_path[k + 1].y);
    forwards += e.steps[k].action == 0 ? 1 : 0;
    blocked += e.steps[k].collided ? 1 : 0;
    links[static_cast<std::size_t>(e.steps[k].link_state)] += 1;
  }
  EXPECT_EQ(forwards, r.anatomy.forwards);
  EXPECT_EQ(blocked, r.anatomy.blocked_forwards);
  EXPECT_EQ(links, r.anatomy.link_actions);
  EXPECT_NEAR(e.steps.back().distance_to_target, r.final_distance, 1e-12);
  // The CSV: a header and one row per action, the action letters in plan order.
  std::istringstream csv(explain_csv(e));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("step,command,decision,action,mode,", 0), 0u);
  std::size_t k = 0;
  while (std::getline(csv, line)) {
    ASSERT_LT(k, fewest->actions.size());
    std::istringstream fields(line);
    std::string step, command, decision, action, mode;
    std::getline(fields, step, ',');
    std::getline(fields, command, ',');
    std::getline(fields, decision, ',');
    std::getline(fields, action, ',');
    std::getline(fields, mode, ',');
    EXPECT_EQ(action, std::string(1, "FLR"[static_cast<int>(fewest->actions[k])]));
    EXPECT_EQ(mode, nav_mode_name(e.steps[k].mode));
    ++k;
  }
  EXPECT_EQ(k, fewest->actions.size());
  const fs::path png = fs::path(WDT_BINARY_DIR) / "explain_test" / "explain.png";
  fs::create_directories(png.parent_path());
  write_explain_png(png, e);
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST(Explain, AMethodOfSeveralModelsAsksForOneFile) {
  BenchConfig c = room_config();
  const fs::path models = fs::path(WDT_BINARY_DIR) / "explain_models";
  fs::remove_all(models);
  fs::create_directories(models / "two");
  for (const char* seed : {"seed1.wdtm", "seed2.wdtm"})
    fs::copy_file(fs::path(WDT_TEST_DATA) / "policy" / "const_heading.wdtm", models / "two" / seed);
  c.models_dir = models;
  std::string message = "no error";
  try {
    explain_episode(c, parse_explain("two:" + c.maps[0] + ":1:0"));
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("--explain"), std::string::npos) << message;
  EXPECT_NE(message.find("'two' has 2 models"), std::string::npos) << message;
  EXPECT_NE(message.find("seed1.wdtm:"), std::string::npos) << message;
  // The file it names runs.
  const ExplainResult e =
      explain_episode(c, parse_explain((models / "two" / "seed1.wdtm").string() + ":" + c.maps[0] + ":1:0"));
  EXPECT_EQ(static_cast<int>(e.steps.size()), e.record().actions);
}

TEST(Explain, BadRequestsNameTheOptionAndTheProblem) {
  const auto message = [](const std::string& s) {
    try {
      parse_explain(s);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("wan:P:7").find("--explain"), std::string::npos);
  EXPECT_NE(message("wan:P:7").find("METHOD:MAP:TARGET:SEED"), std::string::npos);
  EXPECT_NE(message("wan:P:x:0").find("target 'x'"), std::string::npos);
  EXPECT_NE(message("wan:P:7:-1").find("seed '-1'"), std::string::npos);
  EXPECT_NE(message(":P:7:0").find("needs a method"), std::string::npos);
  const ExplainRequest r = parse_explain("models/my:policy.wdtm:P:7:3");
  EXPECT_EQ(r.method, "models/my:policy.wdtm");
  EXPECT_EQ(r.map, "P");
  EXPECT_EQ(r.target_id, 7);
  EXPECT_EQ(r.seed, 3);
}

}  // namespace
}  // namespace wdt
