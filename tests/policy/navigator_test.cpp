#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/eval/runner.hpp"
#include "wdt/planning/fewest_actions.hpp"
#include "wdt/policy/learned.hpp"
#include "wdt/policy/oracle.hpp"
#include "wdt/policy/vslam.hpp"
#include "wdt/policy/wan.hpp"
#include "wdt/rf/field_builder.hpp"
#include "wdt/scene/map_file.hpp"
#include "wdt/sim/vec_env.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;
const fs::path kPolicyData = fs::path(WDT_TEST_DATA) / "policy";

/// The fixture room (tests/data/scene) with its traced fields, loaded once.
struct Room {
  std::shared_ptr<const FloorPlan> plan;
  std::vector<std::shared_ptr<const WirelessField>> fields;
  Room() {
    plan = std::make_shared<FloorPlan>(load_floor_plan(fs::path(WDT_TEST_DATA) / "scene" / "room.yaml"));
    ThreadPool pool(2);
    for (const Target& t : plan->spec.targets)
      fields.push_back(std::make_shared<WirelessField>(
          load_or_trace_field(*plan, t.position, TracerConfig{}, fs::path(WDT_BINARY_DIR) / "test_cache" / "fields", pool)));
  }
};
const Room& room() {
  static const Room r;
  return r;
}

std::unique_ptr<Navigator> make_oracle(const GroundTruth& truth) {
  return std::make_unique<OracleNavigator>(truth);
}

/// Mean NPL bound of the noisy oracle on the fixture room (Oracle.NoisyNplStaysNearTheOptimum).
constexpr double kOracleNoisyNplBound = 1.10;

float in_prev_heading(VecEnv& env) { return env.prev()[obs::kPrevHeading]; }

SimConfig noise_free() {
  SimConfig c;
  c.actuation = {0, 0, 0};
  c.odometry = {0, 0, 0};
  c.wireless = {0, 0, 0};
  return c;
}

/// Runs one episode of the navigator `make` builds (as the benchmark runner does: world first,
/// then the navigator, offered the ground truth); returns the world at the end.
std::unique_ptr<World> run(const NavigatorFactory& make, bool needs_map, int target_index, SimConfig cfg,
                           std::uint64_t seed = 1) {
  cfg.mapping = cfg.mapping || needs_map;
  auto world = std::make_unique<World>(cfg);
  const Task task{room().plan, room().fields[static_cast<std::size_t>(target_index)], target_index, seed};
  auto geometry = make_task_geometry(*task.plan, target_index);
  world->reset(task, geometry);
  const std::unique_ptr<Navigator> nav = make(GroundTruth(*world, task, geometry));
  RobotView view(*world);
  nav->reset(TaskContext{task.seed}, view);
  while (!world->done()) {
    const NavCommand c = nav->act(view);
    if (c.kind == NavCommand::Kind::kPrimitive) world->step(c.action);
    else world->step_heading(c.heading);
  }
  return world;
}

TEST(Oracle, NoiseFreeTakesTheFewestActions) {
  for (int t = 0; t < 2; ++t) {
    const auto w = run(make_oracle, false, t, noise_free());
    ASSERT_TRUE(w->success()) << "target " << t;
    const auto fewest = fewest_actions(room().plan->grid, room().plan->spec.start,
                                       room().plan->spec.targets[static_cast<std::size_t>(t)].position,
                                       SimConfig{}.steps);
    ASSERT_TRUE(fewest);
    EXPECT_EQ(w->steps(), fewest->count);
    // Exactly the plan: its noise-free replay ends where the robot did, bit for bit.
    Pose2 end = room().plan->spec.start;
    for (Action a : fewest->actions) end = apply_action(end, a, SimConfig{}.steps);
    EXPECT_EQ(w->true_pose().x, end.x);
    EXPECT_EQ(w->true_pose().y, end.y);
    EXPECT_EQ(w->true_pose().phi, end.phi);
  }
}

TEST(Oracle, SucceedsWithNoise) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const auto w = run(make_oracle, false, 0, SimConfig{}, seed);
    EXPECT_TRUE(w->success()) << "seed " << seed;
    EXPECT_LT(w->steps(), 80);
  }
}

// With the default actuation noise (1.5 deg heading per action, 2.5 / 1.5 cm forward / lateral)
// the careful tracker stays close to the noise-free optimum on the fixture room: mean NPL over
// 40 fixed episodes (both targets, seeds 0..19) at most 1.10. Measured: 1.01 with the tracker of
// docs/planning.md "Oracle"; the earlier one (aim 0.5 m ahead, turn on every 5 deg of error) took
// 1.24 on the same episodes, so the bound fails for it.
TEST(Oracle, NoisyNplStaysNearTheOptimum) {
  double sum = 0.0;
  int n = 0;
  for (int t = 0; t < 2; ++t) {
    const auto fewest = fewest_actions(room().plan->grid, room().plan->spec.start,
                                       room().plan->spec.targets[static_cast<std::size_t>(t)].position,
                                       SimConfig{}.steps);
    ASSERT_TRUE(fewest);
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const auto w = run(make_oracle, false, t, SimConfig{}, seed);
      ASSERT_TRUE(w->success()) << "target " << t << " seed " << seed;
      sum += static_cast<double>(w->steps()) / fewest->count;
      ++n;
    }
  }
  const double npl = sum / n;
  RecordProperty("oracle_noisy_npl", std::to_string(npl));
  EXPECT_LE(npl, kOracleNoisyNplBound) << "mean NPL " << npl;
  EXPECT_GE(npl, 1.0);
}

TEST(Learned, ConstantPolicyPicksItsBinAndResetsState) {
  const LearnedPolicy policy = load_learned_policy(kPolicyData / "const_heading.wdtm");
  EXPECT_EQ(policy.heading_bins, 24);
  EXPECT_FALSE(policy.uses_map());  // a model of the pre-map contract still loads and runs
  LearnedNavigator nav("fixture", policy);
  World world(noise_free());
  const Task task{room().plan, room().fields[0], 0, 1};
  world.reset(task);
  RobotView view(world);
  nav.reset(TaskContext{task.seed}, view);
  const NavCommand c = nav.act(view);
  EXPECT_EQ(c.kind, NavCommand::Kind::kHeading);
  EXPECT_NEAR(c.heading, kPi / 2, 1e-6);  // bin 6 of 24 (float32, as the trainer sends it)
  EXPECT_EQ(c.heading, static_cast<double>(heading_of_bin(6, 24)));
  // The inputs are exactly what the vector environment writes.
  const PolicyInputs in = policy_inputs(view);
  EXPECT_EQ(in.total_snr[0], world.wireless().total_snr_db);
  EXPECT_EQ(in.pose[0], 0.0f);
  EXPECT_EQ(in.prev[0], -1.0f);
}

// The learned navigator's headings go through the world's decision executor on the robot's map
// (the runner turns mapping on for it): the fixture policy always heads 90 deg left, into the
// room's walls, yet once they are on the map no decision step drives into one. Without a map
// the same policy walks the straight line into them.
TEST(Learned, HeadingsIntoMappedWallsNeverCollide) {
  const MethodSpec spec = resolve_method("const_heading", kPolicyData);
  ASSERT_TRUE(spec.factory);
  EXPECT_TRUE(spec.needs_map);
  const auto collisions = [&](bool mapping, int* blocked) {
    SimConfig cfg = noise_free();
    cfg.mapping = mapping;
    World world(cfg);
    const Task task{room().plan, room().fields[0], 0, 1};
    auto geometry = make_task_geometry(*task.plan, 0);
    world.reset(task, geometry);
    const std::unique_ptr<Navigator> nav = spec.factory(GroundTruth(world, task, geometry));
    RobotView view(world);
    nav->reset(TaskContext{task.seed}, view);
    int n = 0;
    for (int k = 0; k < 60 && !world.done(); ++k) {
      const NavCommand c = nav->act(view);
      EXPECT_EQ(c.kind, NavCommand::Kind::kHeading);
      const StepResult r = world.step_heading(c.heading);
      n += r.reward[kRewCollision] > 0.0f ? 1 : 0;
      *blocked += r.blocked ? 1 : 0;
    }
    return n;
  };
  int blocked_mapped = 0, blocked_blind = 0;
  EXPECT_EQ(collisions(true, &blocked_mapped), 0);
  EXPECT_GE(collisions(false, &blocked_blind), 1);
  EXPECT_EQ(blocked_blind, 0);  // no map, nothing is known to be in the way
}

// The truth reaches the oracle alone, by type: the robot's view hands out no world, and only the
// oracle is built from a GroundTruth.
template <typename V>
concept HandsOutTheWorld = requires(V& v) { v.privileged(); } || requires(V& v) { v.world(); } ||
                           requires(V& v) { v.true_pose(); } || requires(V& v) { v.task(); };
static_assert(!HandsOutTheWorld<RobotView>, "RobotView must not expose the true state");
static_assert(!std::is_convertible_v<RobotView&, const World&>);
static_assert(std::is_constructible_v<OracleNavigator, GroundTruth>);
static_assert(!std::is_default_constructible_v<OracleNavigator>, "the oracle needs the truth");
static_assert(!std::is_constructible_v<WanNavigator, GroundTruth>);
static_assert(
    !std::is_constructible_v<WanNavigator, std::shared_ptr<const LinkStateClassifier>, GroundTruth>);
static_assert(!std::is_constructible_v<VslamNavigator, GroundTruth>);
static_assert(!std::is_constructible_v<LearnedNavigator, std::string, LearnedPolicy, GroundTruth>);
static_assert(std::is_same_v<decltype(TaskContext{}.seed), std::uint64_t> &&
                  sizeof(TaskContext) == sizeof(std::uint64_t),
              "every navigator's context is its seed, nothing of the task");

TEST(Learned, InputsEqualTheVectorEnvironmentsRows) {
  // One env, one task: VecEnv runs episode 0 with seed derive_seed({seed, 0, 0, "episode"}); the
  // same world stepped the same way gives the learned navigator's inputs.
  const std::uint64_t seed = 11;
  const std::uint64_t episode_seed = derive_seed({seed, 0, std::int64_t{0}, "episode"});
  const Task task{room().plan, room().fields[0], 0, episode_seed};
  VecEnv env({task}, 1, SimConfig{}, seed);
  World world{SimConfig{}};
  world.reset(task);
  RobotView view(world);
  const float headings[] = {heading_of_bin(12, 24), heading_of_bin(3, 24), 0.7f};
  for (float h : headings) {
    env.step_heading(&h);
    world.step_heading(h);
    PolicyInputs in = policy_inputs(view);
    const ObservationRow rows = in.rows();
    for (std::size_t g = 0; g < kObsGroups.size(); ++g)
      for (int k = 0; k < kObsGroups[g].size; ++k)
        EXPECT_EQ(rows[g][k], env.observation(static_cast<ObsGroup>(g))[k])
            << kObsGroups[g].name << "[" << k << "]";
  }
  EXPECT_EQ(in_prev_heading(env), static_cast<float>(0.7f));
}

// NAME=PATTERN: one method with every matching model file (training seeds), sorted by name.
TEST(Learned, ModelSetPatternResolvesEveryMatchingFile) {
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "model_set";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"seed2.wdtm", "seed1.wdtm", "other.wdtm"})
    fs::copy_file(kPolicyData / "const_heading.wdtm", dir / f);
  const MethodSpec m = resolve_method("pirl=" + (dir / "seed*.wdtm").string(), kPolicyData, MethodRequest::kNamed);
  EXPECT_EQ(m.name, "pirl");
  ASSERT_EQ(m.model_files.size(), 2u);
  EXPECT_EQ(fs::path(m.model_files[0]).filename(), "seed1.wdtm");
  EXPECT_EQ(fs::path(m.model_files[1]).filename(), "seed2.wdtm");
  EXPECT_EQ(m.models.size(), 2u);
  EXPECT_TRUE(m.factory && m.needs_map);
  try {
    resolve_method("pirl=" + (dir / "none*.wdtm").string(), kPolicyData, MethodRequest::kNamed);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no model file matches"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(resolve_method("pirl=" + (dir / "none*.wdtm").string(), kPolicyData).missing_reason.empty());
  fs::remove_all(dir);
}

// A method's name finds its training seeds: models/<name>/seed*.wdtm when that folder holds any,
// else the single file models/<name>.wdtm.
TEST(Learned, MethodNameFindsItsSeedFolderBeforeTheSingleFile) {
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "models_by_name";
  fs::remove_all(dir);
  fs::create_directories(dir / "pirl");
  fs::create_directories(dir / "nprl");
  fs::copy_file(kPolicyData / "const_heading.wdtm", dir / "pirl.wdtm");
  for (const char* f : {"seed2.wdtm", "seed1.wdtm", "notes.wdtm"})
    fs::copy_file(kPolicyData / "const_heading.wdtm", dir / "pirl" / f);
  fs::copy_file(kPolicyData / "const_heading.wdtm", dir / "nprl.wdtm");  // its folder holds no seed
  const MethodSpec pirl = resolve_method("pirl", dir, MethodRequest::kNamed);
  EXPECT_EQ(pirl.name, "pirl");
  ASSERT_EQ(pirl.model_files.size(), 2u);
  EXPECT_EQ(fs::path(pirl.model_files[0]), dir / "pirl" / "seed1.wdtm");
  EXPECT_EQ(fs::path(pirl.model_files[1]), dir / "pirl" / "seed2.wdtm");
  const MethodSpec nprl = resolve_method("nprl", dir, MethodRequest::kNamed);
  EXPECT_TRUE(nprl.models.empty());
  EXPECT_TRUE(nprl.factory);
  fs::remove_all(dir);
}

TEST(Learned, BadPolicyFilesAreRejectedWithTheirReason) {
  try {
    load_learned_policy(kPolicyData / "always_los.wdtm");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("always_los.wdtm"), std::string::npos) << e.what();
  }
  const fs::path truncated = fs::path(WDT_BINARY_DIR) / "truncated_policy.wdtm";
  const std::string bytes = read_file(kPolicyData / "const_heading.wdtm");
  write_file_atomic(truncated, bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(load_learned_policy(truncated), Error);
  // The runner reports a bad or missing model as missing, never throws.
  fs::create_directories(fs::path(WDT_BINARY_DIR) / "bad_models");
  write_file_atomic(fs::path(WDT_BINARY_DIR) / "bad_models" / "pirl.wdtm", bytes.substr(0, 100));
  const MethodSpec bad = resolve_method("pirl", fs::path(WDT_BINARY_DIR) / "bad_models");
  EXPECT_FALSE(bad.factory);
  EXPECT_NE(bad.missing_reason.find("pirl.wdtm"), std::string::npos) << bad.missing_reason;
  const MethodSpec none = resolve_method("nprl", fs::path(WDT_BINARY_DIR) / "bad_models");
  EXPECT_NE(none.missing_reason.find("not found"), std::string::npos);
  EXPECT_TRUE(resolve_method("const_heading", kPolicyData).factory);
}

// A method the user names must load: an unknown name, a truncated model or a missing path is an
// Error naming it; a .wdtm path is a learned method named by its stem.
TEST(Learned, NamedMethodsThatCannotLoadAreErrors) {
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "named_models";
  fs::create_directories(dir);
  const std::string bytes = read_file(kPolicyData / "const_heading.wdtm");
  write_file_atomic(dir / "pirl.wdtm", bytes.substr(0, 100));
  const auto error_of = [&](const std::string& name) -> std::string {
    try {
      resolve_method(name, dir, MethodRequest::kNamed);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("pirl").find((dir / "pirl.wdtm").string()), std::string::npos) << error_of("pirl");
  EXPECT_NE(error_of("no_such").find("--methods: unknown method 'no_such'"), std::string::npos)
      << error_of("no_such");
  EXPECT_NE(error_of((dir / "absent.wdtm").string()).find("absent.wdtm: model file not found"),
            std::string::npos);
  EXPECT_NE(error_of("wan").find("link_state.wdtm: not found"), std::string::npos) << error_of("wan");
  const MethodSpec by_path =
      resolve_method((kPolicyData / "const_heading.wdtm").string(), dir, MethodRequest::kNamed);
  EXPECT_EQ(by_path.name, "const_heading");
  EXPECT_TRUE(by_path.factory);
  // The default set still reports them as missing.
  EXPECT_FALSE(resolve_method("pirl", dir).factory);
  EXPECT_NE(resolve_method("nprl", dir).missing_reason.find("not found"), std::string::npos);
}

TEST(Wan, FollowsTheAoaWhenItBelievesLos) {
  auto los = std::make_shared<const LinkStateClassifier>(load_link_state_classifier(kPolicyData / "always_los.wdtm"));
  const auto make = [&](const GroundTruth&) { return std::make_unique<WanNavigator>(los); };
  for (int t = 0; t < 2; ++t) {
    const auto w = run(make, WanNavigator::kNeedsMap, t, noise_free());
    EXPECT_TRUE(w->success()) << "target " << t;
    // Target 1 hides behind the pillar from the start: its strongest path is a reflection, and the
    // walk along it, re-acquiring at the wall, still gets there within a few times the fewest.
    const auto fewest =
        fewest_actions(room().plan->grid, room().plan->spec.start,
                       room().plan->spec.targets[static_cast<std::size_t>(t)].position, SimConfig{}.steps);
    EXPECT_LE(w->steps(), 3 * fewest->count) << "target " << t;
  }
}

TEST(Wan, ExploresWhenItBelievesNlos2) {
  auto nlos = std::make_shared<const LinkStateClassifier>(load_link_state_classifier(kPolicyData / "always_nlos2.wdtm"));
  WanNavigator wan(nlos);
  EXPECT_EQ(wan.classify(WirelessObservation{}), 2);  // outage reads 2
  SimConfig cfg = noise_free();
  cfg.horizon = 300;
  const auto make = [&](const GroundTruth&) { return std::make_unique<WanNavigator>(nlos); };
  const auto w = run(make, WanNavigator::kNeedsMap, 0, cfg);
  EXPECT_GT(w->steps(), 0);
  EXPECT_THROW(load_link_state_classifier(kPolicyData / "const_heading.wdtm"), Error);
}

/// One WAN episode on the room: the mode of every command, and the world at the end. `check`
/// runs before each command is stepped (the navigator, its view, the command).
using WanCheck = std::function<void(const WanNavigator&, const RobotView&, const NavCommand&)>;
std::pair<std::unique_ptr<World>, std::vector<NavMode>> run_wan(
    const char* classifier_file, WanOptions options, int target_index, SimConfig cfg, std::uint64_t seed = 1,
    const WanCheck& check = {}, std::shared_ptr<const FloorPlan> plan = nullptr) {
  auto c =
      std::make_shared<const LinkStateClassifier>(load_link_state_classifier(kPolicyData / classifier_file));
  std::vector<NavMode> modes;
  cfg.mapping = true;
  auto world = std::make_unique<World>(cfg);
  const Task task{plan ? plan : room().plan, room().fields[static_cast<std::size_t>(target_index)],
                  target_index, seed};
  world->reset(task);
  WanNavigator wan(c, options);
  RobotView view(*world);
  wan.reset(TaskContext{task.seed}, view);
  while (!world->done()) {
    const NavCommand command = wan.act(view);
    EXPECT_EQ(command.kind, NavCommand::Kind::kPrimitive) << "WAN commands primitive actions";
    if (check) check(wan, view, command);
    world->step(command.action);
    modes.push_back(wan.mode());
  }
  return {std::move(world), modes};
}

std::size_t fewest_count(const FloorPlan& plan, int target_index) {
  const auto fewest =
      fewest_actions(plan.grid, plan.spec.start,
                     plan.spec.targets[static_cast<std::size_t>(target_index)].position, SimConfig{}.steps);
  return fewest ? fewest->count : 0;
}

// In LOS without noise the strongest path's AoA is the target's direction and its SNR its
// distance: WAN walks it straight, with at most 1.15 x the fewest actions (turns counted). Target
// 2 of the room is in sight of the start; from the start as the map file has it (facing it) and
// turned away by 90 and 180 deg, so that the walk starts with the turns.
TEST(Wan, ReachesALosTargetWithinFifteenPercentOfTheFewestActions) {
  for (const double heading_deg : {90.0, 0.0, -90.0}) {
    auto plan = std::make_shared<FloorPlan>(*room().plan);
    plan->spec.start.phi = heading_deg * kPi / 180.0;
    const std::size_t fewest = fewest_count(*plan, 1);
    ASSERT_GT(fewest, 0u);
    const auto [w, modes] = run_wan("always_los.wdtm", WanOptions{}, 1, noise_free(), 1, {}, plan);
    ASSERT_TRUE(w->success()) << heading_deg;
    EXPECT_LE(static_cast<double>(w->steps()), 1.15 * static_cast<double>(fewest))
        << "start heading " << heading_deg << " deg: " << w->steps() << " actions, fewest " << fewest;
    // All of it is the approach: the geometry (heading + AoA = AoD + pi) confirms the path straight.
    for (NavMode m : modes) EXPECT_EQ(m, NavMode::kApproach);
  }
}

// The geometric test overrules the classifier: a path that arrives straight from the Tx is walked
// even when the classifier calls the link 2+-NLOS (target 2, in sight), and a reflection is not
// approached when it calls it LOS (target 1, behind the pillar from the start: the first
// commands follow the reflected path).
TEST(Wan, ApproachesWhatArrivesStraightWhateverTheClassifierSays) {
  SimConfig cfg = noise_free();
  const auto [w, modes] = run_wan("always_nlos2.wdtm", WanOptions{}, 1, cfg);
  EXPECT_TRUE(w->success());
  ASSERT_FALSE(modes.empty());
  EXPECT_EQ(modes.front(), NavMode::kApproach);
  const auto [w2, modes2] = run_wan("always_los.wdtm", WanOptions{}, 0, cfg);
  EXPECT_TRUE(w2->success());
  ASSERT_FALSE(modes2.empty());
  EXPECT_EQ(modes2.front(), NavMode::kFollowAoa);
}

TEST(Wan, ModesSayExplorationInNlos2AndEscapeAfterALoop) {
  SimConfig cfg = noise_free();
  cfg.horizon = 200;
  // The geometric approach off (no residual passes a 0 deg test): the classifier alone decides.
  WanOptions classifier_only;
  classifier_only.los_check_deg = 0.0;
  const auto [w, modes] = run_wan("always_nlos2.wdtm", classifier_only, 0, cfg);
  ASSERT_FALSE(modes.empty());
  EXPECT_EQ(std::count(modes.begin(), modes.end(), NavMode::kFollowAoa), 0);
  EXPECT_EQ(std::count(modes.begin(), modes.end(), NavMode::kApproach), 0);
  EXPECT_GT(std::count(modes.begin(), modes.end(), NavMode::kExplore), 0);
  // And with LOS predicted it follows the AoA instead.
  const auto [w1, modes1] = run_wan("always_los.wdtm", classifier_only, 0, cfg);
  EXPECT_GT(std::count(modes1.begin(), modes1.end(), NavMode::kFollowAoa), 0);
  // Loop escape: a cell entered more than loop_visits times starts escape_steps of exploration.
  // With loop_visits 0 the start cell's first entry already counts as a loop: the episode opens
  // with escape_steps of escape, then WAN's own modes.
  WanOptions loopy = classifier_only;
  loopy.loop_visits = 0;
  loopy.escape_steps = 5;
  const auto [w2, modes2] = run_wan("always_nlos2.wdtm", loopy, 0, cfg);
  ASSERT_GT(modes2.size(), 6u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(modes2[i], NavMode::kEscape) << i;
  EXPECT_NE(modes2[5], NavMode::kEscape);
  EXPECT_EQ(std::count(modes.begin(), modes.end(), NavMode::kEscape), 0)
      << "15 entries of a cell: no loop here";
}

// With the default noise, on both targets and with either belief: no forward WAN commands
// crosses a cell its own map holds as occupied (explored, obstacle probability > 0.5).
TEST(Wan, NeverDrivesIntoWhatItsMapHoldsOccupied) {
  int forwards = 0;
  const WanCheck check = [&](const WanNavigator&, const RobotView& view, const NavCommand& c) {
    if (c.action != Action::kForward) return;
    ++forwards;
    const MapView map = robot_map_view(view);
    const Pose2& p = view.estimated_pose();
    const double f = view.config().steps.forward;
    EXPECT_GE(free_line_length(map, CellSet{}, p.position(), p.phi, f), f - 1e-9)
        << "forward into a known obstacle at step " << view.steps();
  };
  for (const char* belief : {"always_los.wdtm", "always_nlos2.wdtm"}) {
    for (int t = 0; t < 2; ++t) {
      for (std::uint64_t seed = 0; seed < 3; ++seed) {
        SimConfig cfg;
        cfg.horizon = 300;
        const auto [w, modes] = run_wan(belief, WanOptions{}, t, cfg, seed, check);
        EXPECT_TRUE(w->success()) << belief << " target " << t << " seed " << seed;
      }
    }
  }
  EXPECT_GT(forwards, 100);
}

// In LOS with the wireless noise on (2 deg of AoA, 1 dB of SNR per observation) but exact motion,
// the target estimate is the mean of the confirmations and a heading whose line passes within
// approach_miss of it is kept: the steering does not rock on the noise. Every seed stays within
// 1.15 x the fewest actions; re-deciding a 10 deg turn on every single measurement (window 1, no
// miss deadband) takes more turns over the same seeds.
TEST(Wan, SteeringDoesNotOscillateOnAoaNoise) {
  auto plan = std::make_shared<FloorPlan>(*room().plan);
  plan->spec.start.phi = 0.0;
  const double fewest = static_cast<double>(fewest_count(*plan, 1));
  ASSERT_GT(fewest, 0.0);
  SimConfig cfg = noise_free();
  cfg.wireless = SimConfig{}.wireless;
  WanOptions jittery;
  jittery.target_window = 1;
  jittery.approach_miss = 0.0;
  int turns_kept = 0, turns_jittery = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (const bool steady : {true, false}) {
      int& turns = steady ? turns_kept : turns_jittery;
      const WanCheck count = [&](const WanNavigator&, const RobotView&, const NavCommand& c) {
        turns += c.action != Action::kForward ? 1 : 0;
      };
      const auto [w, modes] =
          run_wan("always_los.wdtm", steady ? WanOptions{} : jittery, 1, cfg, seed, count, plan);
      ASSERT_TRUE(w->success()) << "seed " << seed;
      if (steady) {
        EXPECT_LE(static_cast<double>(w->steps()), 1.15 * fewest)
            << "seed " << seed << ": " << w->steps() << " actions, fewest " << fewest;
      }
    }
  }
  EXPECT_LT(turns_kept, turns_jittery);
}

/// An 8 x 5 m room of concrete walls with the given boxes in it, written to a test folder as a
/// mesh and a map file (start and target as given), its field traced once.
struct BoxRoom {
  struct Box {
    Vec3 lo, hi;
    const char* material;
  };
  std::shared_ptr<const FloorPlan> plan;
  std::shared_ptr<const WirelessField> field;
  BoxRoom(const std::string& name, const std::vector<Box>& inside, const std::string& start_and_target) {
    const fs::path dir = fs::path(WDT_BINARY_DIR) / "test_cache" / name;
    fs::create_directories(dir);
    std::vector<Box> boxes = {
        {{-0.2, -0.2, -0.1}, {8.2, 5.2, 0.0}, "floor_tile"},
        {{-0.2, -0.2, 2.5}, {8.2, 5.2, 2.6}, "ceiling_tile"},
        {{-0.2, -0.2, 0.0}, {0.0, 5.2, 2.5}, "wall_paint"},
        {{8.0, -0.2, 0.0}, {8.2, 5.2, 2.5}, "wall_paint"},
        {{0.0, -0.2, 0.0}, {8.0, 0.0, 2.5}, "wall_paint"},
        {{0.0, 5.0, 0.0}, {8.0, 5.2, 2.5}, "wall_paint"},
    };
    boxes.insert(boxes.end(), inside.begin(), inside.end());
    std::string obj = "mtllib " + name + ".mtl\n", mtl;
    for (const char* m : {"floor_tile", "ceiling_tile", "wall_paint", "partition", "cabinet"})
      mtl += std::string("newmtl ") + m + "\nKd 0.8 0.8 0.8\n";
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    int base = 1;
    for (const Box& b : boxes) {
      for (int i = 0; i < 8; ++i)
        obj += "v " + std::to_string((i & 1) ? b.hi.x() : b.lo.x()) + " " +
               std::to_string((i & 2) ? b.hi.y() : b.lo.y()) + " " +
               std::to_string((i & 4) ? b.hi.z() : b.lo.z()) + "\n";
      obj += std::string("usemtl ") + b.material + "\n";
      for (const auto& q : quads) {
        obj += "f " + std::to_string(base + q[0]) + " " + std::to_string(base + q[1]) + " " +
               std::to_string(base + q[2]) + "\n";
        obj += "f " + std::to_string(base + q[0]) + " " + std::to_string(base + q[2]) + " " +
               std::to_string(base + q[3]) + "\n";
      }
      base += 8;
    }
    write_file_atomic(dir / (name + ".obj"), obj);
    write_file_atomic(dir / (name + ".mtl"), mtl);
    write_file_atomic(
        dir / (name + ".yaml"),
        "wdt_map: 1\nname: " + name + "\nmesh: " + name +
            ".obj\nunits: m\nup_axis: z\n"
            "materials: {floor_tile: concrete, ceiling_tile: ceiling_board, wall_paint: concrete, "
            "partition: drywall_partition, cabinet: wood_shell}\n" +
            start_and_target);
    plan = std::make_shared<FloorPlan>(load_floor_plan(dir / (name + ".yaml")));
    ThreadPool pool(2);
    field = std::make_shared<WirelessField>(
        load_or_trace_field(*plan, plan->spec.targets[0].position, TracerConfig{},
                            fs::path(WDT_BINARY_DIR) / "test_cache" / "fields", pool));
  }
};

/// A pocket of plasterboard partitions: its west side x = 3.0 .. 3.1 and its north side y = 3.1 ..
/// 3.2 (x 3.0 .. 6.5), open to the east. The start faces the target (in the pocket) straight
/// through the west side; the way in leads north, east past the pocket and back west (as the room
/// next to a target's with its door on the far side).
const BoxRoom& wall_room() {
  static const BoxRoom r(
      "wall_room",
      {{{3.0, 0.0, 0.0}, {3.1, 3.2, 2.5}, "partition"}, {{3.1, 3.1, 0.0}, {6.5, 3.2, 2.5}, "partition"}},
      "start: {x: 1.125, y: 1.125, heading_deg: 0}\ntargets:\n  - {id: 1, x: 4.625, y: 1.375}\n");
  return r;
}

// Behind a partition the strongest path still arrives straight (a slab keeps a ray's direction),
// so WAN approaches the target through the wall and gets stuck in front of it. The no-progress
// watch notices (no 0.5 m nearer in 40 actions) and walks the planner's route to the estimate,
// which leads round the pocket: the target is reached on every seed within the benchmark's
// horizon. (On this room the plain 5 m detour alone also gets there, and sooner: the watch's
// route runs along the pocket's north side until the map shows its end; docs/planning.md.)
TEST(Wan, NoProgressLeadsRoundAWallToATargetBehindIt) {
  const BoxRoom& room = wall_room();
  auto c = std::make_shared<const LinkStateClassifier>(
      load_link_state_classifier(kPolicyData / "always_nlos2.wdtm"));
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    World world{SimConfig{}};
    const Task task{room.plan, room.field, 0, seed};
    world.reset(task);
    // The route alone: the bearing fix (wan.hpp, bearing_window) puts the estimate behind the
    // partition well enough that on seed 2 the detour reaches the target before the watch fires.
    WanOptions options;
    options.bearing_window = 0;
    WanNavigator wan(c, options);
    RobotView view(world);
    wan.reset(TaskContext{seed}, view);
    std::optional<Vec2> first_route;  // where the robot (true pose) stood when the watch triggered
    while (!world.done()) {
      world.step(wan.act(view).action);
      if (!first_route && wan.routes() > 0) first_route = world.true_pose().position();
    }
    EXPECT_TRUE(world.success()) << "seed " << seed << ": " << world.steps() << " actions";
    ASSERT_TRUE(first_route.has_value()) << "seed " << seed << ": the watch never triggered";
    // In front of the wall: west of the pocket, or along its north side, not inside it.
    EXPECT_TRUE(first_route->x() < 3.0 || first_route->y() > 3.2)
        << "seed " << seed << ": first route at " << first_route->transpose();
  }
}

/// A cabinet 0.2 m high (below the depth fan's 0.25 m: the map never shows it) across the line
/// from the start to the target, x 3.0 .. 3.5, y 1.5 .. 3.25.
const BoxRoom& low_box_room() {
  static const BoxRoom r(
      "low_box_room", {{{3.0, 1.5, 0.0}, {3.5, 3.25, 0.2}, "cabinet"}},
      "start: {x: 1.125, y: 2.375, heading_deg: 0}\ntargets:\n  - {id: 1, x: 6.125, y: 2.375}\n");
  return r;
}

// What the fan misses WAN learns by bumping into it: the bumped cells block its straight walks.
// The straight walk does not repeat a forward that bumped (from the same estimated pose and
// heading): its steered heading can lie within the turn band of the driven one, its line slipping
// past the bumped cell while the driven line runs into it; it then turns onto the steered heading
// (before, it drove the blocked line again, one P..U episode 34 times in a row). Left out: the
// first action of a new planner detour (the planner hears of a bump only once it walks).
TEST(Wan, StraightWalkNeverRepeatsAForwardThatBumped) {
  const BoxRoom& room = low_box_room();
  auto c = std::make_shared<const LinkStateClassifier>(
      load_link_state_classifier(kPolicyData / "always_los.wdtm"));
  int bumps = 0, repeats = 0;
  // Starts across the room's width, turned up to 60 deg off the target (oblique approaches).
  for (const double start_y : {1.125, 1.625, 2.375, 3.125, 3.875}) {
    for (const double start_deg : {-60.0, -30.0, 0.0, 30.0, 60.0}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        auto plan = std::make_shared<FloorPlan>(*room.plan);
        plan->spec.start.y = start_y;
        plan->spec.start.phi = start_deg * kPi / 180.0;
        SimConfig cfg;
        cfg.horizon = 400;
        World world{cfg};
        world.reset(Task{plan, room.field, 0, seed});
        WanNavigator wan(c);
        RobotView view(world);
        wan.reset(TaskContext{seed}, view);
        std::optional<Pose2> bumped_from;  // estimated pose of the last forward that bumped
        while (!world.done()) {
          const int replans = wan.replans();
          const Action a = wan.act(view).action;
          const Pose2 p = view.estimated_pose();
          if (a == Action::kForward && wan.replans() == replans && bumped_from &&
              (p.position() - bumped_from->position()).norm() < 1e-9 &&
              std::abs(angle_diff(p.phi, bumped_from->phi)) < 1e-9) {
            ++repeats;
            ADD_FAILURE() << "start y " << start_y << " heading " << start_deg << " seed " << seed
                          << ": the forward that bumped repeated at step " << world.steps();
          }
          world.step(a);
          if (a == Action::kForward && world.collided()) {
            ++bumps;
            bumped_from = p;
          }
        }
        EXPECT_TRUE(world.success()) << "start y " << start_y << " heading " << start_deg << " seed " << seed
                                     << ": " << world.steps() << " actions";
      }
    }
  }
  EXPECT_GT(bumps, 0) << "the cabinet is never bumped into: the room tests nothing";
  EXPECT_EQ(repeats, 0) << "of " << bumps << " bumps";
}

/// A cabinet 0.6 m high (the depth fan at 0.25 m maps it; the LOS ray, 1.0 to 1.5 m up, passes
/// over it) and 1 m wide across the line from the start to the target, 2.4 m ahead of the start.
const BoxRoom& tall_box_room() {
  static const BoxRoom r(
      "tall_box_room", {{{3.5, 1.875, 0.0}, {4.0, 2.875, 0.6}, "cabinet"}},
      "start: {x: 1.125, y: 2.375, heading_deg: 0}\ntargets:\n  - {id: 1, x: 6.625, y: 2.375}\n");
  return r;
}

// Early steering: furniture the map shows on the line to the target is passed by a deviation of a
// few degrees taken while it is still up to 2 m ahead, its lane as wide as the robot. Without it
// (early_reach 0) the straight walk goes up to the cabinet and turns round it there (a steep
// deviation, or the planner's detour): more turns and more actions on the same seeds. (The
// deviation still changes by 10 deg steps as the cabinet passes, so the walk is not yet the
// oracle's: 47 actions per episode against the fewest 27.)
TEST(Wan, EarlySteeringPassesFurnitureInSightWithFewTurns) {
  const BoxRoom& room = tall_box_room();
  auto c = std::make_shared<const LinkStateClassifier>(
      load_link_state_classifier(kPolicyData / "always_los.wdtm"));
  const double fewest = static_cast<double>(fewest_count(*room.plan, 0));
  ASSERT_GT(fewest, 0.0);
  int turns[2] = {0, 0}, bumps[2] = {0, 0}, steps[2] = {0, 0};
  constexpr int kSeeds = 8;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    for (const int early : {1, 0}) {
      WanOptions options;
      if (early == 0) options.early_reach = 0.0;
      World world{SimConfig{}};
      world.reset(Task{room.plan, room.field, 0, seed});
      WanNavigator wan(c, options);
      RobotView view(world);
      wan.reset(TaskContext{seed}, view);
      while (!world.done()) {
        const Action a = wan.act(view).action;
        turns[early] += a != Action::kForward ? 1 : 0;
        world.step(a);
        bumps[early] += world.collided() ? 1 : 0;
      }
      ASSERT_TRUE(world.success()) << "seed " << seed << (early ? "" : " (early steering off)");
      steps[early] += world.steps();
    }
  }
  // Measured (8 seeds, fewest 27 actions each): on 188 turns, 4 bumps, 378 actions; off 213, 5, 416.
  const std::string counts = "early steering on / off: " + std::to_string(turns[1]) + " / " +
                             std::to_string(turns[0]) + " turns, " + std::to_string(bumps[1]) + " / " +
                             std::to_string(bumps[0]) + " bumps, " + std::to_string(steps[1]) + " / " +
                             std::to_string(steps[0]) + " actions";
  EXPECT_LT(turns[1], turns[0]) << counts;
  EXPECT_LT(steps[1], steps[0]) << counts;
  EXPECT_LE(bumps[1], bumps[0]) << counts;
}

// Scan matching against its own depth fans keeps WAN's heading estimate nearer the truth than
// dead reckoning on the same noise (paired seeds): turning in front of the pillar piles up the
// heading noise of every action.
TEST(Wan, LocalizationKeepsTheHeadingEstimateNearTheTruth) {
  double err_matched = 0.0, err_dead = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const bool localize : {true, false}) {
      WanOptions o;
      o.localize = localize;
      SimConfig cfg;
      cfg.horizon = 300;
      const auto [w, modes] = run_wan("always_nlos2.wdtm", o, 0, cfg, seed);
      const double e = std::abs(angle_diff(w->estimated_pose().phi, w->true_pose().phi));
      (localize ? err_matched : err_dead) += e / 10.0;
    }
  }
  EXPECT_LT(err_matched, err_dead);
  // Dead reckoning's error after n actions is ~2.1 deg x sqrt(n); matched, it stays within a few.
  EXPECT_LT(err_matched, deg2rad(5.0)) << "mean error " << err_matched * 180.0 / kPi << " deg";
}

// The SNR gradient: a plane fitted to samples recovers its slope; samples along a line give none
// across it, and outages are no samples.
TEST(SnrGradient, FitsThePlaneOfTheSamplesAndNeedsTheirSpread) {
  SnrGradient g;
  const Vec2 slope(2.0, -1.0);  // dB per m
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const Vec2 p(0.3 * i, 0.3 * j);
      g.add(p, static_cast<float>(30.0 + slope.dot(p)), false);
      g.add(p + Vec2(0.01, 0.0), -100.0f, true);
    }
  }
  const auto at = g.at(Vec2(0.6, 0.6));
  ASSERT_TRUE(at.has_value());
  EXPECT_NEAR(at->x(), 2.0, 1e-3);
  EXPECT_NEAR(at->y(), -1.0, 1e-3);
  EXPECT_FALSE(g.at(Vec2(10.0, 10.0)).has_value()) << "no samples within the radius";
  SnrGradient line;
  for (int i = 0; i < 20; ++i) line.add(Vec2(0.1 * i, 0.0), static_cast<float>(i), false);
  EXPECT_FALSE(line.at(Vec2(1.0, 0.0)).has_value());
}

// Through walls the SNR only bounds the target's distance: the approach intersects the bearing
// lines of its confirmations instead (wan.hpp, bearing_window). Lines from a walk across the
// bearings meet at the Tx (stored as world directions, turned by the heading error); a walk along
// the bearing fixes no distance; lines far off (a grazing reflection) are left out of the fit.
TEST(Wan, BearingsFromAWalkAcrossThemMeetAtTheTx) {
  const Vec2 tx(2.0, 3.0);
  const double rotation = 0.15;  // the heading error that turns world directions into the map's
  std::mt19937 rng(17);
  std::normal_distribution<double> aoa_noise(0.0, 2.0 * kPi / 180.0);
  std::vector<std::pair<Vec2, double>> exact, noisy;
  for (int i = 0; i < 40; ++i) {
    const Vec2 p(0.1 * i, 0.0);  // 4 m across, 3 m off: the bearings span 56..124 deg (rms ~20)
    const double world = std::atan2(tx.y() - p.y(), tx.x() - p.x()) - rotation;
    exact.emplace_back(p, world);
    noisy.emplace_back(p, world + aoa_noise(rng));
  }
  const double spread = 14.2 * kPi / 180.0;
  const auto at = intersect_bearings(exact, rotation, spread);
  ASSERT_TRUE(at.has_value());
  EXPECT_NEAR((*at - tx).norm(), 0.0, 1e-9);
  const auto unturned = intersect_bearings(exact, 0.0, spread);
  ASSERT_TRUE(unturned.has_value());
  EXPECT_GT((*unturned - tx).norm(), 0.5) << "the heading error must be applied";
  const auto rough = intersect_bearings(noisy, rotation, spread);
  ASSERT_TRUE(rough.has_value());
  EXPECT_LT((*rough - tx).norm(), 0.4) << "2 deg of AoA noise over 40 lines";
  // Too little spread: an rms of 30 deg asks more than this walk gives.
  EXPECT_FALSE(intersect_bearings(exact, rotation, 30.0 * kPi / 180.0).has_value());
  std::vector<std::pair<Vec2, double>> along;
  for (int i = 0; i < 40; ++i) along.emplace_back(Vec2(0.05 * i, 0.075 * i), std::atan2(3.0, 2.0));
  EXPECT_FALSE(intersect_bearings(along, 0.0, spread).has_value()) << "a walk along the bearing";
  // Ten lines of a reflection 40 deg off: without leaving them out the fit lands metres away.
  std::vector<std::pair<Vec2, double>> mixed = exact;
  for (int i = 0; i < 10; ++i) mixed.emplace_back(Vec2(0.4 * i, 0.0), exact[4 * i].second + 0.7);
  const auto robust = intersect_bearings(mixed, rotation, spread);
  ASSERT_TRUE(robust.has_value());
  EXPECT_LT((*robust - tx).norm(), 0.05);
}

// Two measurements of one angle: the inverse-variance weighted mean, across the +-pi wrap.
TEST(Wan, FusedAnglesAreTheInverseVarianceMean) {
  EXPECT_NEAR(fuse_angles(0.2, 1.0, 0.4, 1.0), 0.3, 1e-12);
  EXPECT_NEAR(fuse_angles(0.0, 1.0, 0.4, 3.0), 0.1, 1e-12);  // b's variance 3 x: a quarter of its weight
  EXPECT_NEAR(std::abs(fuse_angles(kPi - 0.1, 1.0, -kPi + 0.1, 1.0)), kPi, 1e-12) << "across the wrap";
  EXPECT_NEAR(fuse_angles(0.0, 0.0, 1.0, 1.0), 0.0, 1e-12) << "an exact a";
}

// A straight path's bearing is measured twice: the AoA with the estimated heading, and the AoD's
// reverse turned by the tracked heading error (heading + AoA = AoD + pi; 2 deg of noise on each).
// Fused, the approach's target estimate lies nearer the true bearing than by the AoA alone (1 / sqrt 2
// of its error with exact odometry; noise-free actuation, the measurement noise of the benchmark).
TEST(Wan, TheAodSharpensTheTargetBearing) {
  auto plan = std::make_shared<FloorPlan>(*room().plan);
  plan->spec.start.phi = 0.0;
  SimConfig cfg = noise_free();
  cfg.wireless = SimConfig{}.wireless;
  const Vec2 target = plan->spec.targets[1].position;
  double sq_fused = 0.0, sq_aoa = 0.0;
  int n_fused = 0, n_aoa = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (const bool fuse : {true, false}) {
      WanOptions o;
      o.fuse_aod_bearing = fuse;
      o.target_window = 1;  // each confirmation's own bearing, not a mean of several
      const WanCheck bearing_error = [&](const WanNavigator& wan, const RobotView& view, const NavCommand&) {
        if (wan.mode() != NavMode::kApproach) return;
        const Vec2 from = view.estimated_pose().position();  // exact odometry: the true position
        if ((target - from).norm() < 1.0) return;
        const Vec2 est = wan.target_estimate() - from, truth = target - from;
        const double e = angle_diff(std::atan2(est.y(), est.x()), std::atan2(truth.y(), truth.x()));
        (fuse ? sq_fused : sq_aoa) += e * e;
        ++(fuse ? n_fused : n_aoa);
      };
      const auto [w, modes] = run_wan("always_los.wdtm", o, 1, cfg, seed, bearing_error, plan);
      EXPECT_TRUE(w->success()) << "seed " << seed << (fuse ? " fused" : " AoA alone");
    }
  }
  ASSERT_GT(n_fused, 50);
  ASSERT_GT(n_aoa, 50);
  const double rms_fused = std::sqrt(sq_fused / n_fused), rms_aoa = std::sqrt(sq_aoa / n_aoa);
  EXPECT_LT(rms_fused, 0.85 * rms_aoa) << "rms bearing error " << rms_fused * 180.0 / kPi << " deg fused, "
                                       << rms_aoa * 180.0 / kPi << " deg by the AoA alone";
  EXPECT_GT(rms_fused, 0.6 * rms_aoa)
      << "two measurements of 2 deg each halve the variance (1 / sqrt 2), no more";
}

// A recurrent classifier (models/link_state.wdtm, the shipped GRU) gets the observation groups as the
// vector environment writes them, and its state runs over the episode: the logits after each step
// equal the model's evaluated on VecEnv's rows of the same episode, with one state carried along.
TEST(Wan, ClassifierInputsAndStateEqualTheVectorEnvironments) {
  const fs::path model_file = fs::path(WDT_SOURCE_DIR) / "models" / "link_state.wdtm";
  auto c = std::make_shared<const LinkStateClassifier>(load_link_state_classifier(model_file));
  ASSERT_FALSE(c->model->states().empty()) << "expected a recurrent classifier";
  const std::uint64_t seed = 11;
  const Task task{room().plan, room().fields[0], 0, derive_seed({seed, 0, std::int64_t{0}, "episode"})};
  VecEnv env({task}, 1, SimConfig{}, seed);
  World world{SimConfig{}};
  world.reset(task);
  WanNavigator wan(c);
  Evaluator eval(c->model, 1);
  ModelState state(*c->model, 1);
  std::vector<std::vector<float>> outs;
  std::vector<float*> out_ptrs;
  for (const NnOutput& o : c->model->outputs()) outs.emplace_back(static_cast<std::size_t>(o.size));
  for (auto& o : outs) out_ptrs.push_back(o.data());
  const std::int32_t actions[] = {0, 0, 1, 1, 0, 2, 0, 0};
  for (std::size_t t = 0; t <= std::size(actions); ++t) {
    wan.classify(world.wireless());
    std::array<const float*, kClassifierGroups> in{};
    for (std::size_t g = 0; g < kClassifierGroups; ++g)
      in[static_cast<std::size_t>(c->input_slot[g])] = env.observation(static_cast<ObsGroup>(g));
    eval.step(in, state, out_ptrs);
    const auto& ref = outs[static_cast<std::size_t>(c->logits_output)];
    const std::span<const float> got = wan.last_logits();
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(got[k], ref[k], 1e-5) << "step " << t << " class " << k;
    if (t == std::size(actions)) break;
    env.step(&actions[t]);
    world.step(static_cast<Action>(actions[t]));
  }
}

TEST(Vslam, SeesTheTargetAndGoesThere) {
  const auto make = [](const GroundTruth&) { return std::make_unique<VslamNavigator>(); };
  const auto w = run(make, VslamNavigator::kNeedsMap, 0, noise_free());
  EXPECT_TRUE(w->success());
  EXPECT_LT(w->steps(), 200);
}

TEST(Vslam, GoesStraightToATargetInView) {
  // Target 2 of the fixture room, (0.6, 2.4), lies 1.8 m straight ahead of the start (0.6, 0.6)
  // facing +y: the first frame sees it and the direct approach walks the line, so the noisy
  // episodes take about the fewest actions (NPL near 1; the looking-around explorer would not).
  const auto fewest = fewest_actions(room().plan->grid, room().plan->spec.start,
                                     room().plan->spec.targets[1].position, SimConfig{}.steps);
  ASSERT_TRUE(fewest);
  const auto make = [](const GroundTruth&) { return std::make_unique<VslamNavigator>(); };
  const auto exact = run(make, VslamNavigator::kNeedsMap, 1, noise_free());
  EXPECT_TRUE(exact->success());
  EXPECT_EQ(exact->steps(), fewest->count);
  double npl = 0.0;
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto w = run(make, VslamNavigator::kNeedsMap, 1, SimConfig{}, static_cast<std::uint64_t>(seed));
    EXPECT_TRUE(w->success()) << "seed " << seed;
    npl += static_cast<double>(w->steps()) / fewest->count / kSeeds;
  }
  EXPECT_LT(npl, 1.25);
}

TEST(Vslam, LocalizationKeepsTheEstimateNearTheTruth) {
  // Target 1 is out of view at the start: a look-around, then the approach around the pillar.
  // With scan matching the estimate ends nearer the truth than dead reckoning leaves it, on
  // the same noise (paired seeds), on average over the seeds.
  double err_matched = 0.0, err_dead = 0.0;
  for (int seed = 1; seed <= 10; ++seed) {
    for (const bool localize : {true, false}) {
      VslamOptions o;
      o.localize = localize;
      SimConfig cfg;
      cfg.localize = localize;  // not the world's own scan matcher either
      const auto make = [o](const GroundTruth&) { return std::make_unique<VslamNavigator>(o); };
      const auto w = run(make, VslamNavigator::kNeedsMap, 0, cfg, static_cast<std::uint64_t>(seed));
      const double e = std::abs(angle_diff(w->estimated_pose().phi, w->true_pose().phi));
      (localize ? err_matched : err_dead) += e / 10.0;
    }
  }
  EXPECT_LT(err_matched, err_dead);
}

/// A partition across the room (x 3.0 .. 3.1) with a door from y 2.0 to door_top; the target behind
/// it, straight through the partition from the start.
BoxRoom partition_room(const char* name, double door_top) {
  return BoxRoom(name,
                 {{{3.0, 0.0, 0.0}, {3.1, 2.0, 2.5}, "partition"}, {{3.0, door_top, 0.0}, {3.1, 5.0, 2.5}, "partition"}},
                 "start: {x: 1.125, y: 1.125, heading_deg: 0}\ntargets:\n  - {id: 1, x: 5.125, y: 1.125}\n");
}

/// The partition with a 0.7 m door.
const BoxRoom& door_room() {
  static const BoxRoom r = partition_room("door_room", 2.7);
  return r;
}

/// The lax detour's planner settings (WanOptions' walker, lax threshold and inflation).
LocalPlannerOptions lax_planner_options() {
  LocalPlannerOptions lax = navigator_planner_options();
  lax.lookahead = WanOptions{}.walker_lookahead;
  lax.miss_tolerance = WanOptions{}.walker_miss;
  lax.obstacle_threshold = WanOptions{}.lax_obstacle_threshold;
  lax.inflation_radius = WanOptions{}.lax_inflation_radius;
  return lax;
}

// The lax detour (wan.hpp, lax_obstacle_threshold): where the approach's planner finds no way on
// the map (the door's jambs, seen at glancing angles, smear across it), the detour is planned again
// with cells seen occupied only a hit or two passable. It is taken only there: each time, the usual
// planner (obstacle threshold 0.5) from that pose to that detour goal is blocked, the lax one
// (0.9) finds a way, and a fresh planner (no bumps) on the usual threshold mostly has none either
// (4 of 5 detours on these seeds). Off, no lax detour is ever taken. (Checked: on threshold 0.5
// the test fails.)
TEST(Wan, LaxDetourOnlyWhereTheUsualPlannerFindsNoWay) {
  const BoxRoom& room = door_room();
  auto c = std::make_shared<const LinkStateClassifier>(
      load_link_state_classifier(kPolicyData / "always_nlos2.wdtm"));
  const LocalPlannerOptions lax = lax_planner_options();
  LocalPlannerOptions fresh = lax;
  fresh.obstacle_threshold = LocalPlannerOptions{}.obstacle_threshold;
  fresh.inflation_radius = LocalPlannerOptions{}.inflation_radius;
  int taken = 0, by_threshold = 0;  // lax detours, and those a fresh usual planner has no way for either
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    World world{SimConfig{}};
    world.reset(Task{room.plan, room.field, 0, seed});
    WanNavigator wan(c);
    RobotView view(world);
    wan.reset(TaskContext{seed}, view);
    while (!world.done()) {
      const int before = wan.lax_detours();
      const Action a = wan.act(view).action;
      if (wan.lax_detours() > before) {
        ++taken;
        // The detour goal: the target estimate, at most detour_distance (5 m) away.
        const Pose2 p = view.estimated_pose();
        const Vec2 to = wan.target_estimate() - p.position();
        const Vec2 goal =
            to.norm() <= 5.0 ? wan.target_estimate() : Vec2(p.position() + (5.0 / to.norm()) * to);
        const MapView map = robot_map_view(view);
        // The usual planner as the detour has it (its collision overlay: cells a forward bumped).
        LocalPlanner usual = wan.detour_planner();
        EXPECT_EQ(usual.next_action(p, map, goal, view.config().steps).status, PlannerStatus::kBlocked)
            << "seed " << seed << " step " << world.steps()
            << ": a lax detour where the usual planner has a way";
        EXPECT_EQ(LocalPlanner(lax).next_action(p, map, goal, view.config().steps).status,
                  PlannerStatus::kAct)
            << "seed " << seed << " step " << world.steps();
        by_threshold += LocalPlanner(fresh).next_action(p, map, goal, view.config().steps).status ==
                        PlannerStatus::kBlocked;
      }
      world.step(a);
    }
  }
  EXPECT_GT(taken, 0) << "no lax detour in the door room: the test tests nothing";
  // Not only the bumps the detour's planner holds: the threshold itself opens the way.
  EXPECT_GT(by_threshold, 0) << "of " << taken << " lax detours";
  // Off: never.
  WanOptions off;
  off.lax_obstacle_threshold = 0.0;
  World world{SimConfig{}};
  world.reset(Task{room.plan, room.field, 0, 1});
  WanNavigator wan(c, off);
  RobotView view(world);
  wan.reset(TaskContext{1}, view);
  while (!world.done()) world.step(wan.act(view).action);
  EXPECT_EQ(wan.lax_detours(), 0);
}

/// A partition across the room with a 0.55 m door (y 2.0 .. 2.55): the robot (0.3 m) fits, but the
/// map shows the door two cells wide, and the planner's inflation (the robot's radius) closes both.
const BoxRoom& narrow_door_room() {
  static const BoxRoom r = partition_room("narrow_door_room", 2.55);
  return r;
}

// The lax detour's inflation (wan.hpp, lax_inflation_radius): where the map shows a door two cells
// wide, the usual inflation closes it for every planner and the approach gives up in front of the
// partition; the lax detour, on occupied cells alone, leads through. Each lax detour taken with the
// narrow inflation is one a lax planner on the usual inflation has no way for, on some seeds at
// least; and the robot gets through on more seeds than with the usual inflation (5 of 8 against 2;
// checked: with the usual inflation for both, 2 against 2 and no such detour, the test fails).
TEST(Wan, LaxDetourPassesADoorTheMapShowsTwoCellsWide) {
  const BoxRoom& room = narrow_door_room();
  auto c = std::make_shared<const LinkStateClassifier>(
      load_link_state_classifier(kPolicyData / "always_nlos2.wdtm"));
  LocalPlannerOptions inflated = lax_planner_options();
  inflated.inflation_radius = navigator_planner_options().inflation_radius;  // the usual one
  const auto run = [&](const WanOptions& options, int* by_inflation, int* taken) {
    int successes = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      World world{SimConfig{}};
      world.reset(Task{room.plan, room.field, 0, seed});
      WanNavigator wan(c, options);
      RobotView view(world);
      wan.reset(TaskContext{seed}, view);
      while (!world.done()) {
        const int before = wan.lax_detours();
        const Action a = wan.act(view).action;
        if (taken != nullptr && wan.lax_detours() > before) {
          ++*taken;
          const Pose2 p = view.estimated_pose();
          const Vec2 to = wan.target_estimate() - p.position();
          const Vec2 goal =
              to.norm() <= 5.0 ? wan.target_estimate() : Vec2(p.position() + (5.0 / to.norm()) * to);
          *by_inflation += LocalPlanner(inflated).next_action(p, robot_map_view(view), goal,
                                                              view.config().steps).status ==
                           PlannerStatus::kBlocked;
        }
        world.step(a);
      }
      successes += world.success();
    }
    return successes;
  };
  int by_inflation = 0, taken = 0;
  const int narrow = run(WanOptions{}, &by_inflation, &taken);
  WanOptions usual;
  usual.lax_inflation_radius = -1.0;
  const int wide = run(usual, nullptr, nullptr);
  std::printf("narrow_door_room: %d of 8 through with the lax inflation, %d with the usual; %d of %d lax "
              "detours blocked on the usual inflation\n", narrow, wide, by_inflation, taken);
  EXPECT_GT(by_inflation, 0) << "of " << taken << " lax detours: the inflation opened no way";
  EXPECT_GT(narrow, wide);
}

}  // namespace
}  // namespace wdt
